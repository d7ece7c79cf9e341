#include "host/runtime/signals.hpp"

#include <initializer_list>

namespace leash::runtime {
namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_save = 0;
volatile std::sig_atomic_t g_reset = 0;

void on_signal(int signal_number) {
  if (signal_number == SIGUSR1) {
    g_save = 1;
  } else if (signal_number == SIGUSR2) {
    g_reset = 1;
  } else {
    g_stop = 1;
  }
}

}  // namespace

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  for (const int signal_number : {SIGTERM, SIGINT, SIGUSR1, SIGUSR2}) sigaction(signal_number, &action, nullptr);
}

SignalRequests take_signal_requests() {
  SignalRequests requests;
  requests.stop = g_stop != 0;
  if (g_save != 0) {
    g_save = 0;
    requests.save = true;
  }
  if (g_reset != 0) {
    g_reset = 0;
    requests.reset = true;
  }
  return requests;
}

bool stop_requested() { return g_stop != 0; }

}  // namespace leash::runtime
