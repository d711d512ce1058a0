#include "models/arx_gp/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "tests/models/arx_gp/trained_model.h"

namespace mixsim {
namespace {

TEST(EvaluateHvModel, RmseFollowsEquation8) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  const HitlRun run =
      LoadHitlRun(std::string(MIXSIM_SOURCE_DIR) + "/data/hitl/scenario1_driverYN.csv");
  const HvEvaluation none = EvaluateHvModel(*m, run, GpKind::kNone);
  EXPECT_EQ(none.corrected_mps, none.arx_mps);
  EXPECT_EQ(none.samples, 1795 - 4);
  const std::vector<double> arx = ArxOpenLoop(m->arx(), run.LastAvSpeed());
  double s = 0.0;
  for (std::size_t k = 4; k < arx.size(); ++k) s += std::pow(arx[k] - run.rows[k].hv_v_mps, 2);
  EXPECT_NEAR(none.rmse_arx_mps, std::sqrt(s / (arx.size() - 4)), 1e-12);
  // Same ARX from the same zero start; only the driver's clamp at 0 differs, where the
  // ARX dips just below zero after the start.
  EXPECT_NEAR(none.rmse_driver_mps, none.rmse_arx_mps, 1e-6);
  const HvEvaluation fitc = EvaluateHvModel(*m, run, GpKind::kFitc);
  EXPECT_EQ(fitc.rmse_arx_mps, none.rmse_arx_mps);
  EXPECT_LT(fitc.rmse_corrected_mps, fitc.rmse_arx_mps);  // the GP helps one step ahead
}

}  // namespace
}  // namespace mixsim
