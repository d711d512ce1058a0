# The controller core is a static library, so tests can drive it without the plugin;
# the plugin is the core plus its registration.
add_library(mixsim_cacc STATIC cacc.cc)
target_link_libraries(mixsim_cacc PUBLIC mixsim_controller_api)
set_target_properties(mixsim_cacc PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mixsim_add_controller(cacc SOURCES register.cc LIBS mixsim_cacc)
