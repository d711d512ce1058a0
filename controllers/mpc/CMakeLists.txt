# The MPC core of eq. (17), shared by the nominal_mpc and gp_mpc plugins.
add_library(mixsim_mpc STATIC
  mpc_config.cc
  qp.cc
  platoon_qp.cc
  condensed_qp.cc
  ipopt_qp_solver.cc
  fallback.cc
  feasibility.cc
  platoon_mpc.cc
  terminal_set.cc
  human_predictor.cc
  nominal.cc)
target_link_libraries(mixsim_mpc PUBLIC mixsim_controller_api mixsim_models Eigen3::Eigen
                      PRIVATE PkgConfig::IPOPT)
# Linked into plugin modules: keep its symbols out of their dynamic symbol tables.
set_target_properties(mixsim_mpc PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
