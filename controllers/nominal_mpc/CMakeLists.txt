mixsim_add_controller(nominal_mpc SOURCES register.cc LIBS mixsim_mpc)
