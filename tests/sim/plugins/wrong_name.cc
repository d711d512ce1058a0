// A valid descriptor whose name differs from its file name.
#include "controllers/api/controller.h"

namespace {
std::unique_ptr<mixsim::Controller> Create(const mixsim::ControllerContext&, const mixsim::Params&) {
  return nullptr;
}
}  // namespace

MIXSIM_DEFINE_CONTROLLER("someone_else", "0", &Create)
