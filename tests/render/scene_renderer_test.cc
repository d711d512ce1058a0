// The renderer against committed reference images. llvmpipe is deterministic on one
// machine, but Mesa versions round differently: a pixel may differ by a few levels.
// Tolerance: at most 0.5 % of the pixels may differ by more than 8 levels in any channel.
// Regenerate (after a reviewed change to the look): MIXSIM_UPDATE_GOLDEN=1 build/dev/bin/scene_renderer_test
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cmath>
#include <string>

#include "render/png_image.h"
#include "tests/render/test_scene.h"

namespace mixsim::render {
namespace {

constexpr int kW = 320, kH = 180;

void CheckGolden(Camera camera, const std::string& name) {
  SceneRenderer r(kW, kH, camera);
  const Image im = FromRgba(r.Render(FrameAt(TestRun(), 1.05)), kW, kH);
  const std::string path = std::string(MIXSIM_SOURCE_DIR) + "/tests/render/golden/" + name;
  if (std::getenv("MIXSIM_UPDATE_GOLDEN")) {
    WritePng(path, im);
    GTEST_SKIP() << "wrote " << path;
  }
  const Image golden = ReadPng(path);
  ASSERT_EQ(golden.width, kW);
  ASSERT_EQ(golden.height, kH);
  int off = 0;
  for (size_t p = 0; p < im.rgb.size() / 3; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(im.rgb[3 * p + c] - golden.rgb[3 * p + c]));
    off += d > 8;
  }
  EXPECT_LE(off, kW * kH / 200) << name << ": " << off << " pixels differ (write the image with "
                                << "MIXSIM_UPDATE_GOLDEN=1 to look at it)";
}

TEST(SceneRenderer, ChaseViewMatchesGolden) { CheckGolden(Camera::kChase, "chase_320x180.png"); }
TEST(SceneRenderer, SideViewMatchesGolden) { CheckGolden(Camera::kSide, "side_320x180.png"); }

TEST(SceneRenderer, SameFrameTwiceIsIdentical) {
  SceneRenderer r(kW, kH, Camera::kChase);
  const RunLog log = TestRun();
  const auto a = r.Render(FrameAt(log, 0.5));
  r.Render(FrameAt(log, 1.5));
  EXPECT_EQ(r.Render(FrameAt(log, 0.5)), a);
}

TEST(SceneRenderer, FrameInterpolatesBetweenRows) {
  const RunLog log = TestRun();
  const FrameState f = FrameAt(log, 0.05);
  EXPECT_DOUBLE_EQ(f.p_m[0], 0.5 * (log.rows[0].p_m[0] + log.rows[1].p_m[0]));
  EXPECT_EQ(f.plan, &log.plans[0]);  // the plan of the last step at or before t
  EXPECT_DOUBLE_EQ(f.controller_time_s, 1.25e-3);
  // The final row has no step: it shows the last step's plan and time.
  EXPECT_EQ(FrameAt(log, 2.0).plan, &log.plans[19]);
  EXPECT_DOUBLE_EQ(FrameAt(log, 2.0).controller_time_s, 1.25e-3);
}

TEST(SceneRenderer, RejectsBadCameraAndSize) {
  EXPECT_THROW(ParseCamera("top"), std::invalid_argument);
  EXPECT_THROW(SceneRenderer(8, 8, Camera::kChase), std::invalid_argument);
}

}  // namespace
}  // namespace mixsim::render
