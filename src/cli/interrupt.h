// Ctrl-C (SIGINT) and SIGTERM while a command runs: a search stops at its next check and reports
// the best set so far, a sweep stops its runs and keeps every finished row; the exit status
// (128 + the signal: 130, 143) tells a script that the run was cut short. The handler is
// one-shot: a second signal ends the program the usual way, should the work not reach a check.
#pragma once

#include <atomic>
#include <string>

namespace holdfast::cli {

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
  // 0 when no signal came, else 128 + the signal.
  static int exit_status();
  // "SIGINT" or "SIGTERM"; empty when no signal came.
  static std::string signal_name();

 private:
  struct Saved;
  Saved* saved_;
};

}  // namespace holdfast::cli
