# mixsim residual acceleration model (models/residual_gp/residual_gp.h, docs/hv_model.md): a GP over
# what the human perceives (gap, speed, relative speed), FITC on the inducing grid, plus an OU process
# and white noise, learned on the HITL logs against the prior below. Written by mixsim train --type
# residual_gp (models/residual_gp/model_file.cc).
format: mixsim-residual-gp
version: 1
prior: {model: "human_hitl.yaml", profile: "pooled"}
kernel: {gap_length_m: 7.474781870734915, speed_length_mps: 4.768637850918334, rel_speed_length_mps: 4.427100776624883, signal_std_mps2: 2.549826170064143}
eta: {std_mps2: 1.423828125, theta_s: 4}
white_std_mps2: 0.01
inducing_grid: {gap_m: [5, 10, 18, 30, 50], v_mps: [0, 6, 12, 18, 25, 33], rel_speed_mps: [-2.5, 2.5]}
provenance:
  runs: ["scenario1_driverYN.csv", "scenario1_driverZH.csv", "scenario2_driverRZ.csv", "scenario2_driverZH.csv", "scenario3_driverRZ.csv", "scenario3_driverZH.csv"]
  samples: 1617
  subsample: 5
  neg_log_likelihood: 3354.557761403713
  label_noise_std_mps2: 1.4463780718843735
  algorithm: "exact GP per run, NLopt LN_BOBYQA on the log hyperparameters from 3 starts, maxeval 600 each; eta held at the prior's OU"
