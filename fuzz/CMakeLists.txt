# fuzz/: one libFuzzer target per reader (fuzz/README.md), built only with
# -DMIXSIM_FUZZ=ON and clang (the `fuzz` preset). Each is mixsim_fuzz_<target> in bin/.
add_library(mixsim_fuzz_util STATIC fuzz_util.cc)
target_include_directories(mixsim_fuzz_util PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mixsim_fuzz_util PRIVATE MIXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(mixsim_add_fuzz name)
  add_executable(mixsim_fuzz_${name} ${name}_fuzz.cc)
  target_link_libraries(mixsim_fuzz_${name} PRIVATE mixsim_fuzz_util ${ARGN})
  target_link_options(mixsim_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

mixsim_add_fuzz(world_loader mixsim_sim)
mixsim_add_fuzz(hv_model mixsim_models)
mixsim_add_fuzz(human_model mixsim_models)
mixsim_add_fuzz(gap_learned_model mixsim_models)
mixsim_add_fuzz(reference_csv mixsim_sim)
mixsim_add_fuzz(hitl_data mixsim_models)
mixsim_add_fuzz(csv mixsim_common)
mixsim_add_fuzz(run_log mixsim_render)
mixsim_add_fuzz(track_csv mixsim_render)
mixsim_add_fuzz(manifest mixsim_common)
mixsim_add_fuzz(comparison mixsim_common)

add_custom_target(mixsim_fuzz_all DEPENDS
  mixsim_fuzz_world_loader mixsim_fuzz_hv_model mixsim_fuzz_human_model mixsim_fuzz_gap_learned_model
  mixsim_fuzz_reference_csv mixsim_fuzz_hitl_data mixsim_fuzz_csv mixsim_fuzz_run_log
  mixsim_fuzz_track_csv mixsim_fuzz_manifest mixsim_fuzz_comparison)
