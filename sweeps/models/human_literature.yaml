# A human population the controllers' prior was not fitted to (for sweeps/literature_humans.yaml):
# hand-set, not trained. The IDM centred on the textbook parameters (Treiber, Hennecke &
# Helbing 2000, Phys. Rev. E 62, 1805; Treiber & Kesting 2013, Traffic Flow Dynamics, ch. 11:
# T 1.5 s, s0 2 m, a 1.0 m/s^2, b 1.5 m/s^2), between-driver spreads of our choosing (sd of
# ln x 0.30-0.35 for T, s0, a, b), a reaction time of 0.6 s, an actuation lag of 0.2 s and a
# faster, smaller Ornstein-Uhlenbeck variability than the logs' (theta 2 s, sigma 0.4 m/s^2).
# Gentler, longer-gap drivers than the logs' (pooled T 1.02 s, a 3.96 m/s^2, b 8 m/s^2,
# reaction 0.74 s, OU 4 s / 1.42 m/s^2; models/human_hitl.yaml). Chosen before the study's
# runs by one plausibility check, `drac_bound` (tools/drac_bound) behind a platoon that slows
# at 0.5 m/s^2: with a reaction time of 0.9 s (varied, or fixed) 3-11 of 100 such humans
# rear-end it, with OU sigma 0.8 m/s^2 the noise outweighs a = 1 m/s^2; with these, none do.
format: mixsim-human-model
version: 2
vehicle: {a_min_mps2: -8, a_max_mps2: 4}
pooled: {v0_mps: 33.3, time_gap_s: 1.5, s0_m: 2, a_max_mps2: 1, b_comf_mps2: 1.5, reaction_s: 0.6, lag_s: 0.2, departure_s: 1}
profiles: {}
population:
  keys:
    time_gap_s: {mean_log: 0.4054651081081644, sd_log: 0.3, mean_log_se: 0, min: 0.3, max: 3}
    s0_m: {mean_log: 0.6931471805599453, sd_log: 0.3, mean_log_se: 0, min: 0.5, max: 10}
    a_max_mps2: {mean_log: 0.0, sd_log: 0.35, mean_log_se: 0, min: 0.3, max: 4}
    b_comf_mps2: {mean_log: 0.4054651081081644, sd_log: 0.3, mean_log_se: 0, min: 0.3, max: 8}
  fit: {method: "hand-set from the literature (see the header), not fitted", prior_sd_log_mode: 0, mean_log_prior_sd: 0, effective_samples: {}}
stochastic: {ou_theta_s: 2, ou_sigma_mps2: 0.4}
provenance:
  seed: 0
  algorithm: "none: hand-set"
  loss: "none"
  pooled_loss: 0
  profile_keys: []
  fixed_keys: []
  coverage_target: 0
  train_coverage_2sigma: 0
  ensemble_members: 1
  runs: []
