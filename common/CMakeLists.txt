# common/: the bottom layer. Errors with source marks, strict parameter reading (from
# YAML), the one CSV reader, number formatting, SHA-256. Uses nothing of the project.
add_library(mixsim_common STATIC
  error.cc
  params.cc
  yaml_params.cc
  csv.cc
  format.cc
  sha256.cc
)
target_include_directories(mixsim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_common PUBLIC yaml-cpp::yaml-cpp)
add_library(mixsim::common ALIAS mixsim_common)
