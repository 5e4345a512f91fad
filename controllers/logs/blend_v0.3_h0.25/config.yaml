# Blend-aware optimization of the 0.3 m/s gait at 0.25 m (session 6): eq. (2) at 0.3 m/s plus
# eq. (2) of the combiner's blend with the 0.7 m/s optimum (walk_v0.7_h0.25, session 4) at 0.45 and 0.6 m/s.
cma: {seed: 1, max_generations: 40}
max_settle_time: 8.0
blend:
  partner: controllers/logs/blend_v0.3_h0.25/partner_v0.7_h0.25.yaml
  speeds: [0.45, 0.6]
