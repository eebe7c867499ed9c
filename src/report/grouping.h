// How the report groups a run log's rows: by series (model and contact settings), case (series,
// m, mu) and solver label, and the lines of Q1 along m and along mu that findings and the
// monotonicity table walk.
#pragma once

#include "report/run_report.h"

#include <harness/run_log.h>

#include <cstddef>
#include <iterator>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace holdfast::report {

SeriesKey series_of(const harness::RunRow& row);

// A run that finished (neither failed nor skipped).
bool usable(const harness::RunRow& row);

// Labels in the order the run log first names them.
std::vector<std::string> label_order(const harness::RunLog& log);
std::size_t label_rank(const std::vector<std::string>& order, const std::string& label);

// The rows `keep` accepts, grouped by case and label: (series, m, mu, the label's rank in the log).
using CaseAndLabel = std::tuple<SeriesKey, int, double, std::size_t>;
template <class Keep>
std::map<CaseAndLabel, std::vector<const harness::RunRow*>> by_case_and_label(const harness::RunLog& log, Keep&& keep) {
  const auto order = label_order(log);
  std::map<CaseAndLabel, std::vector<const harness::RunRow*>> groups;
  for (const auto& row : log.rows) {
    if (keep(row)) groups[{series_of(row), row.points, row.mu, label_rank(order, row.label)}].push_back(&row);
  }
  return groups;
}

// Q1 against m for each mu (a series' lines), and the same transposed: against mu for each m.
using ByMu = std::map<double, std::map<int, double>>;
using ByM = std::map<int, std::map<double, double>>;

ByM by_m_of(const ByMu& by_mu);

// Every step along m (mu fixed) or along mu (m fixed) of a series' lines, in order, as
// step(m, mu, to, q_from, q_to): along m, from m to the next m `to` at mu; along mu, from mu to
// the next mu `to` at m.
template <class Step>
void for_each_step_along(const ByMu& by_mu, bool along_m, Step&& step) {
  if (along_m) {
    for (const auto& [mu, line] : by_mu) {
      for (auto it = line.begin(); it != line.end() && std::next(it) != line.end(); ++it) {
        step(it->first, mu, static_cast<double>(std::next(it)->first), it->second, std::next(it)->second);
      }
    }
  } else {
    for (const auto& [m, line] : by_m_of(by_mu)) {
      for (auto it = line.begin(); it != line.end() && std::next(it) != line.end(); ++it) {
        step(m, it->first, std::next(it)->first, it->second, std::next(it)->second);
      }
    }
  }
}

// The trace of a run, ended by its last value at the run's end (so a line spans the whole run).
std::vector<TracePoint> full_trace(const harness::RunLog& log, const harness::RunRow& row);

// A run whose trace is measured against its case's best known Q1 (time to target, the traces'
// figures): a finished run of measure q1 whose case has a positive best known Q1.
bool has_target(const harness::RunRow& row);

// Whether the log's 3D runs have several cone-edge values (then series labels name them).
bool several_cone_edges(const harness::RunLog& log);

}  // namespace holdfast::report
