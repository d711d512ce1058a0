# The paper's own set-up (ARX+GP human, exact GP, mean, no HV limits, no leader limit), kept to reproduce its tables: docs/reproduction.md.
# Low-speed braking at the real-time sample time (paper Sec. VI-D): T = 0.25 s,
# v_ref 10 -> 5 m/s at 30 s, R = 15. Every key: docs/worlds.md.
name: realtime_braking_paper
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
  type: steps
  initial_mps: 10
  steps:
    - {t_s: 30, v_mps: 5}

controller:
  name: nominal_mpc
  params: {horizon_steps: 6, q_ref: 5, q_follow: 5, r_acc: 15,
           # the paper's MPC: the ARX (+GP) prediction of the HV, no terminal safe-stopping rows
           hv_prediction: arx, terminal_safe_stop: false}
  # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {model: ../../models/hv_hitl.yaml, gp: fitc, p_def: 0.95}

plant: {type: kinematic}

# The paper gives no distances for this test; GP-MPC's minimum AV-HV gap was 12.12 m,
# about 1 m more than the nominal MPC's (Sec. VI-D).
paper:
  gp_mpc:
    min_gap_av_hv_m: 12.12
