#include "models/arx/driver_type.h"

#include <algorithm>

#include "models/arx/arx_driver.h"

namespace mixsim {
namespace {

std::shared_ptr<const DriverConfig> Read(ParamReader* r) {
  auto config = std::make_shared<ArxDriverConfig>();
  const ArxCoefficients paper = ArxCoefficients::Paper();
  const std::vector<double> c = r->Doubles("c", {paper.c.begin(), paper.c.end()}, 4);
  const std::vector<double> b = r->Doubles("b", {paper.b.begin(), paper.b.end()}, 4);
  std::copy(c.begin(), c.end(), config->arx.c.begin());
  std::copy(b.begin(), b.end(), config->arx.b.begin());
  return config;
}

std::unique_ptr<const DriverModel> Make(const DriverConfig& config, std::uint64_t /*seed*/) {
  return std::make_unique<const ArxDriver>(static_cast<const ArxDriverConfig&>(config).arx);
}

}  // namespace

DriverType ArxDriverType() { return {"arx", &Read, &Make}; }

}  // namespace mixsim
