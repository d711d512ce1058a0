# Emergency braking (paper Sec. VI-B): the lead reference drops 35 -> 20 -> 10 -> 2 -> 0 m/s
# while a human drives behind the two-AV platoon. Every key: docs/worlds.md.
name: emergency_braking
description: Paper Sec. VI-B, nominal MPC; 130 s at T = 0.1 s from rest.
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
  # The gap-aware human fitted in closed loop on the HITL logs (IDM with a reaction delay, pooled
  # profile, its mean; docs/hv_model.md), held to the Jeep's limits (hv.limits; docs/physics.md).
  # The paper's ARX+GP human: worlds/paper/ (docs/reproduction.md).
  driver: {type: idm, model: ../models/human_hitl.yaml, profile: pooled, mode: mean}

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
    hv_model: ../models/human_hitl.yaml
    # The platoon keeps a time-gap spacing (12 m + 0.6 s v) and 0.2 m over Delta against
    # its sensors' noise (controllers/README.md, "Spacing").
    spacing: time_gap
    q_spacing: 5
    gap_margin_m: 0.2
  # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {p_def: 0.95}   # learns the human it follows online (controllers/README.md; residual_model: a GP too)

plant: {type: kinematic}

# The paper's Table II, printed next to our figures (our HV model differs: docs/reproduction.md).
paper:
  nominal_mpc:
    distance_m: {av1: 2413.70, av2: 2403.69, hv: 2349.44}
    min_gap_av_hv_m: 10.07
  gp_mpc:
    distance_m: {av1: 2423.99, av2: 2413.49, hv: 2358.05}
    min_gap_av_hv_m: 10.93
