// The renderer against committed reference images. llvmpipe is deterministic on one
// machine, but Mesa versions round differently: a pixel may differ by a few levels.
// Tolerance: at most 0.5 % of the pixels may differ by more than 8 levels in any channel.
// Regenerate (after a reviewed change to the look): MIXSIM_UPDATE_GOLDEN=1 build/dev/bin/scene_renderer_test
// Also: track.csv parsing, PoseAt, and a curved test-track run (tests/render/test_track.h).
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "render/png_image.h"
#include "tests/render/test_scene.h"
#include "tests/render/test_track.h"

namespace mixsim::render {
namespace {

constexpr int kW = 320, kH = 180;

Image Draw(const RunLog& log, Camera camera) {
  SceneRenderer r(kW, kH, camera);
  return FromRgba(r.Render(FrameAt(log, 1.05)), kW, kH);
}

void CheckGolden(const RunLog& log, Camera camera, const std::string& name) {
  const Image im = Draw(log, camera);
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

TEST(SceneRenderer, ChaseViewMatchesGolden) { CheckGolden(TestRun(), Camera::kChase, "chase_320x180.png"); }
TEST(SceneRenderer, SideViewMatchesGolden) { CheckGolden(TestRun(), Camera::kSide, "side_320x180.png"); }
TEST(SceneRenderer, CurvedChaseViewMatchesGolden) {
  CheckGolden(CurvedTestRun(), Camera::kChase, "curved_chase_320x180.png");
}
TEST(SceneRenderer, CurvedSideViewMatchesGolden) {
  CheckGolden(CurvedTestRun(), Camera::kSide, "curved_side_320x180.png");
}

// The mean column of the asphalt-coloured pixels in rows y0..y1 (-1 when there are none).
double AsphaltColumn(const Image& im, int y0, int y1) {
  double sum = 0;
  int count = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = &im.rgb[3 * (static_cast<size_t>(y) * im.width + x)];
      const bool grey = std::abs(p[0] - p[1]) <= 3 && p[2] >= p[0] && p[2] - p[0] <= 8;
      if (grey && p[0] >= 35 && p[0] <= 70) sum += x, ++count;
    }
  }
  return count ? sum / count : -1;
}

TEST(SceneRenderer, ChaseViewFollowsALeftBend) {
  // Near the camera both roads run straight ahead; further on (rows 76..88, the highest
  // the HUD leaves uncovered) the bent road has moved to the left, the straight not.
  const Image straight = Draw(TestRun(), Camera::kChase), bent = Draw(CurvedTestRun(), Camera::kChase);
  const double near_straight = AsphaltColumn(straight, kH - 30, kH - 1), near_bent = AsphaltColumn(bent, kH - 30, kH - 1);
  EXPECT_NEAR(near_bent, near_straight, 8);
  const double far_straight = AsphaltColumn(straight, 76, 88), far_bent = AsphaltColumn(bent, 76, 88);
  ASSERT_GT(far_bent, 0);
  EXPECT_LT(far_bent, near_bent - 8);                                  // turned left (about 16 columns)
  EXPECT_LT(far_bent - near_bent, far_straight - near_straight - 15);  // unlike the straight (+11)
}

TEST(TrackCsv, ParsesTheCentreline) {
  const std::vector<TrackSample> t =
      ParseTrackCsv("s_m,x_m,y_m,z_m,heading_rad,half_width_m\r\n0,10,20,0.5,0.1,3.5\n1.2,11,20.5,0.52,0.2,3.5\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[1].s_m, 1.2);
  EXPECT_DOUBLE_EQ(t[1].x_m, 11);
  EXPECT_DOUBLE_EQ(t[1].y_m, 20.5);
  EXPECT_DOUBLE_EQ(t[1].z_m, 0.52);
  EXPECT_DOUBLE_EQ(t[1].heading_rad, 0.2);
  EXPECT_DOUBLE_EQ(t[0].half_width_m, 3.5);
  EXPECT_EQ(CurvedTestRun().track.size(), 501u);
}

TEST(TrackCsv, RunLogReadsTrackAndLateralOffsets) {
  std::map<std::string, std::string> files = {
      {"trajectory.csv", "t_s,v_ref_mps,hv_p_m,hv_v_mps,hv_lateral_m\n0,10,5,10,-1.5\n0.1,10,6,10,-1.7\n"}};
  RunLog log = ParseRunLog(files);
  EXPECT_TRUE(log.track.empty());
  EXPECT_EQ(FrameAt(log, 0).track, nullptr);
  files["track.csv"] = CurvedTrackCsv();
  log = ParseRunLog(files);
  EXPECT_EQ(log.track.size(), 501u);
  const FrameState f = FrameAt(log, 0.05);
  EXPECT_EQ(f.track, &log.track);
  ASSERT_EQ(f.lateral_m.size(), 1u);
  EXPECT_NEAR(f.lateral_m[0], -1.6, 1e-12);
}

TEST(TrackCsv, MalformedFieldsNameFileLineAndColumn) {
  const std::string h = "s_m,x_m,y_m,z_m,heading_rad,half_width_m\n", ok = "0,0,0,0,0,3.5\n";
  auto error = [](const std::string& text) {
    try {
      ParseTrackCsv(text);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(h + ok + "1,1,0,0,0\n"), "track.csv:3:10: expected 6 fields, got 5");
  EXPECT_EQ(error(h + ok + "1,1,zero,0,0,3.5\n"), "track.csv:3:5: y_m: expected a finite number, got 'zero'");
  EXPECT_EQ(error(h + ok + "1,1,,0,0,3.5\n"), "track.csv:3:5: y_m: expected a finite number, got ''");
  EXPECT_EQ(error(h + ok + "1,1,0,0,0,3.5\n1,2,0,0,0,3.5\n"),
            "track.csv:4:1: s_m: expected an increasing value, got 1 after 1");
  EXPECT_EQ(error(h + "0,0,0,0,0,0\n"), "track.csv:2:11: half_width_m: expected a number > 0, got 0");
  EXPECT_EQ(error(h + ok), "track.csv: expected at least 2 samples, got 1");
  EXPECT_EQ(error("s,x,y,z,heading,half_width\n" + ok),
            "track.csv:1:1: expected the header 's_m,x_m,y_m,z_m,heading_rad,half_width_m', got 's,x,y,z,heading,half_width'");
  std::map<std::string, std::string> files = {{"trajectory.csv", "t_s,v_ref_mps,hv_p_m,hv_v_mps\n0,10,5,10\n"},
                                              {"track.csv", h + ok + "1,1,0,0,0\n"}};
  EXPECT_THROW(ParseRunLog(files), std::runtime_error);
}

TEST(TrackPose, InterpolatesBetweenSamplesAndClampsOutside) {
  const double pi = 3.141592653589793;
  const std::vector<TrackSample> t = {{10, 0, 0, 1, pi - 0.1, 3}, {12, 2, 1, 1.5, -pi + 0.1, 3}, {13, 3, 1, 1, -pi + 0.2, 4}};
  const TrackPose mid = PoseAt(t, 10.5);
  EXPECT_DOUBLE_EQ(mid.x_m, 0.5);
  EXPECT_DOUBLE_EQ(mid.y_m, 0.25);
  EXPECT_DOUBLE_EQ(mid.z_m, 1.125);
  EXPECT_NEAR(mid.heading_rad, pi - 0.05, 1e-12);  // across ±π the shorter way, not through 0
  EXPECT_DOUBLE_EQ(mid.grade, 0.25);
  EXPECT_NEAR(std::remainder(PoseAt(t, 12.5).heading_rad - (-pi + 0.15), 2 * pi), 0, 1e-12);
  EXPECT_DOUBLE_EQ(PoseAt(t, 12.5).half_width_m, 3.5);
  EXPECT_DOUBLE_EQ(PoseAt(t, 12).x_m, 2);  // on a sample
  EXPECT_DOUBLE_EQ(PoseAt(t, -5).x_m, 0);  // before the first sample: the first
  EXPECT_DOUBLE_EQ(PoseAt(t, 99).y_m, 1);  // after the last: the last
  EXPECT_DOUBLE_EQ(PoseAt(t, 99).z_m, 1);
}

TEST(SceneRenderer, RejectsBadCameraAndSize) {
  EXPECT_THROW(ParseCamera("top"), std::invalid_argument);
  EXPECT_THROW(SceneRenderer(8, 8, Camera::kChase), std::invalid_argument);
}

}  // namespace
}  // namespace mixsim::render
