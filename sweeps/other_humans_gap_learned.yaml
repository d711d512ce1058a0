# sweeps/other_humans.yaml with the gap_learned human (the IDM plus a correction learned on
# rollout error, a profile drawn per seed with its OU variability): 100 humans on the
# emergency-braking world, nominal MPC against GP-MPC at p_def 0.95. The result is in
# docs/reproduction.md.
#   mixsim sweep plan sweeps/other_humans_gap_learned.yaml --out results/other_humans_gap_learned
#   mixsim sweep run results/other_humans_gap_learned && mixsim sweep gather results/other_humans_gap_learned
name: other_humans_gap_learned
description: EB against 100 sampled gap_learned humans, nominal MPC against GP-MPC at p_def 0.95.
worlds: [worlds/emergency_braking_gap_learned_human.yaml]
set:
  on_collision: stop
seeds: {count: 100, first: 1}
controllers: [nominal_mpc, gp_mpc]
metrics: [distance_m.av1, distance_m.hv, min_gap_av_hv_m, time_below_delta_av_hv_s, slack_integral_m_s,
          cc_satisfaction, cc_satisfaction_attainable, max_drac_mps2.av2_hv, min_ttc_s.av2_hv,
          min_time_headway_s.av2_hv, collisions, solver_failures, fallback_steps, controller_time_s.mean]
