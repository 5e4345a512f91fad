# The grid's 0.7 m/s gait at 1.0 m, re-optimized in the diagram paper.yaml ships (session 15:
# diagrams/paper_optimize_shipped.yaml; the grid's own optimizations ran in paper_optimize.yaml,
# without paper.yaml's stance-knee setting) to walk at 0.8 m/s as well: eq. (2) at 0.7 m/s plus
# eq. (2) of the same gait alone at 0.8 m/s, where the combiner uses it unblended. In that diagram
# the start gait walks 0.7 m/s within 0.0005 m/s but 0.8 m/s only to 0.062 m/s of it (1.08e10).
# Each run stops 0.5 s after its window.
cma: {seed: 1, max_generations: 40}
post_window_time: 0.5
extra_speeds: [0.8]
