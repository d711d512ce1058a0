# mixsim human-driver model: the ARX of eq. (2) plus a GP correction of its residual
# (eq. 3b). GP input (v^H_{k-1}, v^{N_a}_{k-1}) in m/s, target r_k = v^H_k - ARX_k in m/s.
# Written by models/arx_gp/model_file.cc; FITC's w and B are recomputed from these at load.
format: mixsim-hv-model
version: 1
provenance:
  seed: 1
  first_sample: 4
  subsample: 5
  offset: 0
  restarts: 5
  inducing_points: 3
  exact_log_marginal_likelihood: -2274.3570269726574
  fitc_log_marginal_likelihood: -2364.900477627398
  runs:
    - {file: "scenario1_driverYN.csv", rows_in_file: 1795, rows_used: 1795, pairs: 359, cut_at_collision: false}
    - {file: "scenario1_driverZH.csv", rows_in_file: 1795, rows_used: 927, pairs: 185, cut_at_collision: true}
    - {file: "scenario2_driverRZ.csv", rows_in_file: 1795, rows_used: 1795, pairs: 359, cut_at_collision: false}
    - {file: "scenario2_driverZH.csv", rows_in_file: 1796, rows_used: 1796, pairs: 359, cut_at_collision: false}
    - {file: "scenario3_driverRZ.csv", rows_in_file: 1795, rows_used: 933, pairs: 186, cut_at_collision: true}
    - {file: "scenario3_driverZH.csv", rows_in_file: 1795, rows_used: 925, pairs: 185, cut_at_collision: true}
arx:
  c: [-3.0227, 3.3543, -1.6329, 0.3014]
  b: [0.0063, -0.0303, 0.0495, -0.0254]
kernel:
  length_scale_mps: [3.195090330797638, 0.7788521245302215]
  signal_std_mps: 2.8702263737070433
  noise_std_mps: 0.8626132708742228
fitc:
  jitter_rel: 1e-08
  inducing_inputs:
    - [10.631487276809397, 9.998642441244023]
    - [20.7231278105418, 21.154419137993234]
    - [13.52906413266466, 14.978400166774094]
training_set:
  inputs:
    - [0, 1.36]
    - [0, 6.8]
    - [0, 13.21]
    - [1.51, 18.67]
    - [3.92, 22.4]
    - [6.27, 24.25]
    - [8.38, 24.57]
    - [10.74, 23.88]
  targets:
    - 0.00044421370806000185
    - -0.06319207534999262
    - -0.7015240488833854
    - -0.21410504845067457
    - -0.09229352060003038
    - -0.5711589555681247
    - -1.313993299794486
    - -1.776288129139001
