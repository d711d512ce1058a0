#include "common/interrupt.h"

#include <csignal>
#include <string>

namespace mixsim {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnSignal(int signal) { g_signal = signal; }

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // the second signal takes the default action
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int PendingSignal() { return g_signal; }

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                         "; its temporary files are removed"),
      signal_(signal) {}

void ThrowIfInterrupted() {
  if (const int s = g_signal; s != 0) throw Interrupted(s);
}

}  // namespace mixsim
