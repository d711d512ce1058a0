#include "sim/collisions.h"

#include "common/run_files.h"

namespace mixsim {
namespace {

double ClosingMps(const SimState& s, int pair) {
  const int n = static_cast<int>(s.av_v_mps.size());
  const double v_rear = pair + 1 < n ? s.av_v_mps[pair + 1] : s.hv_v_mps;
  return v_rear - s.av_v_mps[pair];
}

}  // namespace

double BumperGapM(const WorldSpec& world, const SimState& s, int pair) {
  const int n = static_cast<int>(s.av_p_m.size());
  const double p_rear = pair + 1 < n ? s.av_p_m[pair + 1] : s.hv_p_m;
  // As sim/metrics.cc's Gaps(): the front-bumper gap, then the front vehicle's length.
  return (s.av_p_m[pair] - p_rear) - world.avs[pair].length_m;
}

bool InContact(const WorldSpec& world, const SimState& s, int pair) {
  if (!s.pair_contact.empty()) return s.pair_contact[pair];
  return BumperGapM(world, s, pair) < kContactToleranceM;
}

std::vector<CollisionEvent> CollisionTracker::Start(const WorldSpec& world, const SimState& s) {
  world_ = &world;
  touching_.assign(world.NumAvs(), false);
  closing_mps_.assign(world.NumAvs(), 0.0);
  for (int i = 0; i < world.NumAvs(); ++i) closing_mps_[i] = ClosingMps(s, i);
  return Begun(s);
}

std::vector<CollisionEvent> CollisionTracker::Next(const SimState& s) { return Begun(s); }

std::vector<CollisionEvent> CollisionTracker::Begun(const SimState& s) {
  std::vector<CollisionEvent> events;
  const std::vector<std::string> names = run_files::VehicleNames(world_->NumAvs());
  for (int i = 0; i < world_->NumAvs(); ++i) {
    const bool hit = InContact(*world_, s, i);
    if (hit && !touching_[i]) {
      events.push_back({s.t_s, i, run_files::PairName(names[i], names[i + 1]), closing_mps_[i]});
    }
    touching_[i] = hit;
    closing_mps_[i] = ClosingMps(s, i);
  }
  return events;
}

}  // namespace mixsim
