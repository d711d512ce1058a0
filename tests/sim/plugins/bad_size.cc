// A descriptor of the right version but another size (a mismatched header).
#include "controllers/api/controller.h"

extern "C" __attribute__((visibility("default"))) const mixsim::ControllerDescriptor*
mixsim_controller_descriptor() {
  static const mixsim::ControllerDescriptor d{mixsim::kControllerApiVersion,
                                              sizeof(mixsim::ControllerDescriptor) + 8, "bad_size",
                                              "0", nullptr};
  return &d;
}
