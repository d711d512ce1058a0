// The Bullet plant on a track: pure pursuit keeps cars on curves, arc-length positions,
// and the shipped test-track world.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "common/csv.h"
#include "sim/bullet/accel_controller.h"
#include "sim/bullet/physics_world.h"
#include "sim/runner.h"
#include "sim/world_loader.h"

namespace mixsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::vector<std::string> kPlugins = {MIXSIM_PLUGIN_DIR};

// 60 m straight, a left half turn of radius 40 m, 150 m straight.
RoadSpec BendRoad() {
  RoadSpec road;
  road.track.start_s_m = -10.0;
  road.track.segments = {{60.0, 0.0}, {kPi * 40.0, 1.0 / 40.0}, {150.0, 0.0}};
  return road;
}

// One MKZ holding 12 m/s from a straight into a left half turn of radius 40 m and on
// into a straight: it stays within 0.3 m of the centreline, and its arc-length
// position advances with its speed.
TEST(TrackWorld, PurePursuitHoldsTheCentrelineThroughABend) {
  const RoadSpec road = BendRoad();
  PhysicsWorld w(road, 1e-3);
  const VehicleParams p = VehiclePreset("lincoln_mkz_hybrid");
  w.AddVehicle(p, 0.0, 12.0);
  const AccelController c(p, 0.5, 2.0);
  AccelControllerState cs = AccelController::Start(12.0);
  double max_lateral = 0.0, distance = 0.0, max_steer = 0.0;
  double s_prev = w.FrontS(0);
  for (int k = 0; k < 30000 && w.FrontS(0) < 250.0; ++k) {
    const Pedals pd = c.Step(0.5 * (12.0 - w.Speed(0)), w.Speed(0), w.GradeRad(0), 1e-3, w.drivetrain(0),
                               &cs);
    w.SetPedals(0, pd.throttle, pd.brake);
    w.Step();
    max_lateral = std::max(max_lateral, std::abs(w.LateralM(0)));
    max_steer = std::max(max_steer, w.SteerRad(0));
    distance += 1e-3 * w.Speed(0);
    EXPECT_EQ(w.WheelsInContact(0), 4);
    ASSERT_GT(w.FrontS(0), s_prev - 1e-9);
    s_prev = w.FrontS(0);
  }
  EXPECT_GT(w.FrontS(0), 250.0);  // through the bend
  EXPECT_LT(max_lateral, 0.3);
  // In the bend the steering is near the kinematic atan(wheelbase / R).
  EXPECT_NEAR(max_steer, std::atan(p.wheelbase_m / 40.0), 0.03);
  // Arc length travelled equals the integrated speed (lateral excursions aside).
  EXPECT_NEAR(w.FrontS(0) - 0.0, distance, 0.02 * distance);
}

// The same bend at 25 m/s asks for 15.6 m/s^2 of side force, beyond the tyres' 0.9 g:
// the car slides wide (Bullet's friction clip is the tyre's peak mu).
TEST(TrackWorld, TooFastForTheBendSlidesOffTheRoad) {
  const RoadSpec road = BendRoad();
  PhysicsWorld w(road, 1e-3);
  const VehicleParams p = VehiclePreset("lincoln_mkz_hybrid");
  w.AddVehicle(p, 0.0, 25.0);
  double max_lateral = 0.0;
  for (int k = 0; k < 6000; ++k) {
    w.Step();
    max_lateral = std::max(max_lateral, std::abs(w.LateralM(0)));
  }
  EXPECT_GT(max_lateral, road.track.half_width_m);
}

