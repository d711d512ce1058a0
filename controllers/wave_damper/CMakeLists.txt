# The wave-dampening laws of Stern et al. (2018), a static core shared by the plugins
# follower_stopper and pi_saturation (as mpc/ is by nominal_mpc and gp_mpc).
add_library(mixsim_wave_damper STATIC wave_damper.cc)
target_link_libraries(mixsim_wave_damper PUBLIC mixsim_controller_api)
set_target_properties(mixsim_wave_damper PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
