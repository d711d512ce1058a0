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

std::vector<CollisionEvent> NextContacts(const WorldSpec& world, const SimState& s, ContactState* c) {
  std::vector<CollisionEvent> events;
  const std::vector<std::string> names = run_files::VehicleNames(world.NumAvs());
  for (int i = 0; i < world.NumAvs(); ++i) {
    const bool hit = InContact(world, s, i);
    if (hit && !c->touching[i]) {
      events.push_back({s.t_s, i, run_files::PairName(names[i], names[i + 1]), c->closing_mps[i]});
    }
    c->touching[i] = hit;
    c->closing_mps[i] = ClosingMps(s, i);
  }
  return events;
}

std::vector<CollisionEvent> StartContacts(const WorldSpec& world, const SimState& s, ContactState* c) {
  c->touching.assign(world.NumAvs(), false);
  c->closing_mps.assign(world.NumAvs(), 0.0);
  for (int i = 0; i < world.NumAvs(); ++i) c->closing_mps[i] = ClosingMps(s, i);
  return NextContacts(world, s, c);
}

}  // namespace mixsim
