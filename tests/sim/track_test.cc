// The track's geometry (sim/track.h), its loader and track.csv.
#include "sim/track.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/output.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 100 m straight, a quarter turn left of radius 50 m, 40 m straight, a right half turn of 30 m.
TrackSpec Sample() {
  TrackSpec t;
  t.start_s_m = -20.0;
  t.segments = {{100.0, 0.0}, {0.5 * kPi * 50.0, 1.0 / 50.0}, {40.0, 0.0}, {kPi * 30.0, -1.0 / 30.0}};
  return t;
}

TEST(Track, SegmentsJoinInClosedForm) {
  const Track track(Sample());
  EXPECT_DOUBLE_EQ(track.start_s(), -20.0);
  EXPECT_NEAR(track.end_s(), -20.0 + 140.0 + 25.0 * kPi + 30.0 * kPi, 1e-9);
  const TrackPose a = track.At(-20.0);
  const TrackPose b = track.At(80.0 + 25.0 * kPi);  // end of the left quarter turn
  EXPECT_NEAR(b.x_m - a.x_m, 150.0, 1e-9);
  EXPECT_NEAR(b.y_m - a.y_m, 50.0, 1e-9);
  EXPECT_NEAR(b.heading_rad, 0.5 * kPi, 1e-12);
  const TrackPose e = track.At(track.end_s());  // after the right half turn: heading back to -pi/2
  EXPECT_NEAR(e.heading_rad, -0.5 * kPi, 1e-12);
  EXPECT_NEAR(e.x_m - a.x_m, 150.0 + 60.0, 1e-9);
  EXPECT_NEAR(e.y_m - a.y_m, 90.0, 1e-9);
  EXPECT_DOUBLE_EQ(track.At(100.0).curvature_1pm, 1.0 / 50.0);
  EXPECT_DOUBLE_EQ(track.At(50.0).curvature_1pm, 0.0);
}

TEST(Track, IsCentredOnTheOrigin) {
  const Track track(Sample());
  // Bounding box x in [0, 210], y in [0, 90 + 30] before centring: centre (105, 60).
  EXPECT_NEAR(track.At(-20.0).x_m, -105.0, 1e-9);
  EXPECT_NEAR(track.At(-20.0).y_m, -60.0, 1e-9);
}

TEST(Track, ProjectionInvertsTheCentreline) {
  const Track track(Sample());
  for (double s = -15.0; s < track.end_s() - 5.0; s += 3.7) {
    for (double lat : {-2.0, 0.0, 1.5}) {
      const TrackPose p = track.At(s);
      const double x = p.x_m - lat * std::sin(p.heading_rad), y = p.y_m + lat * std::cos(p.heading_rad);
      double s_out = 0.0, lat_out = 0.0;
      // A guess 4 m off, as the plant's previous step would be.
      track.Project(x, y, s - 4.0, &s_out, &lat_out);
      EXPECT_NEAR(s_out, s, 1e-9) << "s " << s << " lateral " << lat;
      EXPECT_NEAR(lat_out, lat, 1e-9) << "s " << s << " lateral " << lat;
    }
  }
}

TEST(Track, ElevationGradeAndBumps) {
  TrackSpec spec;
  spec.segments = {{500.0, 0.0}};
  spec.elevation = {{0.0, 0.0}, {500.0, 10.0}};  // two points: a straight 2 % ramp
  spec.bumps = {{200.0, 4.0, 0.08}};
  const Track track(spec);
  EXPECT_NEAR(track.HeightM(100.0), 2.0, 1e-12);
  EXPECT_NEAR(track.GradeRad(100.0), std::atan(0.02), 1e-9);
  EXPECT_NEAR(track.HeightM(200.0), 4.0 + 0.08, 1e-12);  // the bump's crest
  EXPECT_NEAR(track.HeightM(199.0), 3.98 + 0.04, 1e-12);  // half way down its raised cosine
  EXPECT_NEAR(track.HeightM(202.0), 4.04, 1e-12);         // its foot
}

