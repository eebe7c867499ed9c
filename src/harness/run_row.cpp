#include "harness/run_row.h"

#include "harness/number_list.h"
#include "harness/run_columns.h"
#include "harness/sweep_spec.h"

#include <holdfast/contact.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace holdfast::harness {

std::string settings_text(const std::vector<std::pair<std::string, std::string>>& settings) {
  std::string text;
  for (const auto& [name, value] : settings) text += (text.empty() ? "" : " ") + name + "=" + value;
  return text;
}

std::vector<std::pair<std::string, std::string>> settings_from_text(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> settings;
  for (const auto& item : split_fields(text)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("'" + item + "' is not name=value");
    settings.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return settings;
}

std::string ids_text(const std::vector<int>& ids) {
  std::string text;
  for (const int id : ids) text += (text.empty() ? "" : " ") + std::to_string(id);
  return text;
}

std::vector<int> ids_from_text(const std::string& text) {
  std::vector<int> ids;
  for (const auto& item : split_fields(text, /*commas_separate=*/true)) {
    int id = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), id);
    if (error != std::errc() || end != item.data() + item.size() || id < 0) {
      throw std::invalid_argument("'" + item + "' is not an element id");
    }
    ids.push_back(id);
  }
  return ids;
}

std::vector<std::string> run_columns(const std::vector<RunRow>& rows) { return column_names(run_table(), rows); }

std::vector<std::string> csv_fields(const RunRow& row, const std::vector<std::string>& header) {
  return csv_fields(row, run_table(), header);
}

std::vector<std::string> csv_fields(const RunRow& row) { return csv_fields(row, run_table()); }

RunRow row_from_csv(const std::vector<std::string>& header, const std::vector<std::string>& fields) {
  return row_from_csv(header, fields, run_table());
}

nlohmann::ordered_json row_json(const RunRow& row) { return row_json(row, run_table()); }

RunRow row_from_json(const nlohmann::ordered_json& json) { return row_from_json(json, run_table()); }

bool same_apart_from_timings(const RunRow& a, const RunRow& b, std::string* difference) {
  return same_apart_from_timings(a, b, run_table(), difference);
}

nlohmann::json trace_line_json(const std::string& run_id, const std::vector<TracePoint>& trace) {
  return {{"run_id", run_id}, {"trace", trace_json(trace)}};
}

std::vector<TracePoint> trace_from_json(const nlohmann::json& json) {
  std::vector<TracePoint> trace;
  for (const auto& point : json.at("trace")) {
    trace.push_back({point.at("seconds").get<double>(), point.at("evaluations").get<long long>(),
                     point.at("force_closure").get<bool>(), point.at("value").get<double>()});
  }
  return trace;
}

std::string case_key(const RunRow& row) {
  nlohmann::json key = nlohmann::json::array(
      {row.model, row.refine, row.candidates, row.points, row.mu, row.cone_edges, to_string(row.cone_norm)});
  if (!row.other_case_settings.empty()) key.push_back(row.other_case_settings);
  return json_text(key);
}

CaseSettings RunRow::case_settings() const {
  CaseSettings settings;
  settings.cone_norm = cone_norm;
  settings.measure = measure;
  settings.rank_nonclosure = rank_nonclosure;
  settings.kernel = kernel;
  settings = case_from_texts(ParamMap(other_case_settings.begin(), other_case_settings.end()), settings);
  settings.points = points;
  settings.mu = mu;
  settings.cone_edges = cone_edges;
  if (!candidates.empty()) {
    std::vector<int> ids;
    for (const long long id : parse_integer_list(candidates)) ids.push_back(static_cast<int>(id));
    settings.candidates = ids;
  }
  return settings;
}

ForceNorm RunRow::force_norm() const {
  // The declaration's name for the norm, found as the one setting whose value changes with it,
  // so that the name is written in the declaration alone.
  static const std::string name = [] {
    CaseSettings linf;
    linf.force_norm = ForceNorm::linf;
    const SettingValues base = CaseSettings{}.values(/*search=*/true), changed = linf.values(/*search=*/true);
    for (std::size_t i = 0; i < base.size() && i < changed.size(); ++i) {
      if (base[i] != changed[i]) return base[i].name;
    }
    return std::string();
  }();
  for (const auto& [setting, value] : other_case_settings) {
    if (setting == name) return force_norm_names().from_string(value);
  }
  return CaseSettings{}.force_norm;
}

void RunRow::set_case(const CaseSettings& settings) {
  points = settings.points;
  mu = settings.mu;
  cone_edges = settings.cone_edges;
  cone_norm = settings.cone_norm;
  measure = settings.measure;
  rank_nonclosure = settings.rank_nonclosure;
  kernel = settings.kernel;
  other_case_settings = case_settings_without_column(settings);
}

void recompute_derived(std::vector<RunRow>& rows) {
  struct Best {
    const RunRow* optimum = nullptr;
    const RunRow* found = nullptr;
  };
  // Larger Q1 wins; among equals the earlier run.
  const auto better = [](const RunRow& row, const RunRow* best) {
    return !best || row.quality.q1 > best->quality.q1 ||
           (row.quality.q1 == best->quality.q1 && row.run_index < best->run_index);
  };
  std::map<std::string, Best> cases;
  for (const auto& row : rows) {
    if (row.failed()) continue;
    Best& best = cases[case_key(row)];
    if (better(row, best.found)) best.found = &row;
    if (row.status == "proved-optimal" && row.measure == Measure::q1 && better(row, best.optimum)) best.optimum = &row;
  }
  // Read every best before writing any row (the pointers point into `rows`).
  std::vector<std::pair<double, std::pair<std::string, std::string>>> derived;
  for (const auto& row : rows) {
    const auto it = cases.find(case_key(row));
    if (it == cases.end()) {
      derived.push_back({std::nan(""), {"", ""}});
      continue;
    }
    const RunRow* source = it->second.optimum ? it->second.optimum : it->second.found;
    derived.push_back({source->quality.q1, {it->second.optimum ? "optimum" : "best-found", source->run_id}});
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    RunRow& row = rows[i];
    const double best = derived[i].first;
    row.best_known_q1 = std::isnan(best) ? std::nullopt : std::optional<double>(best);
    row.best_known_source = derived[i].second.first;
    row.best_known_run = derived[i].second.second;
    row.gap = !row.failed() && row.best_known_q1 && best > 0 ? std::optional<double>(1.0 - row.quality.q1 / best)
                                                               : std::nullopt;
  }
}

}  // namespace holdfast::harness
