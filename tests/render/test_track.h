// A synthetic test-track run for the render tests: TestRun's platoon on a road that
// runs straight along x to s = 60 m and then bends left on a 120 m radius, over a
// 2 m hill with 3 cm bumps; samples about 1 m apart (alternately 0.9 and 1.1 m).
// The vehicles log a lateral offset (right-hand lane, the HV drifting a little).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "render/run_log.h"
#include "tests/render/test_scene.h"

namespace mixsim::render {

constexpr double kBendStart_m = 60.0, kBendRadius_m = 120.0, kTrackHalfWidth_m = 3.75;

inline std::string CurvedTrackCsv() {
  std::string csv = "s_m,x_m,y_m,z_m,heading_rad,half_width_m\n";
  for (int i = 0; i <= 500; ++i) {
    const double s = std::floor(i / 2.0) * 2.0 + (i % 2 ? 0.9 : 0.0);
    const double a = std::max(0.0, s - kBendStart_m) / kBendRadius_m;  // heading
    const double x = s < kBendStart_m ? s : kBendStart_m + kBendRadius_m * std::sin(a);
    const double y = s < kBendStart_m ? 0.0 : kBendRadius_m * (1.0 - std::cos(a));
    const double z = 2.0 * std::sin(s / 80.0) + 0.03 * std::sin(1.7 * s);
    char row[160];
    std::snprintf(row, sizeof row, "%.3f,%.4f,%.4f,%.4f,%.6f,%.2f\n", s, x, y, z, a, kTrackHalfWidth_m);
    csv += row;
  }
  return csv;
}

inline RunLog CurvedTestRun() {
  RunLog log = TestRun();
  log.track = ParseTrackCsv(CurvedTrackCsv());
  for (LogRow& r : log.rows) r.lateral_m = {-1.75, -1.75, -1.75 + 0.2 * r.t_s};
  return log;
}

}  // namespace mixsim::render
