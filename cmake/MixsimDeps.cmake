# Every dependency is a Debian 12 package (scripts/setup-deps.sh installs them);
# discovery follows docs/platform-notes of the project (see README).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Eigen sizes its matrix-product blocks from the CPU's cache sizes, read with cpuid at
# run time, and the blocking sets the order of the sums: the same build gave other
# bits on a CPU with other caches (docs/reliability.md, "Reproducibility"). Without
# cpuid it takes its fixed defaults on every machine.
target_compile_definitions(Eigen3::Eigen INTERFACE EIGEN_NO_CPUID)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Ipopt 3.11's headers need HAVE_CSTDDEF or they stop with "don't have header file for stddef".
target_compile_definitions(PkgConfig::IPOPT INTERFACE HAVE_CSTDDEF)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
if(MIXSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MIXSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
# render/: off-screen GL (OSMesa exports every GL entry point) and H.264 through FFmpeg.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# Debian's libstb.so holds the stb implementations (truetype, image, image_write).
find_library(STB_LIBRARY stb REQUIRED)
# Bullet ships no usable CMake config on Debian (its config names a library that is not
# installed): CMake's module, wrapped in an INTERFACE target.
find_package(Bullet REQUIRED)
if(NOT TARGET mixsim::bullet)
  add_library(mixsim_bullet INTERFACE)
  target_include_directories(mixsim_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(mixsim_bullet INTERFACE ${BULLET_LIBRARIES})
  add_library(mixsim::bullet ALIAS mixsim_bullet)
endif()
