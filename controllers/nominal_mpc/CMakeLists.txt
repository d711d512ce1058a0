mixsim_add_controller(nominal_mpc SOURCES nominal_mpc.cc LIBS mixsim_mpc)
