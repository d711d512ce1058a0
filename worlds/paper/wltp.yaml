# The paper's own set-up (ARX+GP human, exact GP, mean, no HV limits, no leader limit), kept to reproduce its tables: docs/reproduction.md.
# WLTP class 3 (paper Sec. VI-C): the 1800 s cycle compressed into 180 s (time scale 10)
# as the lead reference, PCHIP-interpolated and converted to m/s. Every key: docs/worlds.md.
name: wltp_paper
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
  # The learned ARX+GP driver (eq. 10a) with the exact GP's mean, as the paper's simulations drove
  # the HV; `{type: arx}` is eq. (2) alone. See docs/hv_model.md for how well each matches humans.
  driver: {type: arx_gp, model: ../../models/hv_hitl.yaml, gp: exact, mode: mean}
  # The paper's human has no vehicle limits (its ARX+GP asks for up to +-53 m/s^2 here): kept
  # unlimited so this world reproduces the paper's set-up. Without this line the HV is held to
  # the Jeep's limits (docs/worlds.md, hv.limits; docs/physics.md).
  limits: none

# The paper's AVs measure the human exactly (Sec. V-A): no sensor noise.
sensing: perfect

reference:
  type: wltp
  file: ../../data/wltp_class3.csv   # relative to this file
  time_scale: 10

controller:
  name: nominal_mpc
  params: {horizon_steps: 6, q_ref: 5, q_follow: 5, r_acc: 10,
           # the paper's MPC: the ARX (+GP) prediction of the HV, no terminal safe-stopping rows
           hv_prediction: arx, terminal_safe_stop: false}
  # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {model: ../../models/hv_hitl.yaml, gp: fitc, p_def: 0.95}

plant: {type: kinematic}

# The paper's Table III.
paper:
  nominal_mpc:
    distance_m: {av1: 2163.82, av2: 2064.06, hv: 1988.20}
    min_gap_av_hv_m: 10.01
  gp_mpc:
    distance_m: {av1: 2167.64, av2: 2072.58, hv: 2007.16}
    min_gap_av_hv_m: 10.43
