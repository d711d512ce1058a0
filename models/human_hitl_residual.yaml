# mixsim residual acceleration model (models/residual_gp/residual_gp.h, docs/hv_model.md): a GP over
# what the human perceives (gap, speed, relative speed), FITC on the inducing grid, plus an OU process
# and white noise, learned on the HITL logs against the prior below. Written by mixsim train --type
# residual_gp (models/residual_gp/model_file.cc).
format: mixsim-residual-gp
version: 1
prior: {model: "human_hitl.yaml", profile: "pooled"}
kernel: {gap_length_m: 8.719278428824891, speed_length_mps: 5.74406925007278, rel_speed_length_mps: 5.4464167836694255, signal_std_mps2: 2.6189372762566796}
eta: {std_mps2: 1.8378425593992684, theta_s: 0.5102558484600939}
white_std_mps2: 0.04714012480051416
inducing_grid: {gap_m: [5, 15, 30, 60], v_mps: [0, 10, 20, 30], rel_speed_mps: [-3, 0, 3]}
provenance:
  runs: ["scenario1_driverYN.csv", "scenario1_driverZH.csv", "scenario2_driverRZ.csv", "scenario2_driverZH.csv", "scenario3_driverRZ.csv", "scenario3_driverZH.csv"]
  samples: 1617
  subsample: 5
  neg_log_likelihood: 3295.353862302732
  algorithm: "exact GP per run, NLopt LN_BOBYQA on the log hyperparameters from 3 starts, maxeval 600 each"
