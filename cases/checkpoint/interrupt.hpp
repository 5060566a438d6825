// Clean interruption of a run by SIGINT (Ctrl-C) or SIGTERM. While an InterruptGuard
// lives, the first signal only sets a flag (and prints one line to stderr): the time
// loop polls interruptRequested() once per step, finishes the step, writes a
// checkpoint and its partial outputs, and exits with interruptExitCode(). A second
// signal exits at once with the same code (_exit: no destructors, no buffered output),
// which leaves every atomically written file (checkpoints, outputs) intact.
// Exit codes: 128 + the signal number, the shell's convention: 130 for SIGINT, 143 for
// SIGTERM (distinct from 0 = done, 1 = failed run, 2 = bad input).
// One guard at a time (std::logic_error otherwise); the destructor restores the
// previous handlers and clears the flag.
#pragma once

namespace rw {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

bool interruptRequested();  // a first signal arrived since the guard was made
int interruptSignal();      // its number, 0 when none
int interruptExitCode();    // 128 + interruptSignal() (130 for SIGINT)

}  // namespace rw
