# models/: human-driver models and learning. No simulator or controller types.
# One folder per driver type (arx/, arx_gp/, idm/, gap_learned/), each an entry of the factory table in
# driver_factory.cc; gp*, hitl_data are shared by the learned types.
add_library(mixsim_models STATIC
  driver_factory.cc human_prior.cc
  residual_gp/residual_gp.cc residual_gp/online_residual.cc residual_gp/noise_scale.cc
  arx.cc arx/arx_driver.cc arx/driver_type.cc)
target_include_directories(mixsim_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_models PUBLIC mixsim_common Eigen3::Eigen)
add_library(mixsim::models ALIAS mixsim_models)

# Learned driver model: GP regression and its training (NLopt), the HITL data
# protocol, the ARX+GP model file (yaml-cpp) and its evaluation report (nlohmann-json).
# These libraries stay PRIVATE: no public header of models/ includes them.
find_package(NLopt CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_sources(mixsim_models PRIVATE
  gp.cc gp_train.cc hitl_data.cc
  arx_gp/arx_gp_model.cc arx_gp/model_file.cc arx_gp/arx_gp_driver.cc arx_gp/driver_type.cc
  arx_gp/training.cc arx_gp/evaluation.cc
  closed_loop.cc
  idm/idm_driver.cc idm/idm_params_io.cc idm/model_file.cc idm/driver_type.cc idm/training.cc
  idm/evaluation.cc idm/population.cc idm/population_fit.cc
  gap_learned/correction.cc gap_learned/gap_learned_driver.cc gap_learned/model_file.cc
  gap_learned/driver_type.cc gap_learned/training.cc gap_learned/evaluation.cc
  residual_gp/model_file.cc residual_gp/training.cc)
target_link_libraries(mixsim_models PRIVATE NLopt::nlopt yaml-cpp::yaml-cpp
  nlohmann_json::nlohmann_json)
