// The `arx` entry of the driver factory table (models/driver_factory.h).
#pragma once

#include "models/arx.h"
#include "models/driver_factory.h"

namespace mixsim {

// World keys: c, b (4 numbers each, eq. 2; default the paper's, Sec. IV-A).
struct ArxDriverConfig final : DriverConfig {
  ArxCoefficients arx = ArxCoefficients::Paper();
};

DriverType ArxDriverType();

}  // namespace mixsim
