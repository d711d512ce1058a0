# common/: the bottom layer. Errors with source marks, strict parameter reading (from
# YAML), the one CSV reader, number formatting, SHA-256, the normal quantile, typo detection, the reproducibility tolerances, the process's heap tuning, and the run files' names and
# shared code (run_files: JSON through nlohmann-json). Uses nothing of the project.
find_package(nlohmann_json 3 REQUIRED)
add_library(mixsim_common STATIC
  allocator.cc
  error.cc
  params.cc
  typo.cc
  yaml_params.cc
  csv.cc
  format.cc
  text_file.cc
  interrupt.cc
  sha256.cc
  reproducibility.cc
  normal_quantile.cc
  run_files.cc
)
target_include_directories(mixsim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_common PUBLIC yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json)
add_library(mixsim::common ALIAS mixsim_common)
