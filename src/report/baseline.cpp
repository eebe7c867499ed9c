// Against a baseline run log: each case's best Q1 in both logs, side by side, and their tallies.
#include "report/run_report.h"

#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace holdfast::report {
namespace {

// Each model of the log's sweep (experiment.json) by its identity, with the hash of its file;
// empty for a log from before the hash was recorded.
std::map<std::string, std::string> model_hashes(const harness::RunLog& log) {
  std::map<std::string, std::string> hashes;
  const auto& e = log.experiment;
  if (!e.is_object() || !e.contains("sweep") || !e["sweep"].is_object() || !e["sweep"].contains("models")) return hashes;
  for (const auto& model : e["sweep"]["models"]) {
    if (model.is_object() && model.contains("name") && model.contains("hash") && model["hash"].is_string() &&
        !model["hash"].get<std::string>().empty()) {
      hashes[model["name"].get<std::string>()] = model["hash"].get<std::string>();
    }
  }
  return hashes;
}

}  // namespace

void align_models(const harness::RunLog& log, harness::RunLog& baseline) {
  std::set<std::string> names;
  for (const auto& row : log.rows) names.insert(row.model);
  std::map<std::string, std::vector<std::string>> by_hash;  // hash -> this log's models with it
  for (const auto& [name, hash] : model_hashes(log)) {
    if (names.count(name)) by_hash[hash].push_back(name);
  }
  std::set<std::string> baseline_names;
  for (const auto& row : baseline.rows) baseline_names.insert(row.model);
  std::map<std::string, std::string> renamed;  // the baseline's identity -> this log's
  for (const auto& [name, hash] : model_hashes(baseline)) {
    const auto it = by_hash.find(hash);
    if (names.count(name) || it == by_hash.end() || it->second.size() != 1) continue;
    // Never onto a name the baseline gives another file.
    if (!baseline_names.count(it->second.front())) renamed[name] = it->second.front();
  }
  for (auto& row : baseline.rows) {
    const auto it = renamed.find(row.model);
    if (it != renamed.end()) row.model = it->second;
  }
}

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
