// Vehicle-to-vehicle communication between the AVs (world key `v2v`, docs/worlds.md):
// every AV broadcasts the acceleration it was commanded at each send time; a message is
// delivered delay_s later (at the first control step at or after its send time plus the
// delay), unless it is lost (each message independently with probability loss, from the
// channel's own random stream). A receiver keeps the newest delivered message of each
// sender and knows its age; a lost message leaves the last one in place. Sensors (gaps,
// speeds) are separate: this carries only what a car cannot measure, its own intent.
//
// Timing on the control grid t_k = k dt: the commands of step k are sent at t_k (after the
// controller ran), so a controller at step k sees at the earliest the messages of step
// k - max(1, ceil(delay_s / dt)). Messages go out every period_s (a multiple of dt, the
// first at t = 0).
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

namespace mixsim {

struct V2vSpec {
  double delay_s = 0.0;   // from sending to delivery
  double period_s = 0.0;  // between two messages of one sender; 0: every control step
  double loss = 0.0;      // probability that a message is lost, in [0, 1)
};

// What a receiver holds of one sender at step k.
struct V2vReceived {
  double a_mps2 = 0.0;  // the sender's commanded acceleration in its newest delivered message
  double age_s = 0.0;   // t_k minus that message's send time; +inf before the first delivery
};

// The channel's state: in flight and delivered messages, and its random stream. Part of
// SimState; reset with it.
class V2vChannel {
 public:
  V2vChannel() = default;
  // `seed` seeds the loss stream (the world seed mixed with a constant of the channel's own).
  V2vChannel(const V2vSpec& spec, int senders, double dt_s, std::uint64_t seed);

  // The commands applied at step k (sent at t_k = k dt when k is a send step).
  void Send(std::int64_t step, const std::vector<double>& a_mps2);
  // Delivers what has arrived by step k and returns, per sender, what a receiver holds.
  const std::vector<V2vReceived>& Receive(std::int64_t step);

 private:
  struct Message {
    std::int64_t sent_step = 0;
    std::int64_t arrives_step = 0;
    int sender = 0;
    double a_mps2 = 0.0;
  };
  int delay_steps_ = 1, period_steps_ = 1;
  double loss_ = 0.0, dt_s_ = 0.1;
  std::mt19937_64 rng_;
  std::deque<Message> in_flight_;  // in send order; arrival order is the same (one delay)
  std::vector<std::int64_t> newest_sent_step_;
  std::vector<V2vReceived> held_;
};

}  // namespace mixsim
