# The grid's 0.7 m/s gait at 1.0 m, re-optimized to walk at 0.8 m/s as well (session 14): eq. (2)
# at 0.7 m/s plus eq. (2) of the same gait alone at 0.8 m/s, where the combiner uses it unblended
# (the 60 s speeds run at 0.8 m/s fell at 31.1 s with the grid's gait: docs/PAPER.md cause 20).
# Each run stops 0.5 s after its window.
cma: {seed: 1, max_generations: 40}
post_window_time: 0.5
extra_speeds: [0.8]
