# Does GP-MPC deliver the probability its chance constraint promises, and what does it
# cost? The emergency-braking world against 200 sampled humans (a continuous
# human drawn per seed from the IDM population fitted on the logs, with its
# Ornstein-Uhlenbeck variability: docs/hv_model.md), nominal MPC against GP-MPC at
# p_def = 0.9, 0.95, 0.99 and GP-MPC's oracle (told the human's drawn profile: a
# diagnostic, the value of knowing the human). Otherwise no controller is told which human
# drives: they predict with the pooled model, GP-MPC learns online what this human does
# unexplained. 1000 runs; WLTP is
# sweeps/chance_constraint_wltp.yaml. The result is in
# docs/reproduction.md ("Chance constraint"). Run it with
#   mixsim sweep plan sweeps/chance_constraint.yaml --out results/chance_constraint
#   mixsim sweep run results/chance_constraint && mixsim sweep gather results/chance_constraint
name: chance_constraint
description: EB, 200 sampled humans, nominal MPC against GP-MPC at p_def 0.9 / 0.95 / 0.99 and its oracle.
worlds: [../worlds/emergency_braking.yaml]
set:
  hv.driver.profile: sample
  hv.driver.mode: sample
  on_collision: stop
seeds: {count: 200, first: 1}
controllers:
  - nominal_mpc
  - name: gp_mpc
    axes:
      - {key: controller.extra_params.gp_mpc.p_def, values: [0.9, 0.95, 0.99]}
  - name: gp_mpc
    label: gp_mpc_oracle
    set: {controller.extra_params.gp_mpc.hv_prediction: oracle}
metrics: [distance_m.av1, distance_m.hv, min_gap_av_hv_m, time_below_delta_av_hv_s, slack_integral_m_s,
          cc_satisfaction, cc_satisfaction_attainable, max_drac_mps2.av2_hv, min_ttc_s.av2_hv,
          min_time_headway_s.av2_hv, collisions, solver_failures, fallback_steps, controller_time_s.mean]
