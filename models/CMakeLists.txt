# models/: human-driver models and learning. No simulator or controller types.
add_library(mixsim_models STATIC arx.cc driver_model.cc)
target_include_directories(mixsim_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_models PUBLIC mixsim_common Eigen3::Eigen)
add_library(mixsim::models ALIAS mixsim_models)

# Learned driver model: GP regression and its training (NLopt), the HITL data
# protocol and the ARX+GP model file (yaml-cpp). Both libraries stay PRIVATE: no
# public header of models/ includes them.
find_package(NLopt CONFIG REQUIRED)
target_sources(mixsim_models PRIVATE gp.cc gp_train.cc hitl_data.cc hv_model.cc)
target_link_libraries(mixsim_models PRIVATE NLopt::nlopt yaml-cpp::yaml-cpp)
