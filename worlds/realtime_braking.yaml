# Low-speed braking at the real-time sample time (paper Sec. VI-D): T = 0.25 s,
# v_ref 10 -> 5 m/s at 30 s, R = 15. Every key: docs/worlds.md.
name: realtime_braking
description: Paper Sec. VI-D, nominal MPC; T = 0.25 s, 60 s from rest.
dt_s: 0.25
duration_s: 60
seed: 1

platoon:
  delta_m: 10
  limits: {v_min_mps: 0, v_max_mps: 37, a_min_mps2: -4, a_max_mps2: 4}
  avs:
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
  initial_mps: 10
  steps:
    - {t_s: 30, v_mps: 5}

controller:
  name: nominal_mpc
  params: {horizon_steps: 6, q_ref: 5, q_follow: 5, r_acc: 15,
           hv_prediction: model, hv_model: ../models/human_hitl.yaml,
           spacing: time_gap, q_spacing: 5, gap_margin_m: 0.2}  # the MPC's own model of the human
  # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {p_def: 0.95}   # learns the human it follows online (controllers/README.md; residual_model: a GP too)

plant: {type: kinematic}

# The paper gives no distances for this test; GP-MPC's minimum AV-HV gap was 12.12 m,
# about 1 m more than the nominal MPC's (Sec. VI-D).
paper:
  gp_mpc:
    min_gap_av_hv_m: 12.12
