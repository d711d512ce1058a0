# One helper per artifact kind.

# mixsim_add_controller(NAME SOURCES... [LIBS ...])
# Builds controllers/<NAME>/ as the shared library mixsim_controller_<NAME>.so in the
# plugin directory. The library must define the exported descriptor symbol
# (see controllers/api/controller.h, MIXSIM_DEFINE_CONTROLLER).
function(mixsim_add_controller name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target mixsim_controller_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE mixsim_controller_api ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${MIXSIM_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  add_library(mixsim::controller_${name} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY MIXSIM_CONTROLLERS ${target})
endfunction()

# mixsim_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [MANUAL])
# One GoogleTest executable per test source group, registered with ctest (MANUAL: built
# only, for a script that runs it in an environment of its own).
function(mixsim_add_test name)
  cmake_parse_arguments(ARG "MANUAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MIXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MIXSIM_PLUGIN_DIR="${MIXSIM_PLUGIN_DIR}"
    MIXSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  get_property(plugins GLOBAL PROPERTY MIXSIM_CONTROLLERS)
  if(plugins)
    add_dependencies(${name} ${plugins})
  endif()
  if(ARG_MANUAL)
    return()
  endif()
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

# mixsim_add_bench(NAME SOURCES... [LIBS ...]): a benchmark program (not a test).
function(mixsim_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    MIXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MIXSIM_PLUGIN_DIR="${MIXSIM_PLUGIN_DIR}")
endfunction()
