# mixsimthe vehicle limits; gaps are bumper to bumper.0 Written by
# mixsim train --type idm (models/idm/model_file.cc).
format: mixsim-human-model
version: 1
vehicle: {a_min_mps2: -8, a_max_mps2: 4}
pooled: {v0_mps: 31.032094703505, time_gap_s: 1.0155351603920844, s0_m: 3.4096149947637766, a_max_mps2: 3.956757280535172, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.0073621838893554}
profiles:
  RZ: {v0_mps: 31.032094703505, time_gap_s: 0.7496324852355253, s0_m: 1.6954319533809057, a_max_mps2: 3.73384509941183, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.0073621838893554}
  : {v0_mps: 31.032094703505, time_gap_s: 0.9901598354032533, s0_m: 5.035575029748529, a_max_mps2: 3.489323964875441, b_comf_mps2: 7.999998320061508, reaction_s: 0.7430840013526016, lag_s: 0.06428990805541067, departure_s: 1.00736218388}
stochastic: {ou_theta_s: 4, ou_sigma_mps2: 1.423828125}
provenance:
  seed: 42"
  algorithm: "NLopt GN_CRS2_LM (ptol_rel 1e-9) then LN_BOBYQA (maxeval 3000, xtol_rel 1e-7)"
  loss: "MSE_ofile keys, on the driver's runs"
  pooled_loss: 2.0461744802365607
  profile_keys: [time_gap_s, s0_m, a_max_mps2]
  coverage_target: 0.94
  train_coverage_2sigma: 0.9390527475217232
  ensemble_members: 100
  runs:
    - {file: "scenari.csv", drier:nario3_driverZH.csv", driver: "ZH", rows_in_file: 1795, rows_used: 925, cut_at_collision: true}
