# app/: the mixsim executable, one file per command behind CliCommand (command.h).
add_executable(mixsim
  main.cc
  command.cc
  run_to_directory.cc
  video_options.cc
  run_command.cc
  compare_command.cc
  validate_command.cc
  render_command.cc
  plot_command.cc
  model_cli.cc
  model_commands.cc
)
target_link_libraries(mixsim PRIVATE mixsim_sim mixsim_render CLI11::CLI11)
