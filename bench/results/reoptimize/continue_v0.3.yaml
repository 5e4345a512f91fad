# One generation of continuation of a shipped 0.3 m/s gait in diagrams/paper.yaml (tools/reoptimize.py).
# The blend partner, the shipped 0.7 m/s gait of the same height, comes on the command line:
# --set 'blend: {partner: walk_v0.7_hH}'; CMA-ES settings too: --set 'cma: {seed: 1, sigma0: 0.02, stop_after: 1}'.
post_window_time: 0.5
max_settle_time: 8.0
blend:
  speeds: [0.45]
