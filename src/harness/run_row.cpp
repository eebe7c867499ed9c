#include "harness/run_row.h"

#include "harness/sweep_spec.h"

#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

namespace holdfast::harness {
namespace {

std::string flag_text(bool value) { return value ? "true" : "false"; }

std::string optional_number(const std::optional<double>& value) { return value ? format_number(*value) : ""; }

// The column `name` of a CSV record, by the header.
class CsvFields {
 public:
  CsvFields(const std::vector<std::string>& header, const std::vector<std::string>& fields) : fields_(fields) {
    for (std::size_t i = 0; i < header.size(); ++i) index_[header[i]] = i;
  }
  bool has(const std::string& name) const { return index_.count(name) && index_.at(name) < fields_.size(); }
  const std::string& text(const std::string& name) const {
    if (!has(name)) throw std::invalid_argument("no column '" + name + "'");
    return fields_[index_.at(name)];
  }
  std::string text_or(const std::string& name, const std::string& fallback) const {
    return has(name) ? text(name) : fallback;
  }
  long long integer(const std::string& name) const {
    const std::string& value = text(name);
    long long number = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
    if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
      throw std::invalid_argument("column " + name + ": '" + value + "' is not a whole number");
    }
    return number;
  }
  long long integer_or(const std::string& name, long long fallback) const {
    return has(name) && !text(name).empty() ? integer(name) : fallback;
  }
  std::uint64_t unsigned_integer(const std::string& name) const {
    const std::string& value = text(name);
    std::uint64_t number = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
    if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
      throw std::invalid_argument("column " + name + ": '" + value + "' is not a whole number >= 0");
    }
    return number;
  }
  double number(const std::string& name) const {
    const std::string& value = text(name);
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size()) {
      throw std::invalid_argument("column " + name + ": '" + value + "' is not a number");
    }
    return number;
  }
  std::optional<double> optional_number(const std::string& name) const {
    if (!has(name) || text(name).empty()) return std::nullopt;
    return number(name);
  }
  bool flag(const std::string& name) const {
    const std::string& value = text(name);
    if (value == "true") return true;
    if (value == "false") return false;
    throw std::invalid_argument("column " + name + ": '" + value + "' is not true or false");
  }

 private:
  const std::vector<std::string>& fields_;
  std::map<std::string, std::size_t> index_;
};

nlohmann::json optional_json(const std::optional<double>& value) { return value ? nlohmann::json(*value) : nlohmann::json(); }
nlohmann::json text_or_null(const std::string& text) { return text.empty() ? nlohmann::json() : nlohmann::json(text); }
std::string text_from(const nlohmann::ordered_json& json) { return json.is_null() ? "" : json.get<std::string>(); }
std::optional<double> number_from(const nlohmann::ordered_json& json) {
  return json.is_null() ? std::nullopt : std::optional<double>(json.get<double>());
}

Termination limits_from_json(const nlohmann::ordered_json& json) {
  Termination limits;
  const NameTable<Limit>& names = limit_names();
  const auto key = [&](Limit limit) { return json_key(names.to_string(limit)); };
  const auto read = [&](Limit limit) -> const nlohmann::ordered_json& { return json.at(key(limit)); };
  if (!read(Limit::target).is_null()) limits.target_quality = read(Limit::target).get<double>();
  if (!read(Limit::max_visits).is_null()) limits.max_visits = read(Limit::max_visits).get<long long>();
  if (!read(Limit::max_stall).is_null()) limits.max_stall = read(Limit::max_stall).get<long long>();
  if (!read(Limit::max_evaluations).is_null()) limits.max_evaluations = read(Limit::max_evaluations).get<long long>();
  if (!read(Limit::time_limit).is_null()) limits.time_limit = read(Limit::time_limit).get<double>();
  return limits;
}

bool same_quality(const Quality& a, const Quality& b) {
  return a.q1 == b.q1 && a.q2 == b.q2 && a.q3 == b.q3 && a.signed_q1 == b.signed_q1 && a.force_closure == b.force_closure;
}

