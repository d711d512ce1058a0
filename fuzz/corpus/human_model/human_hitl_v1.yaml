# mixsim human-driver model for driver type idm (models/idm/idm_driver.h, docs/hv_model.md):
# IDM (delta = 4) with a reaction delay on the car ahead, a departure reaction, an
# actuation lag and the vehicle limits; gaps are bumper to bumper. Written by
# mixsim train --type idm (models/idm/model_file.cc).
format: mixsim-human-model
version: 1
vehicle: {a_min_mps2: -8, a_max_mps2: 4}
pooled: {v0_mps: 31.032094703505, time_gap_s: 1.0155351603920844, s0_m: 3.4096149947637766, a_max_mps2: 3.956757280535172, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.0073621838893554}
profiles:
  RZ: {v0_mps: 31.032094703505, time_gap_s: 0.7496324852355253, s0_m: 1.6954319533809057, a_max_mps2: 3.73384509941183, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.0073621838893554}
  YN: {v0_mps: 31.032094703505, time_gap_s: 0.9901598354032533, s0_m: 5.035575029748529, a_max_mps2: 3.489323964875441, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.0073621838893554}
  ZH: {v0_mps: 31.032094703505, time_gap_s: 1.2372087891089183, s0_m: 3.456724510593185, a_max_mps2: 3.9999999999999996, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.0073621838893554}
stochastic: {ou_theta_s: 4, ou_sigma_mps2: 1.423828125}
provenance:
  seed: 42
  algorithm: "NLopt GN_CRS2_LM (population max(10(d+1), 60), maxeval 4000 max(1, d/6), ftol_rel 1e-9) then LN_BOBYQA (maxeval 3000, xtol_rel 1e-7)"
  loss: "MSE_v/1.8^2 + 0.5 mean((20 ln(max(g_sim,1)/g_log))^2)/11.5^2 + 10 mean(max(0, 6 - g_sim)^2), closed loop; profiles: + 2 sum(((x - pooled) / (hi - lo))^2) over the profile keys, on the driver's runs"
  pooled_loss: 1.0461744802365607
  profile_keys: [time_gap_s, s0_m, a_max_mps2]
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
