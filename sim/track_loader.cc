#include "sim/track_loader.h"

#include <cmath>
#include <sstream>

#include "common/limits.h"

namespace mixsim {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinRadiusM = 10.0;

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A list key of `r`'s map: each element read by `read(element, element_path)`.
template <typename Read>
void ForEach(ParamReader& r, const YAML::Node& node, const std::string& path, const char* key,
             const char* what, Read read) {
  if (!r.Has(key)) return;
  r.Use(key);
  const YAML::Node list = node[key];
  if (!list.IsSequence()) r.Fail(key, std::string("expected a list of ") + what);
  for (size_t i = 0; i < list.size(); ++i) read(list[i], path + "." + key + "[" + std::to_string(i) + "]");
}

TrackSegment ReadSegment(const YAML::Node& node, const std::string& path, const YamlSource& src) {
  const Params p = MapToParams(node, path, src);
  ParamReader r(p);
  TrackSegment seg;
  if (r.Has("straight_m") == r.Has("arc_m")) {
    throw ConfigError(MarkOf(node, path, src), path,
                      "expected exactly one of straight_m or arc_m, got " +
                          std::string(r.Has("arc_m") ? "both" : "neither"));
  }
  if (r.Has("straight_m")) {
    seg.length_m = r.PositiveDouble("straight_m", 0.0);
  } else {
    seg.length_m = r.PositiveDouble("arc_m", 0.0);
    r.Require("radius_m", "the signed radius of the arc in m, > 0 turning left");
    const double radius = r.Double("radius_m", 0.0);
    if (std::abs(radius) < kMinRadiusM) {
      r.Fail("radius_m", "expected |radius_m| >= " + Num(kMinRadiusM) + ", got " + Num(radius));
    }
    if (seg.length_m / std::abs(radius) > kPi + 1e-12) {
      r.Fail("arc_m", "expected an arc of at most half a turn (arc_m <= pi |radius_m| = " +
                          Num(kPi * std::abs(radius)) + "), got " + Num(seg.length_m));
    }
    seg.curvature_1pm = 1.0 / radius;
  }
  r.Finish();
  return seg;
}

}  // namespace

TrackSpec ReadTrackSpec(const YAML::Node& node, const std::string& path, const YamlSource& src) {
  const Params p = MapToParams(node, path, src);
  ParamReader r(p);
  TrackSpec t;
  t.start_s_m = r.Double("start_s_m", 0.0);
  t.half_width_m = r.Double("half_width_m", t.half_width_m, 1.5, 20.0);
  r.Require("segments", "a list of {straight_m} or {arc_m, radius_m} maps");
  ForEach(r, node, path, "segments", "{straight_m} or {arc_m, radius_m} maps",
          [&](const YAML::Node& n, const std::string& ep) { t.segments.push_back(ReadSegment(n, ep, src)); });
  if (t.segments.empty()) r.Fail("segments", "expected at least one segment, got an empty list");
  if (t.LengthM() > limits::kMaxTrackLengthM) {
    r.Fail("segments", "expected a track of at most " + Num(limits::kMaxTrackLengthM) + " m, got " + Num(t.LengthM()));
  }
  const double end = t.start_s_m + t.LengthM();
  ForEach(r, node, path, "elevation", "{s_m, z_m} maps", [&](const YAML::Node& n, const std::string& ep) {
    const Params ep_params = MapToParams(n, ep, src);
    ParamReader er(ep_params);
    er.Require("s_m", "the arc length in m");
    er.Require("z_m", "the road height in m");
    TrackElevationPoint e;
    e.s_m = er.Double("s_m", 0.0);
    e.z_m = er.Double("z_m", 0.0, -1000.0, 1000.0);
    er.Finish();
    if (!t.elevation.empty() && !(e.s_m > t.elevation.back().s_m)) {
      er.Fail("s_m", "expected an arc length after the previous point (> " + Num(t.elevation.back().s_m) +
                         "), got " + Num(e.s_m));
    }
    t.elevation.push_back(e);
  });
  ForEach(r, node, path, "bumps", "{s_m, length_m, height_m} maps", [&](const YAML::Node& n, const std::string& bp) {
    const Params bp_params = MapToParams(n, bp, src);
    ParamReader br(bp_params);
    br.Require("s_m", "the bump's centre along the track in m");
    br.Require("height_m", "the bump's height in m (< 0 a dip)");
    TrackBump b;
    b.s_m = br.Double("s_m", 0.0, t.start_s_m, end);
    b.length_m = br.Double("length_m", 3.0, 1.0, 50.0);
    b.height_m = br.Double("height_m", 0.0, -0.3, 0.3);
    br.Finish();
    t.bumps.push_back(b);
  });
  r.Finish();
  return t;
}

}  // namespace mixsim
