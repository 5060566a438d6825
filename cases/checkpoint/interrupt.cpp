#include "cases/checkpoint/interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <stdexcept>

namespace rw {

namespace {

volatile std::sig_atomic_t g_signal = 0;
bool g_installed = false;
struct sigaction g_old_int, g_old_term;

extern "C" void onInterrupt(int sig) {
  if (g_signal != 0) _exit(128 + g_signal);  // the second signal: at once
  g_signal = sig;
  static const char msg[] =
      "\nrailweld: interrupted; finishing the step and writing a checkpoint (interrupt again to quit at once)\n";
  const ssize_t ignored = write(STDERR_FILENO, msg, sizeof msg - 1);  // async-signal-safe
  (void)ignored;
}

}  // namespace

InterruptGuard::InterruptGuard() {
  if (g_installed) throw std::logic_error("InterruptGuard: one guard at a time");
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file writes in progress resume
  if (sigaction(SIGINT, &sa, &g_old_int) != 0 || sigaction(SIGTERM, &sa, &g_old_term) != 0)
    throw std::runtime_error("InterruptGuard: sigaction failed");
  g_installed = true;
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_signal = 0;
  g_installed = false;
}

bool interruptRequested() { return g_signal != 0; }
int interruptSignal() { return g_signal; }
int interruptExitCode() { return 128 + g_signal; }

}  // namespace rw
