// Against a baseline run log: each case's best Q1 in both logs, side by side, and their tallies.
#include "report/run_report.h"

#include <cmath>
#include <map>
#include <tuple>

namespace holdfast::report {

std::optional<double> BaselineRow::relative_difference() const {
  if (!q1 || !baseline_q1 || *baseline_q1 == 0) return std::nullopt;
  return (*q1 - *baseline_q1) / *baseline_q1;
}

void BaselineTally::add(const BaselineRow& row) {
  if (!row.q1 || !row.baseline_q1) {
    only_here += row.q1.has_value();
    only_baseline += row.baseline_q1.has_value();
    return;
  }
  ++both;
  seconds += row.seconds;
  baseline_seconds += row.baseline_seconds;
  evaluations += row.evaluations;
  baseline_evaluations += row.baseline_evaluations;
  const double d = row.relative_difference().value_or(0.0);
  sum += d;
  lower += d < -kDropTolerance;
  higher += d > kDropTolerance;
  equal += std::abs(d) <= kDropTolerance;
  if (d < -kDropTolerance && (!drop || d < drop->relative_difference().value_or(0.0))) drop = &row;
  if (d > kDropTolerance && (!rise || d > rise->relative_difference().value_or(0.0))) rise = &row;
}

std::vector<BaselineRow> compare_cases(const std::vector<CaseRow>& cases, const std::vector<CaseRow>& baseline) {
  std::map<std::tuple<SeriesKey, int, double>, BaselineRow> rows;
  auto row_of = [&rows](const CaseRow& c) -> BaselineRow& {
    auto [it, fresh] = rows.try_emplace({c.series, c.points, c.mu});
    if (fresh) {
      it->second.series = c.series;
      it->second.model_label = c.label;
      it->second.dimension = c.dimension;
      it->second.points = c.points;
      it->second.mu = c.mu;
    }
    return it->second;
  };
  for (const auto& c : cases) {
    BaselineRow& r = row_of(c);
    r.q1 = c.q1;
    r.runs = c.runs;
    r.evaluations = c.evaluations;
    r.seconds = c.seconds;
  }
  for (const auto& c : baseline) {
    BaselineRow& r = row_of(c);
    r.baseline_q1 = c.q1;
    r.baseline_runs = c.runs;
    r.baseline_evaluations = c.evaluations;
    r.baseline_seconds = c.seconds;
  }
  std::vector<BaselineRow> out;
  for (auto& [key, row] : rows) out.push_back(std::move(row));
  return out;
}

}  // namespace holdfast::report
