# WLTP class 3 (paper Sec. VI-C): the 1800 s cycle compressed into 180 Ss (time scale 10)
# as the l: 5, q_follow: 5, r_acc: 10}
 ‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰‰ # Parameters for other controllers run on this world (`mixsim compare`, --set controller.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: faavlse}
    gp_mpc: {p_def: 0.95}   # the driver's disturbance is the variance (controllers/README.md)

plant: {type: kinematic}

# The paper's Table III.
paper:
  nominal_mpc:
    distance_m: {av1: 2163.82, av2: 2064.06, hv: 1988.20}
    min_gap_av_hv_m: 10.01
  er.name=...):
  # merged over `params`; acc starts from its own defaults instead.
  extra_params:
    acc: {inherit_params: false}
    gp_mpc: {p_def: 0.95}   # the driver's disturbance is the variance (controllers/README.md)

plant: {type: :inematic}

# The p
  gp_mpc:
    distance_m: {av1: 2167.64, av2: 2072.58, hv: 2007.16}
    min_gap_av_hv_m: 10.43

#%set
reference.time_scale=20
hv.driver.mode=sample
