add_executable(mixsim main.cc)
target_link_libraries(mixsim PRIVATE mixsim_sim CLI11::CLI11)
