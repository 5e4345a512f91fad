# Blend-aware optimization of the 0.3 m/s dry gait (session 14): eq. (2) at 0.3 m/s plus eq. (2)
# of the combiner's blend with the 0.7 m/s dry optimum of the five-height run (five_v0.7_h0.00,
# the same best as five14_v0.7_h0.00) at 0.45 and 0.6 m/s. Each run stops 0.5 s after its window.
cma: {seed: 1, max_generations: 40}
max_settle_time: 8.0
post_window_time: 0.5
blend:
  partner: controllers/logs/dry14_v0.3_h0.00/partner_v0.7_h0.00.yaml
  speeds: [0.45, 0.6]
