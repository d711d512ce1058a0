# A cooperative platoon: six AVs under CACC after Ploeg et al. (time gap 0.7 s) with
# their commanded accelerations sent over a V2V channel with 0.15 s of delay, a human
# behind them. From equilibrium at 20 m/s the leader's reference dips to 15 m/s for 10 s:
# the disturbance each follower passes back is the string-stability measure
# (speed_amplification_l2 / _linf, docs/worlds.md "String stability"). Every key: docs/worlds.md.
#   mixsim run worlds/cacc_platoon.yaml
#   mixsim compare worlds/cacc_platoon.yaml --controllers cacc,acc
name: cacc_platoon
description: Six AVs under Ploeg CACC (h = 0.7 s, V2V delay 0.15 s), a leader speed dip 20 -> 15 -> 20 m/s, a human behind.
dt_s: 0.05
duration_s: 80
seed: 1

platoon:
  delta_m: 10
  limits: {v_min_mps: 0, v_max_mps: 37, a_min_mps2: -4, a_max_mps2: 4}
  count: 6
  spacing_m: 26          # the CACC's equilibrium at 20 m/s: 12 m + 0.7 s x 20 m/s
  v0_mps: 20

hv:
  p0_m: -161             # 31 m behind the last AV: the pooled human's equilibrium gap at 20 m/s
  v0_mps: 20
  driver: {type: idm, model: ../models/human_hitl.yaml, profile: pooled, mode: mean}

v2v: {delay_s: 0.15}     # every control step, no loss; try loss: 0.3

reference:
  type: steps
  initial_mps: 20
  steps:
    - {t_s: 10, v_mps: 15}
    - {t_s: 20, v_mps: 20}

controller:
  name: cacc
  params: {law: ploeg, time_gap_s: 0.7}
  extra_params:
    # The same string under a radar-only ACC with a short time gap (controllers/acc/README.md),
    # from the same equilibrium (20 m + 0.3 s x 20 m/s = 26 m).
    acc: {inherit_params: false, time_gap_s: 0.3, standstill_m: 20}
