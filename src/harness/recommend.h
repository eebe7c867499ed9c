// The paper's conclusion put to use: the smallest number of points m whose best set reaches a
// target Q1, found by sweeping m upward on one model and one friction value.
#pragma once

#include "harness/run_row.h"
#include "harness/sweep.h"
#include "harness/sweep_spec.h"

#include <registry.h>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace holdfast::harness {

struct RecommendOutcome {
  std::optional<int> points;     // the smallest m whose best set reaches the target
  std::vector<RunRow> rows;      // every run, m by m (each solver variant and seed)
  std::vector<RunRow> best;      // the best run of each m swept
  bool interrupted = false;
};

// `spec` holds one model, one mu, the m values to try in increasing order and the solvers;
// the runs of each m (every variant and seed) run on `jobs` threads, and the sweep stops at the
// first m whose best Q1 (of force-closure sets) reaches `target`.
RecommendOutcome recommend(const SweepSpec& spec, double target, int jobs, const std::atomic<bool>* cancel,
                           const std::function<void(const SweepProgress&)>& on_progress,
                           const SolverList& solvers = solver_registry());

}  // namespace holdfast::harness