nlohmann::ordered_json start_json(const StartRow& start) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  json["start"] = start.start;
  json["start_element"] = start.start_element >= 0 ? nlohmann::json(start.start_element) : nlohmann::json();
  json["status"] = start.status;
  json["q1"] = start.quality.q1;
  json["q2"] = start.quality.q2;
  json["q3"] = start.quality.q3;
  json["signed_q1"] = start.quality.signed_q1;
  json["force_closure"] = start.quality.force_closure;
  json["elements"] = start.elements;
  json["evaluations"] = start.evaluations;
  json["visits"] = start.visits;
  json["seconds"] = start.seconds;
  return json;
}

StartRow start_from_json(const nlohmann::ordered_json& json) {
  StartRow start;
  start.start = json.at("start").get<std::string>();
  start.start_element = json.at("start_element").is_null() ? -1 : json.at("start_element").get<int>();
  start.status = json.at("status").get<std::string>();
  start.quality.q1 = json.at("q1").get<double>();
  start.quality.q2 = json.at("q2").get<double>();
  start.quality.q3 = json.at("q3").get<double>();
  start.quality.signed_q1 = json.at("signed_q1").get<double>();
  start.quality.force_closure = json.at("force_closure").get<bool>();
  start.elements = json.at("elements").get<std::vector<int>>();
  start.evaluations = json.at("evaluations").get<long long>();
  start.visits = json.at("visits").get<long long>();
  start.seconds = json.at("seconds").get<double>();
  return start;
}

template <typename T>
bool differs(const char* name, const T& a, const T& b, std::string* difference) {
  if (a == b) return false;
  if (difference) *difference = name;
  return true;
}

}  // namespace

const std::vector<std::string>& run_columns() {
  static const std::vector<std::string> columns = {
      "run_id",          "run_index",     "model",         "refine",        "candidates",       "element_count",
      "dimension",       "points",        "mu",            "cone_edges",    "cone_norm",        "measure",
      "rank_nonclosure", "kernel",        "label",         "solver",        "settings",         "limits",
      "seed",            "threads",       "warm_start",    "warm_from",     "init",             "start",
      "start_element",   "status",        "error",         "q1",            "q2",               "q3",
      "signed_q1",       "force_closure", "elements",      "evaluations",   "pruned",           "bound_evaluations",
      "visits",          "seconds",       "best_known_q1", "best_known_source", "best_known_run", "gap"};
  return columns;
}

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

std::vector<std::string> csv_fields(const RunRow& row) {
  const bool ran = !row.failed();
  const auto outcome = [ran](const std::string& text) { return ran ? text : std::string(); };
  return {row.run_id,
          std::to_string(row.run_index),
          row.model,
          std::to_string(row.refine),
          row.candidates,
          std::to_string(row.element_count),
          std::to_string(row.dimension),
          std::to_string(row.points),
          format_number(row.mu),
          std::to_string(row.cone_edges),
          row.cone_norm,
          row.measure,
          row.rank_nonclosure,
          row.kernel,
          row.label,
          row.solver,
          settings_text(row.settings),
          limits_text(row.limits),
          std::to_string(row.seed),
          std::to_string(row.threads),
          flag_text(row.warm_start),
          row.warm_from,
          ids_text(row.init),
          outcome(row.start),
          outcome(row.start_element >= 0 ? std::to_string(row.start_element) : ""),
          row.status,
          row.error,
          outcome(format_number(row.quality.q1)),
          outcome(format_number(row.quality.q2)),
          outcome(format_number(row.quality.q3)),
          outcome(format_number(row.quality.signed_q1)),
          outcome(flag_text(row.quality.force_closure)),
          outcome(ids_text(row.elements)),
          outcome(std::to_string(row.evaluations)),
          outcome(std::to_string(row.pruned)),
          outcome(std::to_string(row.bound_evaluations)),
          outcome(std::to_string(row.visits)),
          outcome(format_number(row.seconds)),
          optional_number(row.best_known_q1),
          row.best_known_source,
          row.best_known_run,
          optional_number(row.gap)};
}

