cmake_minimum_required(VERSION 3.25)
project(mixsim VERSION 0.1.0 DESCRIPTION "Mixed-traffic platoon simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIXSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MIXSIM_BUILD_BENCH "Build the benchmark programs under bench/" ON)
option(MIXSIM_BUILD_TOOLS "Build the study programs under tools/ (tools/idm_population, tools/drac_bound)" ON)
option(MIXSIM_WERROR "Treat compiler warnings as errors" OFF)
option(MIXSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MIXSIM_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; everything under ASan+UBSan)" OFF)

# Executables in bin/, controller plugins in lib/mixsim/plugins/: the same relative
# layout in the build tree and in an install, so the loader finds plugins from the
# executable's own location in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(MIXSIM_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/mixsim/plugins)

add_compile_options(-Wall -Wextra -Wpedantic
  # Bit-identical results need the compiler not to fuse a*b+c into FMA
  # (platform notes: -march=native broke Bullet's bit-identity that way).
  -ffp-contract=off
  # GCC 12 reports false -Wdangling-pointer warnings inside yaml-cpp 0.7's inline
  # node code (yaml-cpp/node/impl.h); they are not in our code.
  -Wno-dangling-pointer
  # GCC 12 bug 105329: false -Wrestrict on `"literal" + std::string` in libstdc++.
  -Wno-restrict)
if(MIXSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(MIXSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(MIXSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MIXSIM_FUZZ needs clang (libFuzzer); use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -Wno-unknown-warning-option)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MixsimDeps)
include(MixsimHelpers)

add_subdirectory(common)
add_subdirectory(models)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)

if(MIXSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MIXSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MIXSIM_BUILD_TOOLS)
  add_subdirectory(tools/idm_population)
  add_subdirectory(tools/drac_bound)
endif()
if(MIXSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

include(GNUInstallDirs)
install(TARGETS mixsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${MIXSIM_PLUGIN_DIR}/ DESTINATION ${CMAKE_INSTALL_LIBDIR}/mixsim/plugins
        FILES_MATCHING PATTERN "*.so")
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mixsim/worlds)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mixsim/data)
