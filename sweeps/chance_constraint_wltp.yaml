# sweeps/chance_constraint.yaml on the WLTP world (180 s): 200 sampled humans, nominal MPC
# against GP-MPC at p_def 0.95 and its oracle. 600 runs; the result is in docs/reproduction.md ("Chance constraint"). Run it with
#   mixsim sweep plan sweeps/chance_constraint_wltp.yaml --out results/chance_constraint_wltp
#   mixsim sweep run results/chance_constraint_wltp && mixsim sweep gather results/chance_constraint_wltp
name: chance_constraint_wltp
description: WLTP, 200 sampled humans, nominal MPC against GP-MPC at p_def 0.95 and its oracle.
worlds: [../worlds/wltp.yaml]
set:
  hv.driver.profile: sample
  hv.driver.mode: sample
  on_collision: stop
seeds: {count: 200, first: 1}
controllers:
  - nominal_mpc
  - gp_mpc
  - name: gp_mpc
    label: gp_mpc_oracle
    set: {controller.extra_params.gp_mpc.hv_prediction: oracle}
metrics: [distance_m.av1, distance_m.hv, min_gap_av_hv_m, time_below_delta_av_hv_s, slack_integral_m_s,
          cc_satisfaction, cc_satisfaction_attainable, max_drac_mps2.av2_hv, min_ttc_s.av2_hv,
          min_time_headway_s.av2_hv, collisions, solver_failures, fallback_steps, controller_time_s.mean]
