# Blend-aware optimization of the 0.7 m/s gait on dry ground (session 6): eq. (2) at 0.7 m/s plus
# eq. (2) of the combiner's blend with the hand-tuned 0.3 m/s gait at 0.45 and 0.6 m/s. The hand-tuned
# 0.7 m/s gait already walks here without a penalty (eq. 2: 2.31e5), so the blend terms are what keep
# the optimum usable in the grid; the 0.3 m/s stage then runs against this optimum.
cma: {seed: 1, max_generations: 40}
max_settle_time: 8.0
blend:
  partner: controllers/logs/blend_v0.7_h0.00/partner_v0.3_h0.00.yaml
  speeds: [0.45, 0.6]
