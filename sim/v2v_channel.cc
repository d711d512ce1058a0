#include "sim/v2v_channel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/gp_train.h"

namespace mixsim {
namespace {

// Steps of a duration on the grid, rounded up (a message is never early), robust to the
// representation error of e.g. 0.15 / 0.05.
std::int64_t StepsAtLeast(double duration_s, double dt_s) {
  const double x = duration_s / dt_s;
  const double nearest = std::round(x);
  return static_cast<std::int64_t>(std::abs(x - nearest) < 1e-9 ? nearest : std::ceil(x));
}

}  // namespace

V2vChannel::V2vChannel(const V2vSpec& spec, int senders, double dt_s, std::uint64_t seed)
    : delay_steps_(static_cast<int>(std::max<std::int64_t>(1, StepsAtLeast(spec.delay_s, dt_s)))),
      period_steps_(static_cast<int>(std::max<std::int64_t>(1, StepsAtLeast(spec.period_s, dt_s)))),
      loss_(spec.loss),
      dt_s_(dt_s),
      rng_(seed),
      newest_sent_step_(static_cast<std::size_t>(senders), -1),
      held_(static_cast<std::size_t>(senders), V2vReceived{0.0, std::numeric_limits<double>::infinity()}) {}

void V2vChannel::Send(std::int64_t step, const std::vector<double>& a_mps2) {
  if (step % period_steps_ != 0) return;
  for (std::size_t i = 0; i < a_mps2.size() && i < held_.size(); ++i) {
    // One draw per message whatever the loss, so the stream does not depend on it.
    const bool lost = UniformUnit(&rng_) < loss_;
    if (lost) continue;
    in_flight_.push_back(Message{step, step + delay_steps_, static_cast<int>(i), a_mps2[i]});
  }
}

const std::vector<V2vReceived>& V2vChannel::Receive(std::int64_t step) {
  while (!in_flight_.empty() && in_flight_.front().arrives_step <= step) {
    const Message& m = in_flight_.front();
    if (m.sent_step > newest_sent_step_[m.sender]) {
      newest_sent_step_[m.sender] = m.sent_step;
      held_[m.sender].a_mps2 = m.a_mps2;
    }
    in_flight_.pop_front();
  }
  for (std::size_t i = 0; i < held_.size(); ++i) {
    held_[i].age_s = newest_sent_step_[i] < 0 ? std::numeric_limits<double>::infinity()
                                              : static_cast<double>(step - newest_sent_step_[i]) * dt_s_;
  }
  return held_;
}

}  // namespace mixsim
