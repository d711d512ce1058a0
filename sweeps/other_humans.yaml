# The same question against humans the controllers' prior was not fitted to: the paper's
# ARX+GP human (a different model family, fitted to the same logs), each seed a draw
# from its GP's predictive distribution, held to the Jeep's limits; 200 humans on the
# emergency-braking world. The controllers still predict with the pooled IDM model
# (GP-MPC learning online what the human does unexplained). The result is in docs/reproduction.md.
#   mixsim sweep plan sweeps/other_humans.yaml --out results/other_humans
#   mixsim sweep run results/other_humans && mixsim sweep gather results/other_humans
name: other_humans
description: EB against 200 ARX+GP humans (sampled), nominal MPC against GP-MPC at p_def 0.95.
worlds: [worlds/emergency_braking_arx_gp_human.yaml]
set:
  on_collision: stop
seeds: {count: 200, first: 1}
controllers: [nominal_mpc, gp_mpc]
metrics: [distance_m.av1, distance_m.hv, min_gap_av_hv_m, time_below_delta_av_hv_s, slack_integral_m_s,
          cc_satisfaction, cc_satisfaction_attainable, max_drac_mps2.av2_hv, min_ttc_s.av2_hv,
          min_time_headway_s.av2_hv, collisions, solver_failures, fallback_steps, controller_time_s.mean]
