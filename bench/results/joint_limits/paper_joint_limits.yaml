base: paper
name: paper_joint_limits
blocks:
  joint_limits: !JointLimits {}
