// One run of a sweep: the problem built from the run's case, the solver from its settings, the
// solve, and the row that records it. A run that throws is a row with status "error" and the
// message; the sweep goes on.
#pragma once

#include "harness/run_plan.h"
#include "harness/run_row.h"

#include <holdfast/problem.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::harness {

struct RunOutput {
  RunRow row;
  std::vector<TracePoint> trace;
  // Stopped by an interrupt before it finished: not a result, and not to be recorded (a
  // resumed sweep runs it again).
  bool interrupted = false;
};

// The initial set of a warm-started run, and the run it came from.
struct WarmStart {
  std::vector<int> set;
  std::string from;  // run id
};

// The better, by the problem's score, of: the best set of the run for the next lower mu (same
// m), and the best set of the run for the next smaller m grown by the candidates whose
// normal-force wrenches are least like those of the set (each the one whose largest cosine to
// the members is smallest, ties to the lowest id). A superset's hull contains the subset's, and
// a wider cone the narrower one, so a solver that never returns worse than its initial set
// never falls as m or mu grows. Either run may be missing or failed; empty when both are.
WarmStart warm_start_set(const Problem& problem, const RunRow* fewer, const RunRow* lower_mu);

// Runs `run` on `model` with solver `entry`; `fewer` and `lower_mu` are the finished runs a
// warm start draws on (null when there are none). `cancel`, when set, stops the solve.
RunOutput execute_run(const RunSpec& run, const std::shared_ptr<const Model>& model, const SolverEntry& entry,
                      const RunRow* fewer, const RunRow* lower_mu, const std::atomic<bool>* cancel);

}  // namespace holdfast::harness