RunRow row_from_csv(const std::vector<std::string>& header, const std::vector<std::string>& fields) {
  const CsvFields csv(header, fields);
  RunRow row;
  row.run_id = csv.text_or("run_id", "");
  row.run_index = csv.integer_or("run_index", -1);
  row.model = csv.text("model");
  row.refine = static_cast<int>(csv.integer_or("refine", 0));
  row.candidates = csv.text_or("candidates", "");
  row.element_count = static_cast<int>(csv.integer_or("element_count", 0));
  row.dimension = static_cast<int>(csv.integer_or("dimension", 0));
  row.points = static_cast<int>(csv.integer("points"));
  row.mu = csv.number("mu");
  row.cone_edges = static_cast<int>(csv.integer("cone_edges"));
  row.cone_norm = csv.text_or("cone_norm", "unit-normal");
  row.measure = csv.text_or("measure", "q1");
  row.rank_nonclosure = csv.text_or("rank_nonclosure", "signed-q1");
  row.kernel = csv.text_or("kernel", "fast");
  row.solver = csv.text("solver");
  row.label = csv.text_or("label", row.solver);
  row.settings = settings_from_text(csv.text_or("settings", ""));
  row.limits = limits_from_text(csv.text_or("limits", ""), Origin{"", 0, "column limits"});
  row.seed = csv.unsigned_integer("seed");
  row.threads = static_cast<int>(csv.integer_or("threads", 1));
  row.warm_start = csv.has("warm_start") && csv.flag("warm_start");
  row.warm_from = csv.text_or("warm_from", "");
  row.init = ids_from_text(csv.text_or("init", ""));
  row.status = csv.text("status");
  row.error = csv.text_or("error", "");
  if (!row.failed()) {
    row.start = csv.text_or("start", "");
    row.start_element = static_cast<int>(csv.integer_or("start_element", -1));
    row.quality.q1 = csv.number("q1");
    row.quality.q2 = csv.number("q2");
    row.quality.q3 = csv.optional_number("q3").value_or(0.0);
    row.quality.signed_q1 = csv.optional_number("signed_q1").value_or(row.quality.q1);
    row.quality.force_closure = csv.has("force_closure") ? csv.flag("force_closure") : row.quality.q1 > 0;
    row.elements = ids_from_text(csv.text("elements"));
    row.evaluations = csv.integer_or("evaluations", 0);
    row.pruned = csv.integer_or("pruned", 0);
    row.bound_evaluations = csv.integer_or("bound_evaluations", 0);
    row.visits = csv.integer_or("visits", 0);
    row.seconds = csv.optional_number("seconds").value_or(0.0);
  }
  row.best_known_q1 = csv.optional_number("best_known_q1");
  row.best_known_source = csv.text_or("best_known_source", "");
  row.best_known_run = csv.text_or("best_known_run", "");
  row.gap = csv.optional_number("gap");
  return row;
}

