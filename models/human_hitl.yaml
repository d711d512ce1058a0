# mixsim human-driver model for driver type idm (models/idm/idm_driver.h, docs/hv_model.md):
# IDM (delta = 4) with a reaction delay on the car ahead, a departure reaction, an
# actuation lag and the vehicle limits; gaps are bumper to bumper. Written by
# mixsim train --type idm (models/idm/model_file.cc).
format: mixsim-human-model
version: 2
vehicle: {a_min_mps2: -8, a_max_mps2: 4}
pooled: {v0_mps: 31.03211126673027, time_gap_s: 1.0155364091741363, s0_m: 3.409598048070965, a_max_mps2: 3.956754447957195, b_comf_mps2: 8, reaction_s: 0.7430840656646519, lag_s: 0.064, departure_s: 1.0080151136879771}
profiles:
  RZ: {v0_mps: 31.03211126673027, time_gap_s: 0.8654828703478045, s0_m: 2.337381569698395, a_max_mps2: 3.7296670018823126, b_comf_mps2: 8, reaction_s: 0.7430840656646519, lag_s: 0.064, departure_s: 1.0080151136879771}
  YN: {v0_mps: 31.03211126673027, time_gap_s: 1.0820994607010312, s0_m: 2.4439754461888628, a_max_mps2: 3.6401807888394253, b_comf_mps2: 8, reaction_s: 0.7430840656646519, lag_s: 0.064, departure_s: 1.0080151136879771}
  ZH: {v0_mps: 31.03211126673027, time_gap_s: 1.3292775335261213, s0_m: 2.4054301080415375, a_max_mps2: 4, b_comf_mps2: 8, reaction_s: 0.7430840656646519, lag_s: 0.064, departure_s: 1.0080151136879771}
population:
  keys:
    time_gap_s: {mean_log: 0.07157469966152871, sd_log: 0.27821755906484746, mean_log_se: 0.22474119328554232, min: 0.3, max: 3}
    s0_m: {mean_log: 0.880465801630365, sd_log: 0.24638168246464376, mean_log_se: 0.747737423104869, min: 0.5, max: 10}
    a_max_mps2: {mean_log: 1.331703954591529, sd_log: 0.10315243073317112, mean_log_se: 0.0824246970715361, min: 0.3, max: 4}
  fit: {method: "empirical Bayes: the Laplace approximation of the marginal quasi-likelihood of the drivers' runs (drivers' keys and mean_log integrated out, mean_log ~ N(ln pooled, 1^2)), maximised in sd_log times a Gamma(2, scale 0.25) prior; profiles are the posterior modes", prior_sd_log_mode: 0.25, mean_log_prior_sd: 1, effective_samples: {RZ: 19.61178355125676, YN: 8.205786571755127, ZH: 51.83227305430058}}
stochastic: {ou_theta_s: 4, ou_sigma_mps2: 1.423828125}
provenance:
  seed: 42
  algorithm: "NLopt GN_CRS2_LM (population max(10(d+1), 60), maxeval 4000 max(1, d/6), ftol_rel 1e-9) then LN_BOBYQA (maxeval 3000, xtol_rel 1e-7)"
  loss: "MSE_v/1.8^2 + 0.5 mean((20 ln(max(g_sim,1)/g_log))^2)/11.5^2 + 10 mean(max(0, 6 - g_sim)^2), closed loop"
  pooled_loss: 1.04617448006544
  profile_keys: [time_gap_s, s0_m, a_max_mps2]
  fixed_keys: [b_comf_mps2, lag_s]
  coverage_target: 0.94
  train_coverage_2sigma: 0.9390527475217232
  ensemble_members: 100
  runs:
    - {file: "scenario1_driverYN.csv", driver: "YN", rows_in_file: 1795, rows_used: 1795, cut_at_collision: false}
    - {file: "scenario1_driverZH.csv", driver: "ZH", rows_in_file: 1795, rows_used: 927, cut_at_collision: true}
    - {file: "scenario2_driverRZ.csv", driver: "RZ", rows_in_file: 1795, rows_used: 1795, cut_at_collision: false}
    - {file: "scenario2_driverZH.csv", driver: "ZH", rows_in_file: 1796, rows_used: 1796, cut_at_collision: false}
    - {file: "scenario3_driverRZ.csv", driver: "RZ", rows_in_file: 1795, rows_used: 933, cut_at_collision: true}
    - {file: "scenario3_driverZH.csv", driver: "ZH", rows_in_file: 1795, rows_used: 925, cut_at_collision: true}
