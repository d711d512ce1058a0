add_executable(mixsim main.cc model_commands.cc)
target_link_libraries(mixsim PRIVATE mixsim_sim CLI11::CLI11)