nlohmann::ordered_json row_json(const RunRow& row) {
  using Json = nlohmann::ordered_json;
  Json settings = Json::object();
  for (const auto& [name, value] : row.settings) settings[name] = value;
  const bool ran = !row.failed();
  const auto outcome = [ran](Json value) { return ran ? value : Json(); };
  Json starts = Json::array();
  for (const auto& start : row.starts) starts.push_back(start_json(start));
  Json json = Json::object();
  json["run_id"] = row.run_id;
  json["run_index"] = row.run_index;
  json["model"] = row.model;
  json["refine"] = row.refine;
  json["candidates"] = Json(text_or_null(row.candidates));
  json["element_count"] = row.element_count;
  json["dimension"] = row.dimension;
  json["points"] = row.points;
  json["mu"] = row.mu;
  json["cone_edges"] = row.cone_edges;
  json["cone_norm"] = row.cone_norm;
  json["measure"] = row.measure;
  json["rank_nonclosure"] = row.rank_nonclosure;
  json["kernel"] = row.kernel;
  json["label"] = row.label;
  json["solver"] = row.solver;
  json["settings"] = settings;
  json["limits"] = Json(limits_json(row.limits));
  json["seed"] = row.seed;
  json["threads"] = row.threads;
  json["warm_start"] = row.warm_start;
  json["warm_from"] = Json(text_or_null(row.warm_from));
  json["init"] = row.init;
  json["start"] = outcome(row.start);
  json["start_element"] = outcome(row.start_element >= 0 ? Json(row.start_element) : Json());
  json["status"] = row.status;
  json["error"] = Json(text_or_null(row.error));
  json["q1"] = outcome(row.quality.q1);
  json["q2"] = outcome(row.quality.q2);
  json["q3"] = outcome(row.quality.q3);
  json["signed_q1"] = outcome(row.quality.signed_q1);
  json["force_closure"] = outcome(row.quality.force_closure);
  json["elements"] = outcome(row.elements);
  json["evaluations"] = outcome(row.evaluations);
  json["pruned"] = outcome(row.pruned);
  json["bound_evaluations"] = outcome(row.bound_evaluations);
  json["visits"] = outcome(row.visits);
  json["seconds"] = outcome(row.seconds);
  json["best_known_q1"] = Json(optional_json(row.best_known_q1));
  json["best_known_source"] = Json(text_or_null(row.best_known_source));
  json["best_known_run"] = Json(text_or_null(row.best_known_run));
  json["gap"] = Json(optional_json(row.gap));
  json["starts"] = starts;
  return json;
}

RunRow row_from_json(const nlohmann::ordered_json& json) {
  RunRow row;
  row.run_id = json.at("run_id").get<std::string>();
  row.run_index = json.at("run_index").get<long long>();
  row.model = json.at("model").get<std::string>();
  row.refine = json.at("refine").get<int>();
  row.candidates = text_from(json.at("candidates"));
  row.element_count = json.at("element_count").get<int>();
  row.dimension = json.at("dimension").get<int>();
  row.points = json.at("points").get<int>();
  row.mu = json.at("mu").get<double>();
  row.cone_edges = json.at("cone_edges").get<int>();
  row.cone_norm = json.at("cone_norm").get<std::string>();
  row.measure = json.at("measure").get<std::string>();
  row.rank_nonclosure = json.at("rank_nonclosure").get<std::string>();
  row.kernel = json.at("kernel").get<std::string>();
  row.label = json.at("label").get<std::string>();
  row.solver = json.at("solver").get<std::string>();
  for (const auto& [name, value] : json.at("settings").items()) row.settings.emplace_back(name, value.get<std::string>());
  row.limits = limits_from_json(json.at("limits"));
  row.seed = json.at("seed").get<std::uint64_t>();
  row.threads = json.at("threads").get<int>();
  row.warm_start = json.at("warm_start").get<bool>();
  row.warm_from = text_from(json.at("warm_from"));
  row.init = json.at("init").get<std::vector<int>>();
  row.status = json.at("status").get<std::string>();
  row.error = text_from(json.at("error"));
  if (!row.failed()) {
    row.start = json.at("start").get<std::string>();
    row.start_element = json.at("start_element").is_null() ? -1 : json.at("start_element").get<int>();
    row.quality.q1 = json.at("q1").get<double>();
    row.quality.q2 = json.at("q2").get<double>();
    row.quality.q3 = json.at("q3").get<double>();
    row.quality.signed_q1 = json.at("signed_q1").get<double>();
    row.quality.force_closure = json.at("force_closure").get<bool>();
    row.elements = json.at("elements").get<std::vector<int>>();
    row.evaluations = json.at("evaluations").get<long long>();
    row.pruned = json.at("pruned").get<long long>();
    row.bound_evaluations = json.at("bound_evaluations").get<long long>();
    row.visits = json.at("visits").get<long long>();
    row.seconds = json.at("seconds").get<double>();
  }
  row.best_known_q1 = number_from(json.at("best_known_q1"));
  row.best_known_source = text_from(json.at("best_known_source"));
  row.best_known_run = text_from(json.at("best_known_run"));
  row.gap = number_from(json.at("gap"));
  for (const auto& start : json.at("starts")) row.starts.push_back(start_from_json(start));
  return row;
}

