# The paper's controller walking from dry ground into a pool 0.5 m deep and out again
# (environments/pool_ramp.yaml: dry 0-3 m, ramp down to 0.5 m by 6 m, deep to 14 m, ramp out
# by 17 m; the far wall is at 22 m: 32 s at 0.6 m/s ends about 1.5 m before it (a 35 s run reached it)). The combiner blends the
# references by the liquid height under the pelvis; the ImmersedIpm offset re-adapts on the way.
base: paper
name: paper_ramp
description: The paper's controller walking from dry ground into 0.5 m of water along a pool ramp and out again.
environment: pool_ramp
duration: 32.0
start: {at_target_speed: false, approach_speed: null}  # starts at 0.7 m/s on dry ground
