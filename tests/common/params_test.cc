#include "common/params.h"

#include <gtest/gtest.h>

#include "tests/testing/error_of.h"
#include "tests/testing/param_entries.h"

namespace mixsim {
namespace {

using test_support::ErrorOf;
using test_support::ParamsOf;
using test_support::ScalarParam;

TEST(ParamReader, ReadsValuesAndDefaults) {
  const Params p = ParamsOf({ScalarParam("horizon_steps", "12", 4), ScalarParam("q_ref", "2.5", 5),
                         ScalarParam("on", "true", 6)});
  ParamReader r(p);
  EXPECT_EQ(r.Int("horizon_steps", 6, 1), 12);
  EXPECT_DOUBLE_EQ(r.Double("q_ref", 5.0, 0.0), 2.5);
  EXPECT_TRUE(r.Bool("on", false));
  EXPECT_DOUBLE_EQ(r.Double("r_acc", 10.0), 10.0);
  EXPECT_NO_THROW(r.Finish());
}

TEST(ParamReader, ExactMessages) {
  const Params p = ParamsOf({ScalarParam("horizon_steps", "0", 4), ScalarParam("q_ref", "abc", 5),
                         ScalarParam("mode", "fast", 6), ScalarParam("horizn", "3", 7)});
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Int("horizon_steps", 6, 1); }),
            "w.yaml:4:20: controller.params.horizon_steps: expected an integer >= 1, got 0");
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Double("q_ref", 5.0, 0.0); }),
            "w.yaml:5:20: controller.params.q_ref: expected a number >= 0, got 'abc'");
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Choice("mode", "mean", {"mean", "sample"}); }),
            "w.yaml:6:20: controller.params.mode: expected mean or sample, got 'fast'");
  EXPECT_EQ(ErrorOf([&] {
              ParamReader r(p);
              r.Int("horizon_steps", 6);
              r.Double("q_ref", 0.0, -1e300);
              r.Use("mode");
              r.Finish();
            }),
            "w.yaml:5:20: controller.params.q_ref: expected a number >= -1e+300, got 'abc'");
  EXPECT_EQ(ErrorOf([&] {
              ParamReader r(p);
              r.Use("horizon_steps");
              r.Use("q_ref");
              r.Use("mode");
              r.Finish();
            }),
            "w.yaml:7:5: controller.params.horizn: unknown key; expected one of horizon_steps, "
            "q_ref, mode, got 'horizn'");
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Require("dt_s", "a number > 0"); }),
            "w.yaml:3:3: controller.params.dt_s: missing key; expected a number > 0");
}

TEST(ParamReader, Lists) {
  ParamEntry l;
  l.key = "arx_c";
  l.kind = ParamKind::kList;
  l.values = {"1", "2", "x"};
  l.mark = SourceMark{"w.yaml", 9, 10};
  const Params p = ParamsOf({l});
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Doubles("arx_c", {}, 4); }),
            "w.yaml:9:10: controller.params.arx_c: expected a list of 4 numbers, got 3");
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Doubles("arx_c", {}); }),
            "w.yaml:9:10: controller.params.arx_c[2]: expected a number, got 'x'");
  EXPECT_EQ(ErrorOf([&] { ParamReader(p).Double("arx_c", 0.0); }),
            "w.yaml:9:10: controller.params.arx_c: expected a scalar, got a list");
}

}  // namespace
}  // namespace mixsim
