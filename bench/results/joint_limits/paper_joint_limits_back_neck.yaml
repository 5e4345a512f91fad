# paper.yaml with the back's and neck's limits held (docs/MODEL.md#joint-limits): the joints that
# reach their singular pitch when the legs spin the pelvis under the torso.
base: paper
name: paper_joint_limits_back_neck
blocks:
  joint_limits: !JointLimits {joints: [pelvis_torso, torso_head]}
