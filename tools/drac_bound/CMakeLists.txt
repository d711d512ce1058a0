# The most-room bound on the conflicts behind a platoon (docs/reproduction.md, "Chance
# constraint"): a program run by hand, not a test.
add_executable(drac_bound drac_bound.cc)
target_link_libraries(drac_bound PRIVATE mixsim_sim)
