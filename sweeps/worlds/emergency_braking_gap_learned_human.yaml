# worlds/emergency_braking.yaml with another human behind the platoon: the gap_learned
# model of the logs (the IDM plus a correction fitted on rollout error, docs/hv_model.md),
# a profile drawn per seed from its population, with its OU variability. A human the MPCs'
# prior (the pooled IDM) was not fitted to, for sweeps/other_humans_gap_learned.yaml.
# Every key: docs/worlds.md.
name: emergency_braking_gap_learned_human
description: Emergency braking behind a sampled gap_learned human (the IDM plus a correction learned on rollout error, a profile and its OU drawn per seed).
dt_s: 0.1
duration_s: 130
seed: 1

platoon:
  delta_m: 10            # Δ: minimum gap between consecutive vehicles
  limits: {v_min_mps: 0, v_max_mps: 37, a_min_mps2: -4, a_max_mps2: 4}
  avs:                   # leader first; 1.2 Δ apart (Sec. VI-A)
    - {p0_m: 0, v0_mps: 0}
    - {p0_m: -12, v0_mps: 0}

hv:
  p0_m: -24
  v0_mps: 0
  driver: {type: gap_learned, model: ../../models/human_hitl_gap_learned.yaml, profile: sample, mode: sample}

reference:
  type: steps
  limit: ceiling         # an emergency: v_ref is also the leader's hard speed ceiling (docs/worlds.md)
  initial_mps: 35
  steps:
    - {t_s: 40, v_mps: 20}
    - {t_s: 80, v_mps: 10}
    - {t_s: 100, v_mps: 2}
    - {t_s: 120, v_mps: 0}

controller:
  name: nominal_mpc
  params:
    horizon_steps: 6     # N
    q_ref: 5             # Q1
    q_follow: 5          # Q2
    r_acc: 10            # R
    # The MPC's own model of the human: the pooled profile fitted on the HITL logs (it is
    # never told which human drives; controllers/README.md, "Predicting the human").
    hv_prediction: model
    hv_model: ../../models/human_hitl.yaml
    # The platoon keeps a time-gap spacing (12 m + 0.6 s v) and 0.2 m over Delta against
    # its sensors' noise (controllers/README.md, "Spacing").
    spacing: time_gap
    q_spacing: 5
    gap_margin_m: 0.2
  # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {p_def: 0.95}   # learns the human it follows online (controllers/README.md)

plant: {type: kinematic}
