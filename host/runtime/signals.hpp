#pragma once
// The runtime's signals, turned into flags the control loop reads at each step (a handler may do nothing else
// safely):
//   SIGTERM, SIGINT  stop: motors first (zero velocity, then idle), then save, then exit 0
//   SIGUSR1          save the memory now
//   SIGUSR2          the operator's reset of a latched supervisor state (a stalled loop, a motor fault)
// Installed without SA_RESTART, so a signal also ends the loop's clock_nanosleep early.

#include <csignal>

namespace leash::runtime {

struct SignalRequests {
  bool stop = false;
  bool save = false;
  bool reset = false;
};

void install_signal_handlers();
/// The requests since the last call (each flag cleared as it is read; stop stays set once seen).
SignalRequests take_signal_requests();
/// Whether a stop was asked for, without taking the other requests.
bool stop_requested();

}  // namespace leash::runtime
