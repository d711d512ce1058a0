mixsim_add_controller(acc SOURCES acc.cc)
