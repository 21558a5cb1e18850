#include "core/run/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace strand {

namespace {

std::atomic<bool> stop_requested{false};
std::atomic<int> signals_received{0};

extern "C" void on_signal(int signal) {
  stop_requested.store(true);
  // A third signal takes the default action (ends the process) for an impatient user. Not the
  // second: `timeout` and process-group kills deliver the same signal twice.
  if (signals_received.fetch_add(1) + 1 >= 2) std::signal(signal, SIG_DFL);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return stop_requested.load(); }

void request_interrupt(bool value) { stop_requested.store(value); }

}  // namespace strand
