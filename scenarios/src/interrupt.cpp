#include "proprotor/scenarios/interrupt.h"

#include <unistd.h>

#include <csignal>

namespace proprotor::scenarios {

namespace {
std::atomic<bool> g_interrupt{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void OnInterrupt(int signal) {
  g_interrupt.store(true);
  std::signal(signal, SIG_DFL);  // a second signal ends the process
  static const char kSay[] = "\nproprotor: stopping after the current iteration, writing what was computed "
                             "(signal again to abort)\n";
  const ssize_t ignored = write(STDERR_FILENO, kSay, sizeof kSay - 1);  // async-signal-safe
  (void)ignored;
}
}  // namespace

std::atomic<bool>& InterruptFlag() { return g_interrupt; }

void InstallInterruptHandler() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
}

}  // namespace proprotor::scenarios
