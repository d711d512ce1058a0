# A small sweep for trying `mixsim sweep` and for the tests: 12 runs of 20 simulated
# seconds (docs/sweeps.md): sampled humans (a driver profile drawn per seed, and the
# driver's variability) behind the emergency-braking platoon, two MPC horizons, nominal
# MPC against GP-MPC, three seeds.
#   mixsim sweep plan sweeps/smoke.yaml --out results/smoke
#   mixsim sweep run results/smoke && mixsim sweep gather results/smoke
name: smoke
description: Emergency braking for 20 s, sampled humans, N = 6 and 10, nominal MPC against GP-MPC.
world: ../worlds/emergency_braking.yaml
set:
  duration_s: 20
  hv.driver.profile: sample
  hv.driver.mode: sample
axes:
  - {key: controller.params.horizon_steps, values: [6, 10]}
seeds: {count: 3, first: 1}
controllers:
  - nominal_mpc
  - gp_mpc
metrics: [distance_m.av1, min_gap_av_hv_m, time_below_delta_av_hv_s, controller_time_s.mean]
