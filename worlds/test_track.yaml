# A test-track traffic jam on the Bullet plant: the paper's field segment (Sec. III-A) is an
# ~850 m stretch with curves and bumps, driven stop-and-go. This track is ours, not a survey of
# that one: four bends of 60-120 m radius, a gentle crest (<= 2 % grades) and six bumps, with a
# 60 m run-in and a 150 m run-out around s = 0 .. 850 m. Every key: docs/worlds.md.
name: test_track
description: Stop-and-go traffic jam on a curved, bumpy ~850 m track; Bullet plant, nominal MPC.
dt_s: 0.1
duration_s: 140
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

# Stop-and-go: three stops and two crawls (~800 m at the reference; the leader obeys it as a
# ceiling and, tracking it with the MPC's lag, drives ~650 m).
reference:
  type: linear
  limit: ceiling   # the jam ahead: the leader may not be faster than it (docs/worlds.md)
  points:
    - {t_s: 0, v_mps: 0}
    - {t_s: 8, v_mps: 7}
    - {t_s: 25, v_mps: 7}
    - {t_s: 31, v_mps: 1.5}
    - {t_s: 37, v_mps: 1.5}
    - {t_s: 45, v_mps: 9}
    - {t_s: 60, v_mps: 9}
    - {t_s: 67, v_mps: 0}
    - {t_s: 73, v_mps: 0}
    - {t_s: 81, v_mps: 10}
    - {t_s: 96, v_mps: 10}
    - {t_s: 103, v_mps: 3}
    - {t_s: 110, v_mps: 3}
    - {t_s: 117, v_mps: 8}
    - {t_s: 128, v_mps: 8}
    - {t_s: 135, v_mps: 0}

# nominal_mpc here; `--set controller.name=gp_mpc` or `mixsim compare` for the others.
controller:
  name: nominal_mpc
  params: {horizon_steps: 6, q_ref: 5, q_follow: 5, r_acc: 10,
           hv_prediction: model, hv_model: ../models/human_hitl.yaml,
           spacing: time_gap, q_spacing: 5, gap_margin_m: 0.2}  # the MPC's own model of the human
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {p_def: 0.95}

plant:
  type: bullet
  physics_dt_s: 0.001
  road:
    friction: 1
    track:
      start_s_m: -60
      half_width_m: 3.6
      segments:              # radius > 0 turns left
        - {straight_m: 110}
        - {arc_m: 95, radius_m: 90}
        - {straight_m: 120}
        - {arc_m: 110, radius_m: -70}
        - {straight_m: 90}
        - {arc_m: 80, radius_m: 60}
        - {straight_m: 130}
        - {arc_m: 70, radius_m: -120}
        - {straight_m: 255}
      elevation:             # a monotone cubic through these points
        - {s_m: -60, z_m: 0}
        - {s_m: 100, z_m: 0.5}
        - {s_m: 250, z_m: 3}
        - {s_m: 400, z_m: 4.5}
        - {s_m: 550, z_m: 2.5}
        - {s_m: 700, z_m: 1}
        - {s_m: 1000, z_m: 0}
      bumps:                 # raised cosines
        - {s_m: 80, length_m: 3, height_m: 0.05}
        - {s_m: 210, length_m: 4, height_m: 0.08}
        - {s_m: 330, length_m: 2, height_m: 0.04}
        - {s_m: 480, length_m: 4, height_m: 0.08}
        - {s_m: 610, length_m: 3, height_m: 0.06}
        - {s_m: 780, length_m: 5, height_m: 0.10}