TEST(Track, CsvSamplesEveryMetre) {
  TrackSpec spec;
  spec.start_s_m = -2.0;
  spec.segments = {{3.5, 0.0}};
  const std::string csv = TrackCsv(Track(spec));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "s_m,x_m,y_m,z_m,heading_rad,half_width_m");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5);  // -2, -1, 0, 1, 1.5
  EXPECT_NE(csv.find("\n1.5,"), std::string::npos);
}

// ---------------------------------------------------------------- loader

constexpr const char* kWorld = R"(name: tiny
dt_s: 0.1
duration_s: 2
platoon:
  delta_m: 10
  limits: {v_min_mps: 0, v_max_mps: 30, a_min_mps2: -3, a_max_mps2: 2}
  avs:
    - {p0_m: 0, v0_mps: 5}
hv: {p0_m: -12, v0_mps: 5}
reference: {type: linear, points: [{t_s: 0, v_mps: 5}, {t_s: 2, v_mps: 6}]}
controller: {name: acc}
plant:
  type: bullet
  road:
    track:
      start_s_m: -20
      segments:
        - {straight_m: 50}
        - {arc_m: 30, radius_m: -40}
      bumps: [{s_m: 10, height_m: 0.05}]
)";

std::string ErrorOf(const std::string& from, const std::string& to) {
  std::string text = kWorld;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    ParseWorld(text, "w.yaml", ".");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrackLoader, ReadsTheTrack) {
  const WorldSpec w = ParseWorld(kWorld, "w.yaml", ".");
  ASSERT_TRUE(w.plant.road.HasTrack());
  const TrackSpec& t = w.plant.road.track;
  EXPECT_EQ(t.start_s_m, -20.0);
  ASSERT_EQ(t.segments.size(), 2u);
  EXPECT_EQ(t.segments[1].curvature_1pm, -1.0 / 40.0);
  ASSERT_EQ(t.bumps.size(), 1u);
  EXPECT_EQ(t.bumps[0].length_m, 3.0);  // the default
  EXPECT_DOUBLE_EQ(w.reference.profile.At(1.0), 5.5);
}

TEST(TrackLoader, RejectsBadSegmentsWithTheirPosition) {
  EXPECT_EQ(ErrorOf("{arc_m: 30, radius_m: -40}", "{arc_m: 30}"),
            "w.yaml:19:11: plant.road.track.segments[1].radius_m: missing key; expected the signed "
            "radius of the arc in m, > 0 turning left");
  EXPECT_EQ(ErrorOf("radius_m: -40", "radius_m: 5"),
            "w.yaml:19:33: plant.road.track.segments[1].radius_m: expected |radius_m| >= 10, got 5");
  EXPECT_EQ(ErrorOf("{arc_m: 30, radius_m: -40}", "{arc_m: 300, radius_m: -40}"),
            "w.yaml:19:19: plant.road.track.segments[1].arc_m: expected an arc of at most half a turn "
            "(arc_m <= pi |radius_m| = 125.664), got 300");
  EXPECT_EQ(ErrorOf("{straight_m: 50}", "{straight_m: 50, arc_m: 3}"),
            "w.yaml:18:11: plant.road.track.segments[0]: expected exactly one of straight_m or arc_m, got both");
}

TEST(TrackLoader, RejectsATrackThatDoesNotHoldThePlatoon) {
  EXPECT_EQ(ErrorOf("start_s_m: -20", "start_s_m: -10"),
            "w.yaml:16:7: plant.road.track.start_s_m: expected the track to start behind the last "
            "vehicle's rear bumper (<= -16.8), got -10");
  EXPECT_EQ(ErrorOf("    track:", "    grade_percent: 2\n    track:"),
            "w.yaml:15:20: plant.road.grade_percent: expected no grade_percent with a track (its grades "
            "come from track.elevation), got 2");
}

TEST(TrackLoader, LinearReferenceNeedsTwoPoints) {
  EXPECT_EQ(ErrorOf("points: [{t_s: 0, v_mps: 5}, {t_s: 2, v_mps: 6}]", "points: [{t_s: 0, v_mps: 5}]"),
            "w.yaml:10:35: reference.points: expected at least two {t_s, v_mps} maps, got 1");
}

}  // namespace
}  // namespace mixsim
