// SIGINT and SIGTERM end a command cleanly: the handler only records the signal
// (async-signal-safe); the long loops (the run, the clip) call ThrowIfInterrupted, and
// the unwinding removes every temporary (OutputDirectory, a clip's partial file). The
// CLI exits 128 + the signal: 130 for SIGINT, 143 for SIGTERM.
#pragma once

#include <stdexcept>

namespace mixsim {

// Installs the handlers for SIGINT and SIGTERM; a second signal kills as usual.
void InstallInterruptHandlers();
// The signal received since InstallInterruptHandlers, or 0.
int PendingSignal();

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted once a signal has arrived.
void ThrowIfInterrupted();

}  // namespace mixsim
