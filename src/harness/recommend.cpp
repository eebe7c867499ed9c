#include "harness/recommend.h"

#include "harness/run_plan.h"

#include <holdfast/solver.h>

#include <map>

namespace holdfast::harness {

RecommendOutcome recommend(const SweepSpec& spec, double target, int jobs, const std::atomic<bool>* cancel,
                           const std::function<void(const SweepProgress&)>& on_progress, const SolverList& solvers) {
  const Plan plan = plan_runs(spec, solvers);
  std::map<int, std::vector<std::size_t>> by_points;  // ascending m
  for (const auto& run : plan.runs) by_points[run.case_settings.points].push_back(run.index);

  RecommendOutcome outcome;
  std::map<std::size_t, RunRow> finished;
  SweepProgress progress;
  progress.total = plan.runs.size();
  const Stopwatch clock;
  for (const auto& [m, todo] : by_points) {
    execute_runs(
        plan.runs, todo, [&](const RunSpec& run) { return plan.model_of(run); }, solvers, jobs, cancel, finished,
        [&](const RunOutput& output) {
          ++progress.done;
          ++progress.ran;
          progress.elapsed = clock.seconds();
          progress.last = &output.row;
          if (on_progress) on_progress(progress);
        });
    const RunRow* best = nullptr;
    for (const std::size_t index : todo) {
      const auto it = finished.find(index);
      if (it == finished.end()) continue;
      outcome.rows.push_back(it->second);
      const RunRow& row = it->second;
      if (!row.failed() && (!best || row.quality.q1 > best->quality.q1)) best = &row;
    }
    if (cancel && cancel->load()) {
      outcome.interrupted = true;
      break;
    }
    if (!best) continue;
    outcome.best.push_back(*best);
    if (best->quality.force_closure && best->quality.q1 >= target) {
      outcome.points = m;
      break;
    }
  }
  return outcome;
}

}  // namespace holdfast::harness
