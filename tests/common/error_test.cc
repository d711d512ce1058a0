#include "common/error.h"

#include <gtest/gtest.h>

namespace mixsim {
namespace {

TEST(FormatConfigError, DropsWhatIsUnknown) {
  EXPECT_EQ(FormatConfigError({"w.yaml", 14, 7}, "controller.params.horizon_steps",
                              "expected an integer >= 1, got 0"),
            "w.yaml:14:7: controller.params.horizon_steps: expected an integer >= 1, got 0");
  EXPECT_EQ(FormatConfigError({"w.yaml", 0, 0}, "name", "missing"), "w.yaml: name: missing");
  EXPECT_EQ(FormatConfigError({"", 0, 0}, "", "bad"), "bad");
  EXPECT_STREQ(ConfigError(SourceMark{"f.csv", 2, 3}, "", "x").what(), "f.csv:2:3: x");
}

}  // namespace
}  // namespace mixsim
