# paper.yaml with the stance hip's friction-cone bound at 0.7 of the sole's Coulomb limit (not shipped):
# docs/ROBUSTNESS.md#deep-thick-and-fast-a-friction-cone-bound-on-the-stance-hip
base: paper
blocks:
  torque_limiter: !TorqueLimiter {friction_share: 0.7}
