// The built program run in a process group of its own and sent signals, as a terminal's Ctrl-C
// or GNU timeout would: for the tests of interruption (SPEC section 5).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace holdfast::test {

struct Interrupted {
  bool exited = false;  // false: killed by a signal, or still running after 60 s
  int status = -1;
  std::string out, err;
  double seconds_after_last_signal = 0.0;  // until the program ended
};

// A signal to send, `after` seconds after the previous one (the first: after the handler is
// installed), to the program or, with `group`, to its whole process group (as GNU timeout does).
struct SignalAt {
  int number;
  double after;
  bool group = false;
};

// Runs the program in a process group of its own, sends `signals` (stopping early should it end
// first), calls `after_signals` (when given: to let a model read from a pipe arrive only now),
// and waits for it to end.
Interrupted signal_run(const std::vector<std::string>& args, const std::vector<SignalAt>& signals,
                       const std::function<void()>& after_signals = {});

// Runs the program, sends `signal_number` `delay` seconds after its handler is installed, and
// waits for it to end.
Interrupted interrupt_run(const std::vector<std::string>& args, int signal_number, double delay);

}  // namespace holdfast::test
