// A plugin built against "another" API version: the loader must refuse it.
#include "controllers/api/controller.h"

extern "C" __attribute__((visibility("default"))) const mixsim::ControllerDescriptor*
mixsim_controller_descriptor() {
  static const mixsim::ControllerDescriptor d{mixsim::kControllerApiVersion + 1,
                                              sizeof(mixsim::ControllerDescriptor), "bad_version",
                                              "0", nullptr};
  return &d;
}
