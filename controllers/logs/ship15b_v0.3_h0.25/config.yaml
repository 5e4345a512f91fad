# ship15_v0.3_h0.25 continued with a second blend speed (session 15): its best walks 0.2 and
# 0.3 m/s alone and the 0.45 m/s blend, but in paper.yaml's speed schedule (0.3 -> 0.7 m/s in
# 0.25 m) it takes 9 steps to come within 0.05 m/s of 0.7 m/s. So eq. (2) at 0.3 m/s, plus the
# gait alone at 0.2 m/s, plus the blend with the grid's 0.7 m/s gait at 0.45 and 0.6 m/s (session
# 6's blend speeds). Each run stops 0.5 s after its window.
cma: {seed: 1, max_generations: 40}
max_settle_time: 8.0
post_window_time: 0.5
extra_speeds: [0.2]
blend:
  partner: controllers/logs/ship15_v0.3_h0.25/partner_v0.7_h0.25.yaml  # the grid's 0.7 m/s gait at 0.25 m as of session 15, frozen there
  speeds: [0.45, 0.6]