// The mesh is where the geometry says: a car held at rest far along a hilly bend (in a
// late tile, on a 3 % grade) rides as high above Track::HeightM as it does on the plane.
TEST(TrackWorld, MeshMatchesTheTrackGeometry) {
  const VehicleParams p = VehiclePreset("jeep_grand_cherokee");
  PhysicsWorld flat(RoadSpec{}, 1e-3);
  flat.AddVehicle(p, 0.0, 0.0);
  RoadSpec road;
  road.track.segments = {{300.0, 0.0}, {400.0, 1.0 / 300.0}, {300.0, -1.0 / 200.0}};
  road.track.elevation = {{0.0, 0.0}, {1000.0, 30.0}};
  PhysicsWorld hill(road, 1e-3);
  hill.AddVehicle(p, 800.0, 0.0);
  for (int k = 0; k < 3000; ++k) {
    flat.SetPedals(0, 0.0, 0.3);
    hill.SetPedals(0, 0.0, 0.3);
    flat.Step();
    hill.Step();
  }
  EXPECT_NEAR(hill.GradeRad(0), std::atan(0.03), 1e-6);
  EXPECT_NEAR(hill.Height(0), flat.Height(0), 0.02);
  std::printf("[ info ] ride height on the hill %.4f m, on the plane %.4f m, s %.4f m\n", hill.Height(0),
              flat.Height(0), hill.FrontS(0));
  EXPECT_NEAR(hill.FrontS(0), 800.0, 0.05);  // held by the brake, not sliding down
  EXPECT_LT(std::abs(hill.LateralM(0)), 0.05);
  EXPECT_EQ(hill.WheelsInContact(0), 4);
}

// A car crossing a bump rises on its suspension and comes back down.
TEST(TrackWorld, BumpsMoveTheChassis) {
  RoadSpec road;
  road.track.start_s_m = -10.0;
  road.track.segments = {{200.0, 0.0}};
  road.track.bumps = {{50.0, 3.0, 0.10}};
  PhysicsWorld w(road, 1e-3);
  w.AddVehicle(VehiclePreset("jeep_grand_cherokee"), 0.0, 10.0);
  double lo = 1e9, hi = -1e9;
  while (w.FrontS(0) < 120.0) {
    w.Step();
    lo = std::min(lo, w.Height(0));
    hi = std::max(hi, w.Height(0));
  }
  // Height is above the road under the centre of gravity, so the bump shows as the
  // body lagging the road: it is pressed down and thrown up by centimetres.
  EXPECT_GT(hi - lo, 0.02);
  EXPECT_LT(hi - lo, 0.3);
}

