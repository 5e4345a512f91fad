# ship15_v0.3_h0.25's best (0.2 m/s at 0.25 m in 3/3 seeds) re-optimized with the IPM offset term
# of eq. (2) weighted 10x (session 16). In paper.yaml's speed schedule (0.3 -> 0.7 -> 0.4 m/s in
# 0.25 m) ship15 took 9 steps to reach 0.7 m/s: it walks 0.3 m/s with Delta_s = 0.074 m of the
# 0.09 bound where the 0.7 m/s gait walks with 0.036, and Delta_s unlearns 0.03 (V - V_d) a step.
# So eq. (2) with (1 + 1.0 R_ipm_alt) at 0.3 m/s, plus the gait alone at 0.2 m/s, plus the blend
# with the grid's 0.7 m/s gait at 0.45 m/s. Each run stops 0.5 s after its window.
cma: {seed: 1, max_generations: 40}
max_settle_time: 8.0
post_window_time: 0.5
ipm_offset_weight: 1.0
extra_speeds: [0.2]
blend:
  partner: controllers/logs/ship15_v0.3_h0.25/partner_v0.7_h0.25.yaml  # the grid's 0.7 m/s gait at 0.25 m as of session 15, frozen there
  speeds: [0.45]
