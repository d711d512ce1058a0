#include "models/arx_gp/arx_gp_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "models/arx_gp/arx_gp_driver.h"
#include "tests/models/arx_gp/trained_model.h"

namespace mixsim {
namespace {

TEST(HvModel, CorrectionIsTheGpPosterior) {
  const std::shared_ptr<const HvModel> m = TrainedModel();
  GpWorkspace ws = m->MakeWorkspace(GpKind::kFitc);
  const double a[2] = {12.0, 13.0};
  const GpPrediction f = m->Correction(GpKind::kFitc, 12.0, 13.0, &ws);
  EXPECT_EQ(f.mean, m->fitc().Predict(a).mean);
  EXPECT_EQ(f.latent_var, m->fitc().Predict(a).latent_var);
  EXPECT_EQ(m->CorrectionMean(GpKind::kFitc, 12.0, 13.0, &ws), f.mean);
  GpWorkspace we = m->MakeWorkspace(GpKind::kExact);
  EXPECT_EQ(m->Correction(GpKind::kExact, 12.0, 13.0, &we).mean, m->exact().Predict(a).mean);
  const GpPrediction none = m->Correction(GpKind::kNone, 12.0, 13.0, nullptr);
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.latent_var, 0.0);
  EXPECT_EQ(ParseGpKind("fitc"), GpKind::kFitc);
  EXPECT_EQ(ParseGpKind("sparse"), std::nullopt);
  EXPECT_EQ(ParseGpDriverMode("sample"), GpDriverMode::kSample);
  EXPECT_EQ(ParseGpDriverMode("Mean"), std::nullopt);
  EXPECT_EQ(m->provenance().runs[0].file, "scenario2_driverRZ.csv");
  EXPECT_EQ(m->provenance().inducing_points, 10);
  EXPECT_EQ(m->inducing_inputs().rows(), 10);
}

}  // namespace
}  // namespace mixsim
