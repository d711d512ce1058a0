# The GP-MPC core is a static library too, so tests can drive it without the plugin.
add_library(mixsim_gp_mpc STATIC gp_mpc.cc)
target_link_libraries(mixsim_gp_mpc PUBLIC mixsim_mpc mixsim_models)
mixsim_add_controller(gp_mpc SOURCES register.cc LIBS mixsim_gp_mpc)
