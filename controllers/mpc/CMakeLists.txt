add_library(mixsim_mpc STATIC platoon_mpc.cc)
target_link_libraries(mixsim_mpc PUBLIC mixsim_controller_api mixsim_models PkgConfig::IPOPT)
