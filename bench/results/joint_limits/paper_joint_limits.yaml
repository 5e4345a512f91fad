# paper.yaml with every ball and universal joint's limits held (docs/MODEL.md#joint-limits).
base: paper
name: paper_joint_limits
blocks:
  joint_limits: !JointLimits {}
