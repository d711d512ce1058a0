#include "models/driver_factory.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "models/arx/driver_type.h"
#include "models/arx_gp/driver_type.h"
#include "tests/models/driver_spec_yaml.h"

namespace mixsim {
namespace {

DriverSpec Read(const std::string& yaml) { return test_support::ReadDriverYaml(yaml); }
std::string ErrorOf(const std::string& yaml) { return test_support::DriverYamlError(yaml); }

TEST(DriverFactory, TheTableNamesEveryType) {
  std::vector<std::string> names;
  for (const DriverType& t : DriverTypes()) names.emplace_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"arx", "arx_gp", "idm", "gap_learned"}));
}

TEST(DriverFactory, ReadsArxWithDefaultsAndOwnCoefficients) {
  const DriverSpec d = Read("{type: arx}");
  EXPECT_EQ(d.type, "arx");
  const auto& c = dynamic_cast<const ArxDriverConfig&>(*d.config);
  EXPECT_EQ(c.arx.c, ArxCoefficients::Paper().c);
  EXPECT_EQ(c.arx.b, ArxCoefficients::Paper().b);
  const DriverSpec e = Read("{type: arx, c: [1, 2, 3, 4], b: [5, 6, 7, 8]}");
  EXPECT_EQ(dynamic_cast<const ArxDriverConfig&>(*e.config).arx.b[3], 8.0);
  const DriverSpec def = DefaultDriverSpec();
  EXPECT_EQ(def.type, "arx");
  EXPECT_EQ(dynamic_cast<const ArxDriverConfig&>(*def.config).arx.c, ArxCoefficients::Paper().c);
  EXPECT_NE(MakeDriver(d, 1), nullptr);
}

TEST(DriverFactory, ReadsArxGpWithItsModelFile) {
  const DriverSpec d = Read("{type: arx_gp, model: ../models/hv_hitl.yaml, gp: fitc, mode: sample}");
  EXPECT_EQ(d.type, "arx_gp");
  const auto& c = dynamic_cast<const ArxGpDriverConfig&>(*d.config);
  EXPECT_EQ(c.gp, GpKind::kFitc);
  EXPECT_EQ(c.mode, GpDriverMode::kSample);
  ASSERT_NE(c.model, nullptr);
  EXPECT_EQ(c.model->arx().c, ArxCoefficients::Paper().c);
  EXPECT_NE(MakeDriver(d, 1), nullptr);
  const DriverSpec default_spec = Read("{type: arx_gp, model: ../models/hv_hitl.yaml}");  // owns the config
  const auto& defaults = dynamic_cast<const ArxGpDriverConfig&>(*default_spec.config);
  EXPECT_EQ(defaults.gp, GpKind::kExact);
  EXPECT_EQ(defaults.mode, GpDriverMode::kMean);
}

TEST(DriverFactory, ErrorsSayWhereAndWhat) {
  EXPECT_EQ(ErrorOf("{c: [1, 2, 3, 4]}"), "w.yaml:1:1: hv.driver.type: missing key; expected the driver type (arx, arx_gp, idm or gap_learned)");
  EXPECT_EQ(ErrorOf("{type: gipps}"), "w.yaml:1:8: hv.driver.type: expected arx, arx_gp, idm or gap_learned, got 'gipps'");
  EXPECT_EQ(ErrorOf("{type: arx, gp: fitc}"),
            "w.yaml:1:13: hv.driver.gp: unknown key; expected one of type, c, b, got 'gp'");
  EXPECT_EQ(ErrorOf("{type: arx, c: [1, 2]}"),
            "w.yaml:1:16: hv.driver.c: expected a list of 4 numbers, got 2");
  EXPECT_EQ(ErrorOf("{type: arx_gp}"),
            "w.yaml:1:1: hv.driver.model: missing key; expected the path of a model file written by "
            "mixsim train");
  EXPECT_EQ(ErrorOf("{type: arx_gp, model: ../models/hv_hitl.yaml, mode: median}"),
            "w.yaml:1:53: hv.driver.mode: expected mean or sample, got 'median'");
  // The syntax before the factory table.
  EXPECT_EQ(ErrorOf("{model: arx}"),
            "w.yaml:1:9: hv.driver.model: a driver is chosen by 'type' now; write {type: arx} for "
            "eq. (2) or {type: arx_gp, model: <file>} for a learned model (docs/worlds.md)");
}

}  // namespace
}  // namespace mixsim
