#include "harness/runner.h"

#include <holdfast/contact.h>
#include <holdfast/quality.h>
#include <holdfast/run_settings.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace holdfast::harness {
namespace {

// The case's columns, known before the run.
RunRow case_row(const RunSpec& run, const Model& model) {
  RunRow row;
  row.run_id = run.run_id;
  row.run_index = static_cast<long long>(run.index);
  row.model = run.model;
  row.refine = run.refine;
  row.candidates = run.candidates;
  row.element_count = model.element_count();
  row.dimension = model.dimension();
  row.set_case(run.case_settings);
  row.label = run.label;
  row.solver = run.solver;
  for (const auto& [name, value] : run.settings) row.settings.emplace_back(name, value);
  row.limits = run.limits;
  row.seed = run.seed;
  row.threads = run.threads;
  row.warm_start = run.warm_start;
  return row;
}

void record_result(const Result& result, const Solver& solver, RunRow& row) {
  row.settings.clear();
  for (const auto& setting : solver.settings()) row.settings.emplace_back(setting.name, setting.text());
  row.status = to_string(result.status);
  row.start = result.start;
  row.start_element = result.start_element;
  row.quality = result.quality;
  row.elements = result.elements;
  row.evaluations = result.evaluations;
  row.pruned = result.pruned;
  row.bound_evaluations = result.bound_evaluations;
  row.visits = result.visits;
  row.seconds = result.seconds;
  for (const auto& one : result.runs) {
    row.starts.push_back({one.start, one.start_element, to_string(one.status), one.quality, one.elements,
                          one.evaluations, one.visits, one.seconds});
  }
}

// A usable set of size `size` from a finished run: every element a candidate, none repeated.
bool usable(const RunRow* row, std::size_t size, const Problem& problem) {
  if (!row || row->failed() || row->elements.size() != size) return false;
  const auto& candidates = problem.candidates();
  return std::all_of(row->elements.begin(), row->elements.end(), [&](int id) {
    return std::find(candidates.begin(), candidates.end(), id) != candidates.end();
  });
}

// `set` grown to m elements, each added the candidate least like the members.
std::vector<int> grown(std::vector<int> set, const Problem& problem) {
  const Eigen::MatrixXd& directions = problem.wrenches().normal_wrench_directions();
  while (static_cast<int>(set.size()) < problem.points()) {
    int chosen = -1;
    double chosen_cosine = std::numeric_limits<double>::infinity();
    for (const int candidate : problem.candidates()) {
      if (std::find(set.begin(), set.end(), candidate) != set.end()) continue;
      double largest = -std::numeric_limits<double>::infinity();
      for (const int member : set) largest = std::max(largest, directions.col(candidate).dot(directions.col(member)));
      if (largest < chosen_cosine || (largest == chosen_cosine && candidate < chosen)) {
        chosen = candidate;
        chosen_cosine = largest;
      }
    }
    if (chosen < 0) break;
    set.push_back(chosen);
  }
  std::sort(set.begin(), set.end());
  return set;
}

}  // namespace

WarmStart warm_start_set(const Problem& problem, const RunRow* fewer, const RunRow* lower_mu) {
  const std::size_t m = static_cast<std::size_t>(problem.points());
  WarmStart from_lower_mu, from_fewer;
  if (usable(lower_mu, m, problem)) from_lower_mu = {lower_mu->elements, lower_mu->run_id};
  if (fewer && usable(fewer, fewer->elements.size(), problem) && fewer->elements.size() < m) {
    from_fewer = {grown(fewer->elements, problem), fewer->run_id};
  }
  if (from_fewer.set.size() != m) return from_lower_mu;
  if (from_lower_mu.set.empty()) return from_fewer;
  const Score lower_mu_score = problem.score(problem.report(from_lower_mu.set));
  const Score fewer_score = problem.score(problem.report(from_fewer.set));
  return is_better(fewer_score, lower_mu_score) ? from_fewer : from_lower_mu;
}

RunOutput execute_run(const RunSpec& run, const std::shared_ptr<const Model>& model, const SolverEntry& entry,
                      const RunRow* fewer, const RunRow* lower_mu, const std::atomic<bool>* cancel) {
  RunOutput output;
  RunRow& row = output.row;
  row = case_row(run, *model);
  try {
    const std::unique_ptr<Problem> made = run.case_settings.problem(model, run.refine);
    const Problem& problem = *made;
    ParamMap params = run.settings;
    if (run.warm_start) {
      const WarmStart warm = warm_start_set(problem, fewer, lower_mu);
      if (!warm.set.empty()) {
        std::string ids;
        for (const int id : warm.set) ids += (ids.empty() ? "" : ",") + std::to_string(id);
        params["init"] = ids;
        row.init = warm.set;
        row.warm_from = warm.from;
      }
    }
    RunSettings run_settings;
    run_settings.seed = run.seed;
    run_settings.threads = run.threads;
    const auto solver = entry.make(params, run_settings);
    Termination termination = run.limits;
    termination.cancel = cancel;
    entry.require_honoured(termination);
    const Result result = solver->solve(problem, termination);
    if (cancel && cancel->load()) {
      output.interrupted = true;
      return output;
    }
    record_result(result, *solver, row);
    output.trace = result.trace;
  } catch (const std::exception& error) {
    if (cancel && cancel->load()) {
      output.interrupted = true;
      return output;
    }
    row.status = "error";
    row.error = error.what();
  }
  return output;
}

}  // namespace holdfast::harness
