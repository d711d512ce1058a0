# models/: human-driver models and learning. No simulator or controller types.
add_library(mixsim_models STATIC arx.cc driver_model.cc)
target_include_directories(mixsim_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_models PUBLIC Eigen3::Eigen)
add_library(mixsim::models ALIAS mixsim_models)
