// A controller's own model of the human it follows (its prior; controllers/mpc/
// human_predictor.h): one profile of an IDM-family model file, written by `mixsim train
// --type idm` (format mixsim-human-model) or `--type gap_learned` (mixsim-gap-learned-model,
// with its correction). The world's human is never read from here: a controller is handed
// a file by its own parameters.
#pragma once

#include <memory>
#include <string>

#include "models/idm/idm_driver.h"

namespace mixsim {

// `profile`: "pooled" or a driver profile of the file. Throws ConfigError for a file that
// cannot be read or is of another format ("f.yaml: expected a mixsim-human-model or
// mixsim-gap-learned-model file, got format 'x'") and std::out_of_range for a profile the
// file does not have (what() lists the profiles it has).
std::shared_ptr<const IdmHuman> ReadHumanPrior(const std::string& path, const std::string& profile);

}  // namespace mixsim