bool same_apart_from_timings(const RunRow& a, const RunRow& b, std::string* difference) {
  if (differs("run_id", a.run_id, b.run_id, difference) || differs("run_index", a.run_index, b.run_index, difference) ||
      differs("model", a.model, b.model, difference) || differs("refine", a.refine, b.refine, difference) ||
      differs("candidates", a.candidates, b.candidates, difference) ||
      differs("element_count", a.element_count, b.element_count, difference) ||
      differs("dimension", a.dimension, b.dimension, difference) || differs("points", a.points, b.points, difference) ||
      differs("mu", a.mu, b.mu, difference) || differs("cone_edges", a.cone_edges, b.cone_edges, difference) ||
      differs("cone_norm", a.cone_norm, b.cone_norm, difference) || differs("measure", a.measure, b.measure, difference) ||
      differs("rank_nonclosure", a.rank_nonclosure, b.rank_nonclosure, difference) ||
      differs("kernel", a.kernel, b.kernel, difference) || differs("label", a.label, b.label, difference) ||
      differs("solver", a.solver, b.solver, difference) || differs("settings", a.settings, b.settings, difference) ||
      differs("limits", limits_text(a.limits), limits_text(b.limits), difference) ||
      differs("seed", a.seed, b.seed, difference) || differs("threads", a.threads, b.threads, difference) ||
      differs("warm_start", a.warm_start, b.warm_start, difference) ||
      differs("warm_from", a.warm_from, b.warm_from, difference) || differs("init", a.init, b.init, difference) ||
      differs("start", a.start, b.start, difference) ||
      differs("start_element", a.start_element, b.start_element, difference) ||
      differs("status", a.status, b.status, difference) || differs("error", a.error, b.error, difference) ||
      differs("elements", a.elements, b.elements, difference) ||
      differs("evaluations", a.evaluations, b.evaluations, difference) ||
      differs("pruned", a.pruned, b.pruned, difference) ||
      differs("bound_evaluations", a.bound_evaluations, b.bound_evaluations, difference) ||
      differs("visits", a.visits, b.visits, difference) ||
      differs("best_known_q1", a.best_known_q1, b.best_known_q1, difference) ||
      differs("best_known_source", a.best_known_source, b.best_known_source, difference) ||
      differs("best_known_run", a.best_known_run, b.best_known_run, difference) ||
      differs("gap", a.gap, b.gap, difference) || differs("starts", a.starts.size(), b.starts.size(), difference)) {
    return false;
  }
  if (!same_quality(a.quality, b.quality)) {
    if (difference) *difference = "quality";
    return false;
  }
  for (std::size_t i = 0; i < a.starts.size(); ++i) {
    const StartRow &x = a.starts[i], &y = b.starts[i];
    if (x.start != y.start || x.start_element != y.start_element || x.status != y.status ||
        !same_quality(x.quality, y.quality) || x.elements != y.elements || x.evaluations != y.evaluations ||
        x.visits != y.visits) {
      if (difference) *difference = "starts[" + std::to_string(i) + "]";
      return false;
    }
  }
  return true;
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
  return json_text(
      nlohmann::json::array({row.model, row.refine, row.candidates, row.points, row.mu, row.cone_edges, row.cone_norm}));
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
    if (row.status == "proved-optimal" && row.measure == "q1" && better(row, best.optimum)) best.optimum = &row;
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
