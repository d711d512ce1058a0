mixsim_add_test(arx_test SOURCES models/arx_test.cc LIBS mixsim_models)
mixsim_add_test(params_test SOURCES controllers/params_test.cc LIBS mixsim_controller_api)
mixsim_add_test(mpc_test SOURCES controllers/mpc_test.cc LIBS mixsim_mpc)
mixsim_add_test(reference_test SOURCES sim/reference_test.cc LIBS mixsim_sim)
mixsim_add_test(world_loader_test SOURCES sim/world_loader_test.cc LIBS mixsim_sim)
mixsim_add_test(plugin_loader_test SOURCES sim/plugin_loader_test.cc LIBS mixsim_sim)
mixsim_add_test(simulation_test SOURCES sim/simulation_test.cc LIBS mixsim_sim)
mixsim_add_test(cli_test SOURCES app/cli_test.cc LIBS mixsim_sim)
add_dependencies(cli_test mixsim)

# Broken plugins for the loader's error paths, in their own directory (never in the
# real plugin directory, so `mixsim` cannot pick them up).
set(MIXSIM_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
foreach(bad bad_version bad_size no_symbol wrong_name)
  add_library(mixsim_controller_${bad} MODULE sim/plugins/${bad}.cc)
  target_link_libraries(mixsim_controller_${bad} PRIVATE mixsim_controller_api)
  set_target_properties(mixsim_controller_${bad} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${MIXSIM_TEST_PLUGIN_DIR} CXX_VISIBILITY_PRESET hidden)
  add_dependencies(plugin_loader_test mixsim_controller_${bad})
endforeach()
configure_file(sim/plugins/not_elf.txt ${MIXSIM_TEST_PLUGIN_DIR}/mixsim_controller_not_elf.so COPYONLY)
target_compile_definitions(plugin_loader_test PRIVATE MIXSIM_TEST_PLUGIN_DIR="${MIXSIM_TEST_PLUGIN_DIR}")
