# sim/: world spec, plants, the loop, logging, metrics, plugin loading. No GL, no FFmpeg.
set(MIXSIM_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/sim/version.h)
add_custom_target(mixsim_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${MIXSIM_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${MIXSIM_VERSION_HEADER}
  COMMENT "Recording the git revision")

add_library(mixsim_sim STATIC
  reference.cc
  track.cc
  track_loader.cc
  world_spec.cc
  world_loader.cc
  plugin_loader.cc
  kinematic_plant.cc
  collisions.cc
  simulation.cc
  v2v_channel.cc
  metrics.cc
  metric_list.cc
  output.cc
  runner.cc
  comparison.cc
  run_diff.cc
  bullet/presets.cc
  bullet/drivetrain.cc
  bullet/accel_controller.cc
  bullet/physics_world.cc
  bullet/track_mesh.cc
  bullet/pure_pursuit.cc
  bullet/bullet_plant.cc
)
add_dependencies(mixsim_sim mixsim_git_revision)
target_include_directories(mixsim_sim PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_include_directories(mixsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mixsim_sim PUBLIC mixsim_models mixsim_controller_api yaml-cpp::yaml-cpp ${CMAKE_DL_LIBS}
  PRIVATE mixsim::bullet)
add_library(mixsim::sim ALIAS mixsim_sim)
