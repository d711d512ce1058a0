add_executable(mixsim main.cc model_commands.cc render_command.cc)
target_link_libraries(mixsim PRIVATE mixsim_sim mixsim_render CLI11::CLI11)
