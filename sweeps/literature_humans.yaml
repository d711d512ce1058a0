# The chance-constraint question against a population the controllers' prior was not fitted
# to and that is not a model of the logs: IDM humans centred on the textbook parameters, with
# their own spreads and variability (sweeps/models/human_literature.yaml: gentler, longer-gap
# drivers than the logs'), one drawn per seed. The controllers
# still predict with the pooled model of the logs; GP-MPC learns online what this human does
# unexplained. 200 humans on emergency braking; WLTP is sweeps/literature_humans_wltp.yaml.
# The result is in docs/reproduction.md ("Chance constraint").
#   mixsim sweep plan sweeps/literature_humans.yaml --out results/literature_humans
#   mixsim sweep run results/literature_humans && mixsim sweep gather results/literature_humans
name: literature_humans
description: EB against 200 textbook-IDM humans (sampled), nominal MPC against GP-MPC at p_def 0.95 and its oracle.
worlds: [../worlds/emergency_braking.yaml]
set:
  hv.driver.model: ../sweeps/models/human_literature.yaml   # relative to the world file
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
