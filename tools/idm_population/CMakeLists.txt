# The idm population's studies (docs/hv_model.md): a program run by hand, not a test.
add_executable(idm_population_study idm_population_study.cc)
target_link_libraries(idm_population_study PRIVATE mixsim_models)