// The acceptance test: the shipped test track completes with every vehicle on
// the road, and no chassis touches.
TEST(TrackWorld, TestTrackCompletesWithEveryVehicleOnTheRoad) {
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/test_track.yaml");
  ASSERT_TRUE(w.plant.road.HasTrack());
  ASSERT_EQ(w.plant.type, "bullet");
  const RunResult r = RunWorld(w, kPlugins);
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.steps, w.Steps());
  EXPECT_EQ(m.off_road_s, 0.0);
  EXPECT_EQ(m.collisions, 0);
  ASSERT_EQ(m.max_lateral_m.size(), 3u);
  const Track track(w.plant.road.track);
  for (size_t i = 0; i < m.max_lateral_m.size(); ++i) {
    EXPECT_LT(m.max_lateral_m[i], 0.5) << "vehicle " << i;
    EXPECT_GT(m.distance_m[i], 600.0) << "vehicle " << i;  // the whole stop-and-go profile
  }
  // Every stop of the lead profile (v_ref = 0 after the start) is a stop of the leader:
  // the reference is its hard ceiling (issue 11).
  {
    std::istringstream t(r.files.at("trajectory.csv"));
    std::string line;
    std::getline(t, line);
    int stopped_rows = 0;
    while (std::getline(t, line)) {
      std::stringstream ls(line);
      std::string ts, vref, p1, v1;
      std::getline(ls, ts, ',');
      std::getline(ls, vref, ',');
      std::getline(ls, p1, ',');
      std::getline(ls, v1, ',');
      if (std::stod(ts) > 1.0 && std::stod(vref) == 0.0) {
        ++stopped_rows;
        EXPECT_LT(std::stod(v1), 0.3) << "t = " << ts;
      }
    }
    EXPECT_GT(stopped_rows, 100);
  }
  EXPECT_LT(m.distance_m[0] + w.avs[0].p0_m, track.end_s());  // the lead stayed on the track
  // The log carries the steering, and the run writes the centreline for the renderer.
  std::istringstream csv(r.files.at("trajectory.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("av1_steer_rad"), std::string::npos);
  ASSERT_EQ(r.files.count("track.csv"), 1u);
  std::printf("[ info ] test_track nominal_mpc: distance av1 %.2f m, min gap av-hv %.2f m, max lateral %.3f m\n",
              m.distance_m[0], m.min_gap_av_hv_m,
              std::max({m.max_lateral_m[0], m.max_lateral_m[1], m.max_lateral_m[2]}));
}

// The platoon stays a platoon over the track's stops and goes, under both MPCs: the
// AV1-AV2 gap (front to front) at each stop of the leader is within 2 m of the one at the
// stop before (no ratchet), and while both AVs cruise it follows the world's time-gap
// spacing, 12 m + 0.6 s x v (controllers/README.md, "Spacing"), within 2 m RMS.
TEST(TrackWorld, ThePlatoonKeepsItsSpacingOverTheStops) {
  for (const char* c : {"nominal_mpc", "gp_mpc"}) {
    const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/test_track.yaml",
                                  {std::string("controller.name=") + c});
    const RunResult r = RunWorld(w, kPlugins);
    const CsvTable t = CsvTable::Parse(r.files.at("trajectory.csv"), "trajectory.csv");
    const size_t v1 = t.Find("av1_v_mps"), v2 = t.Find("av2_v_mps"), a1 = t.Find("av1_a_mps2"),
                 a2 = t.Find("av2_a_mps2"), gap = t.Find("gap_av1_av2_m");
    std::vector<double> at_stops;
    double sq = 0.0;
    int cruising = 0, stopped = 0;
    for (size_t k = 0; k + 1 < t.num_rows(); ++k) {  // the last row has no acceleration
      if (t.Number(k, v1) < 0.05 && t.Number(k, v2) < 0.05) {
        ++stopped;
      } else {
        if (stopped >= 10) at_stops.push_back(t.Number(k - 1, gap));  // stood for 1 s or more
        stopped = 0;
      }
      if (std::abs(t.Number(k, a1)) < 0.1 && std::abs(t.Number(k, a2)) < 0.1 && t.Number(k, v2) > 1.0) {
        const double e = t.Number(k, gap) - (12.0 + 0.6 * t.Number(k, v2));
        sq += e * e;
        ++cruising;
      }
    }
    if (stopped >= 10) at_stops.push_back(t.Number(t.num_rows() - 1, gap));
    ASSERT_GE(at_stops.size(), 2u) << c;
    for (size_t i = 1; i < at_stops.size(); ++i) EXPECT_NEAR(at_stops[i], at_stops[i - 1], 2.0) << c << " stop " << i;
    ASSERT_GT(cruising, 50) << c;
    const double rms = std::sqrt(sq / cruising);
    EXPECT_LE(rms, 2.0) << c;
    std::printf("[ info ] test_track %s: gaps at %zu stops %.2f .. %.2f m, cruising spacing RMS error %.2f m (%d rows)\n",
                c, at_stops.size(), at_stops.front(), at_stops.back(), rms, cruising);
  }
}

TEST(TrackWorld, RunsAreByteIdentical) {
  const WorldSpec w = LoadWorld(std::string(MIXSIM_SOURCE_DIR) + "/worlds/test_track.yaml",
                                {"controller.name=acc", "duration_s=40"});
  const RunResult a = RunWorld(w, kPlugins);
  const RunResult b = RunWorld(w, kPlugins);
  EXPECT_EQ(a.files.at("trajectory.csv"), b.files.at("trajectory.csv"));
  EXPECT_EQ(a.files.at("track.csv"), b.files.at("track.csv"));
}

}  // namespace
}  // namespace mixsim
