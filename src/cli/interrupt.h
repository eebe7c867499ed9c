// Ctrl-C (SIGINT) and SIGTERM while a command runs: a search stops at its next check and reports
// the best set so far, a sweep stops its runs and keeps every finished row; the exit status
// (128 + the signal: 130, 143) tells a script that the run was cut short.
//
// The handler stays installed for the guard's lifetime, so that a second signal arriving while the
// first is honoured does not kill the program before it writes what it has: GNU `timeout` signals
// the program and then its whole process group, and an impatient Ctrl-C comes twice. The second
// signal starts a grace period (kGraceSeconds), which a watchdog thread enforces, so that work that
// never reaches a check still ends; a third signal ends it at once. Such a forced end prints one
// line on standard error and exits with kForcedExitStatus (3), a status of its own: a script can
// tell "interrupted, best result written" (130, 143) from "interrupted, nothing written" (3).
#pragma once

#include <atomic>
#include <string>

namespace holdfast::cli {

// The exit status of a forced end (grace period over, or a third signal).
constexpr int kForcedExitStatus = 3;
// Seconds from the second signal to the forced end: ample for a search to reach its next check
// and write its result, short enough for someone waiting at a terminal.
constexpr double kGraceSeconds = 5.0;

// Installs the handler for its lifetime (one at a time), the previous handlers restored after.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Set by the handler: what Termination::cancel points at.
  static const std::atomic<bool>* flag();
  static bool interrupted();
  // 0 when no signal came, else 128 + the first signal.
  static int exit_status();
  // "SIGINT" or "SIGTERM" (the first signal); empty when no signal came.
  static std::string signal_name();

 private:
  struct Saved;
  Saved* saved_;
};

}  // namespace holdfast::cli
