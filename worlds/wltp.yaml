# WLTP class 3 (paper Sec. VI-C): the 1800 s cycle compressed into 180 s (time scale 10)
# as the lead reference, PCHIP-interpolated and converted to m/s. Every key: docs/worlds.md.
name: wltp
description: Paper Sec. VI-C, nominal MPC; WLTP class 3 compressed 10x, T = 0.1 s from rest.
dt_s: 0.1
duration_s: 180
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
  type: wltp
  file: ../data/wltp_class3.csv   # relative to this file
  time_scale: 10

controller:
  name: nominal_mpc
  params: {horizon_steps: 6, q_ref: 5, q_follow: 5, r_acc: 10,
           hv_prediction: model, hv_model: ../models/human_hitl.yaml,
           spacing: time_gap, q_spacing: 5, gap_margin_m: 0.2}  # the MPC's own model of the human
  # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {p_def: 0.95}   # learns the human it follows online (controllers/README.md; residual_model: a GP too)

plant: {type: kinematic}

# The paper's Table III.
paper:
  nominal_mpc:
    distance_m: {av1: 2163.82, av2: 2064.06, hv: 1988.20}
    min_gap_av_hv_m: 10.01
  gp_mpc:
    distance_m: {av1: 2167.64, av2: 2072.58, hv: 2007.16}
    min_gap_av_hv_m: 10.43
