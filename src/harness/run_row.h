// One row of a run log: what a run was (the case, the solver and its settings, the seed, the
// limits) and what it gave (status, qualities, the chosen elements, costs), plus the columns
// derived from the whole sweep (best known Q1 of the case, its source, the gap). The same row is
// a line of runs.csv and a line of runs.jsonl; reports/README.md documents every column.
#pragma once

#include <holdfast/case_settings.h>
#include <holdfast/quality.h>
#include <holdfast/result.h>
#include <holdfast/termination.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holdfast::harness {

// A start of a multi-start solver (swap runs closest, furthest and random), in runs.jsonl only.
struct StartRow {
  std::string start;
  int start_element = -1;
  std::string status;
  Quality quality;
  std::vector<int> elements;
  long long evaluations = 0;
  long long visits = 0;
  double seconds = 0.0;
};

struct RunRow {
  std::string run_id;
  long long run_index = -1;  // position in the plan of the whole (unsharded) sweep
  // The case.
  std::string model;
  int refine = 0;
  std::string candidates;  // as given ("0-1247:20"); empty = every element
  int element_count = 0;
  int dimension = 0;
  int points = 0;
  double mu = 0.0;
  int cone_edges = CaseSettings{}.cone_edges;
  ConeNorm cone_norm = CaseSettings{}.cone_norm;
  Measure measure = CaseSettings{}.measure;
  NonClosureRanking rank_nonclosure = CaseSettings{}.rank_nonclosure;
  Kernel kernel = CaseSettings{}.kernel;
  // The case settings without a column of their own that differ from their defaults
  // (case_settings_without_column): written in the settings column, ahead of the solver's.
  std::vector<std::pair<std::string, std::string>> other_case_settings;
  // The run.
  std::string label, solver;
  // In effect: declared name and value as typed, in declaration order. runs.jsonl writes them as
  // an object of texts, so that CSV and JSONL read back the same.
  std::vector<std::pair<std::string, std::string>> settings;
  Termination limits;
  std::uint64_t seed = 1;
  int threads = 1;
  bool warm_start = false;
  std::string warm_from;  // run id whose best set the initial set came from
  std::vector<int> init;  // the initial set handed to the solver
  // The outcome. For status "error", `error` says why and the outcome fields are empty.
  std::string start;
  int start_element = -1;
  std::string status;
  std::string error;
  Quality quality;
  std::vector<int> elements;
  long long evaluations = 0, pruned = 0, bound_evaluations = 0, visits = 0;
  double seconds = 0.0;
  std::vector<StartRow> starts;
  // Derived from every row of the sweep (recompute_derived); empty until then.
  std::optional<double> best_known_q1;
  std::string best_known_source;  // "optimum" or "best-found"
  std::string best_known_run;
  std::optional<double> gap;  // 1 - q1 / best_known_q1

  bool failed() const { return status == "error"; }
  // The case of the run (its candidates' ids read from `candidates`); throws
  // std::invalid_argument for a value the declaration refuses.
  CaseSettings case_settings() const;
  // Sets the case's columns from `settings`.
  void set_case(const CaseSettings& settings);
  // The force norm of the case, which has no column: from other_case_settings (l1 when absent),
  // without reading the rest of the case (a task file need not be where the sweep read it).
  ForceNorm force_norm() const;
};

// The columns of runs.csv, in order; runs.jsonl has the same keys (and `starts`). The names of
// run_table() (run_columns.h), over which the functions below loop; a log has task_factor only
// when one of its rows has a task.
const std::vector<std::string>& run_columns();

// The header of a runs.csv of `rows`: run_columns() but a column of some logs no row holds
// (task_factor without a task).
std::vector<std::string> run_columns(const std::vector<RunRow>& rows);
// The fields of `row` under `header` (run_columns of its log), or of a log of `row` alone.
std::vector<std::string> csv_fields(const RunRow& row, const std::vector<std::string>& header);
std::vector<std::string> csv_fields(const RunRow& row);
// Keys in the order of run_columns(), then `starts`.
nlohmann::ordered_json row_json(const RunRow& row);
// Throws std::invalid_argument naming the column that is missing or malformed.
RunRow row_from_csv(const std::vector<std::string>& header, const std::vector<std::string>& fields);
// Settings keep the order of the line (nlohmann::json would sort them).
RunRow row_from_json(const nlohmann::ordered_json& json);

// "sampling=deterministic starts=closest,furthest,random" and back (values hold no spaces).
std::string settings_text(const std::vector<std::pair<std::string, std::string>>& settings);
std::vector<std::pair<std::string, std::string>> settings_from_text(const std::string& text);

// "18 78 89" and back.
std::string ids_text(const std::vector<int>& ids);
std::vector<int> ids_from_text(const std::string& text);

// The same run with the same outcome, apart from timings (seconds, the seconds of the starts):
// every other column, the derived ones too, must not depend on the job count, the shards or a
// resume. `difference`, when given, receives the first column that differs, or "starts",
// "starts[i]".
bool same_apart_from_timings(const RunRow& a, const RunRow& b, std::string* difference = nullptr);

// A run's improvements, for traces.jsonl: {"run_id", "trace": [{seconds, evaluations, force_closure, value}]}.
nlohmann::json trace_line_json(const std::string& run_id, const std::vector<TracePoint>& trace);
std::vector<TracePoint> trace_from_json(const nlohmann::json& json);

// The case a row belongs to, for the best known Q1: model, refine, candidates, m, mu, cone edges
// and cone normalisation (not the kernel, the measure, the solver, the seed or the limits).
std::string case_key(const RunRow& row);

// Fills best_known_q1, best_known_source, best_known_run and gap of every row from all of them:
// the best known Q1 of a case is the largest Q1 of a run that proved its set optimal (status
// proved-optimal, measure q1) when there is one ("optimum"), else the largest Q1 of any run of
// the case ("best-found"); ties go to the earliest run. The gap is empty for a failed run and
// when the best known Q1 is 0 (no run found a force-closure set).
void recompute_derived(std::vector<RunRow>& rows);

}  // namespace holdfast::harness
