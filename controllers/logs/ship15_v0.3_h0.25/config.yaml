# The grid's 0.3 m/s gait at 0.25 m, re-optimized in the diagram paper.yaml ships (session 15:
# diagrams/paper_optimize_shipped.yaml) to walk at 0.2 m/s as well, where the combiner uses it
# unblended: eq. (2) at 0.3 m/s, plus eq. (2) of the same gait alone at 0.2 m/s, plus eq. (2) of
# the combiner's blend with the grid's 0.7 m/s gait at 0.45 m/s (the speed schedule's 0.4 m/s
# switch). In that diagram the start gait misses the 1 % band at 0.3 m/s (0.014 m/s off) and
# diverges at 6.6 s at 0.2 m/s (1.49e16). Each run stops 0.5 s after its window.
cma: {seed: 1, max_generations: 40}
max_settle_time: 8.0
post_window_time: 0.5
extra_speeds: [0.2]
blend:
  partner: controllers/logs/ship15_v0.3_h0.25/partner_v0.7_h0.25.yaml
  speeds: [0.45]
