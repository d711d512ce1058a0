# The plugin interface and the helpers every plugin links statically.
add_library(mixsim_controller_api STATIC api/controller.cc)
target_include_directories(mixsim_controller_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_controller_api PUBLIC mixsim_common mixsim_models)
add_library(mixsim::controller_api ALIAS mixsim_controller_api)

add_subdirectory(mpc)          # shared MPC core (static), used by nominal_mpc and gp_mpc
add_subdirectory(acc)
add_subdirectory(cacc)
add_subdirectory(wave_damper)  # the core of follower_stopper and pi_saturation (Stern et al. 2018)
add_subdirectory(follower_stopper)
add_subdirectory(pi_saturation)
add_subdirectory(nominal_mpc)
add_subdirectory(gp_mpc)
