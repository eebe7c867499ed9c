#include "harness/regression.h"

#include "harness/run_log.h"
#include "harness/run_plan.h"

#include <holdfast/errors.h>
#include <holdfast/model_io.h>
#include <holdfast/run_settings.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace holdfast::harness {
namespace {

std::string digits(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.12g", value);
  return text;
}

bool moved(double expected, double actual, double tolerance) {
  return std::fabs(expected - actual) > tolerance * std::max(std::fabs(expected), std::fabs(actual));
}

std::vector<std::string> changes_between(const RunRow& expected, const RunRow& actual, double tolerance) {
  std::vector<std::string> changes;
  if (actual.failed()) return {"the run failed: " + actual.error};
  const auto compare = [&](const char* name, double a, double b) {
    if (!moved(a, b, tolerance)) return;
    char relative[32];
    std::snprintf(relative, sizeof relative, "%.2e", std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b)));
    changes.push_back(std::string(name) + " " + digits(a) + " -> " + digits(b) + " (relative " + relative + ")");
  };
  compare("q1", expected.quality.q1, actual.quality.q1);
  compare("q2", expected.quality.q2, actual.quality.q2);
  if (expected.elements != actual.elements) {
    changes.push_back("elements " + ids_text(expected.elements) + " -> " + ids_text(actual.elements));
  }
  return changes;
}

// The runs of the chosen rows, checked (solver, settings, limits, model) before any runs.
std::vector<RunSpec> runs_of(const std::vector<RunRow>& rows, const std::vector<std::size_t>& chosen,
                             const std::vector<long>& lines, const CheckOptions& options, const SolverList& solvers,
                             std::map<std::pair<std::string, int>, std::shared_ptr<const Model>>& models) {
  std::vector<RunSpec> runs;
  for (const std::size_t i : chosen) {
    const auto refuse = [&](const std::string& problem) { throw InputError(options.table, lines[i], problem); };
    RunSpec run;
    try {
      run = run_from_row(rows[i], options.root);
      const SolverEntry& entry = find_entry(solvers, run.solver);
      entry.make(run.settings, RunSettings{});
      entry.require_honoured(run.limits);
    } catch (const InputError& error) {
      refuse(error.problem());
    } catch (const std::invalid_argument& error) {
      refuse(error.what());
    }
    auto& model = models[{run.model_path, run.refine}];
    if (!model) {
      try {
        model = std::make_shared<const Model>(refine(load_model(run.model_path), run.refine));
      } catch (const InputError& error) {
        refuse(std::string("model: ") + error.what());
      }
    }
    run.index = runs.size();
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace

CheckOutcome check_regression(const CheckOptions& options, const SolverList& solvers) {
  std::vector<long> lines;
  std::vector<RunRow> rows = read_runs_csv(options.table, &lines);
  CheckOutcome outcome;
  outcome.table_rows = rows.size();
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].failed()) continue;  // a reference row records a result
    if (options.max_row_seconds && rows[i].seconds > *options.max_row_seconds) continue;
    chosen.push_back(i);
  }
  if (rows.empty()) throw InputError(options.table, 0, "no rows to check");
  std::map<std::pair<std::string, int>, std::shared_ptr<const Model>> models;
  const std::vector<RunSpec> runs = runs_of(rows, chosen, lines, options, solvers, models);

  std::vector<std::size_t> todo(runs.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  std::map<std::size_t, RunRow> finished;
  SweepProgress progress;
  progress.total = runs.size();
  const Stopwatch clock;
  execute_runs(
      runs, todo, [&](const RunSpec& run) { return models.at({run.model_path, run.refine}); }, solvers, options.jobs,
      options.cancel, finished, [&](const RunOutput& output) {
        ++progress.done;
        ++progress.ran;
        progress.elapsed = clock.seconds();
        progress.last = &output.row;
        if (options.on_progress) options.on_progress(progress);
      });
  outcome.checked = finished.size();
  outcome.interrupted = finished.size() < runs.size();
  for (auto& [position, actual] : finished) {
    const std::size_t i = chosen[position];
    actual.run_id = rows[i].run_id;
    actual.run_index = rows[i].run_index;
    auto changes = changes_between(rows[i], actual, options.tolerance);
    if (!changes.empty()) outcome.moved.push_back({lines[i], rows[i], actual, std::move(changes)});
    if (options.refresh) rows[i] = actual;
  }
  if (options.refresh && !outcome.interrupted) {
    recompute_derived(rows);
    write_runs_csv(options.table, rows);
  }
  return outcome;
}

std::string moved_text(const CheckedRow& row) {
  std::string text = "line " + std::to_string(row.line) + " (" + describe_run(row.expected) + "): ";
  for (std::size_t i = 0; i < row.changes.size(); ++i) text += (i ? "; " : "") + row.changes[i];
  return text;
}

}  // namespace holdfast::harness
