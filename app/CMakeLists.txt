# app/: the mixsim executable, one file per command behind CliCommand (command.h), and
# the sweeps (app/sweep/: a library, so the tests can drive its parts directly).
add_library(mixsim_sweep STATIC
  run_to_directory.cc
  video_options.cc
  sweep/sweep_spec.cc
  sweep/sweep_stats.cc
  sweep/sweep_dir.cc
  sweep/sweep_plan.cc
  sweep/sweep_exec.cc
  sweep/slurm.cc
  sweep/sweep_gather.cc
)
target_link_libraries(mixsim_sweep PUBLIC mixsim_sim mixsim_render)

add_executable(mixsim
  main.cc
  command.cc
  run_command.cc
  compare_command.cc
  validate_command.cc
  render_command.cc
  plot_command.cc
  model_cli.cc
  model_commands.cc
  sweep_command.cc
  diff_command.cc
)
target_link_libraries(mixsim PRIVATE mixsim_sweep CLI11::CLI11)
