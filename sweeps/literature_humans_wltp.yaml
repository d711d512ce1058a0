# sweeps/literature_humans.yaml on the WLTP world (180 s), 100 humans.
#   mixsim sweep plan sweeps/literature_humans_wltp.yaml --out results/literature_humans_wltp
#   mixsim sweep run results/literature_humans_wltp && mixsim sweep gather results/literature_humans_wltp
name: literature_humans_wltp
description: WLTP against 100 textbook-IDM humans (sampled), nominal MPC against GP-MPC at p_def 0.95 and its oracle.
worlds: [../worlds/wltp.yaml]
set:
  hv.driver.model: ../sweeps/models/human_literature.yaml   # relative to the world file
  hv.driver.profile: sample
  hv.driver.mode: sample
  on_collision: stop
seeds: {count: 100, first: 1}
controllers:
  - nominal_mpc
  - gp_mpc
  - name: gp_mpc
    label: gp_mpc_oracle
    set: {controller.extra_params.gp_mpc.hv_prediction: oracle}
metrics: [distance_m.av1, distance_m.hv, min_gap_av_hv_m, time_below_delta_av_hv_s, slack_integral_m_s,
          cc_satisfaction, cc_satisfaction_attainable, max_drac_mps2.av2_hv, min_ttc_s.av2_hv,
          min_time_headway_s.av2_hv, collisions, solver_failures, fallback_steps, controller_time_s.mean]
