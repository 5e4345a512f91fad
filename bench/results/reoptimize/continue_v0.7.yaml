# One generation of continuation of a shipped 0.7 m/s gait in diagrams/paper.yaml (tools/reoptimize.py).
# CMA-ES settings come on the command line: --set 'cma: {seed: 1, sigma0: 0.02, stop_after: 1}'.
post_window_time: 0.5
max_settle_time: 8.0
extra_speeds: [0.8]
