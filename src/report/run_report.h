// `holdfast report RUN_DIR -o OUT`: tables, figures and a Markdown summary from a run log of the
// harness (holdfast sweep). Every number in the report is computed here from the run log; the
// figures are drawn by gnuplot from data files written beside them (figures/*.dat, *.gp), so that
// the pictures can be redrawn, restyled or checked without holdfast.
//
// The tables (CSV, one header line; reports/README.md documents each column):
//   cases.csv          one row per case (model, m, mu): the best Q1 of any run of the case
//   table.csv          one row per case and solver label: Q1 over the seeds, evaluations, seconds
//   monotonicity.csv   every drop of a label's best Q1 as m or mu grows
//   gaps.csv           per label: the distribution of the gap to the best known Q1
//   time_to_target.csv per case and label: seconds and evaluations to come within 1 % and 5 %
//   findings.csv       the paper's findings, each tested against cases.csv
//   baseline.csv       with a baseline run log: each case's best Q1 in both logs, side by side
//
// The code, one concept a file: tables.cpp (analyse), findings.cpp (the paper's findings, a
// criterion table), baseline.cpp, csv_tables.cpp, figures.cpp and trace_figures.cpp (the
// gnuplot scripts and data), summary.cpp (summary.md), gnuplot.cpp (running it) and
// run_report.cpp (write_report); grouping.h, statistics.h and format.h hold what they share.
#pragma once

#include "report/statistics.h"

#include <harness/run_log.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace holdfast::report {

// --- The tables -------------------------------------------------------------------------------

// The series a model gives: its file, refinement and candidates, and the contact settings that
// are not m or mu (cone edges, normalisation, force norm). A figure or a finding is about one
// series.
struct SeriesKey {
  std::string model;
  int refine = 0;
  std::string candidates;
  int cone_edges = 8;
  std::string cone_norm;
  std::string force_norm;  // "l1" or "linf"; empty in a key that stands for both (norm_figures)
  bool operator<(const SeriesKey& other) const;
  bool operator==(const SeriesKey& other) const;
};

// How a log's series are labelled: a model by its file name, unless another model of the log has
// one that makes the same figure name (two `textured.obj` of a YCB-style dataset): then by its
// identity, the `model` column (the path relative to the sweep's root).
struct SeriesNames {
  bool cone_edges = false;                  // several_cone_edges(log)
  bool force_norm = false;                  // the log has linf rows: labels name the force norm
  bool cone_norm = false;                   // the log has rows of both cone norms: labels name it
  std::set<std::string> shared_file_names;  // file names that two models of the log have
  std::map<std::string, std::string> model_suffix;  // " #2" for the second model whose name slugs alike
};
SeriesNames series_names(const harness::RunLog& log);

// "pawn-1248.off", "lshape.xy refined 2 times", "... candidates 0-99:2", "..., 4 cone edges"
// (the cone edges only for a 3D model whose log has several cone-edge values), "a/part.xy",
// "square.xy, force norm linf" (the norm only when the log has linf rows and the key names one),
// "..., cone norm unit-edge" (only when the log has rows of more than one cone norm).
std::string series_label(const SeriesKey& key, int dimension, const SeriesNames& names);

// Q(model, m, mu): the largest Q1 of any finished run of the case, whatever the solver.
struct CaseRow {
  SeriesKey series;
  std::string label;  // series_label
  int dimension = 0;
  int element_count = 0;
  int points = 0;
  double mu = 0.0;
  int runs = 0;             // finished runs of the case (all labels, all seeds)
  double q1 = 0.0;          // the best of them
  std::string best_label;   // the label of the run that gave it (ties: the earliest run)
  std::optional<double> best_known_q1;  // as the run log has it
  std::string best_known_source;
  long long evaluations = 0;  // what the case cost: totals over its finished runs
  double seconds = 0.0;
};

// One case and one solver label, over its seeds.
struct LabelRow {
  SeriesKey series;
  std::string model_label;
  int dimension = 0;
  std::string label, solver, settings;
  int points = 0;
  double mu = 0.0;
  int runs = 0, failed = 0;
  double q1_best = 0.0, q1_median = 0.0, q1_worst = 0.0;
  double evaluations_median = 0.0, seconds_median = 0.0;
  double seconds_total = 0.0;
  std::optional<double> best_known_q1;
  std::optional<double> gap_median;  // of the runs with a gap
  std::optional<double> task_factor_best;  // the largest task factor of its runs, with a task
};

// A drop of a label's best Q1 along m (mu fixed) or along mu (m fixed).
struct Drop {
  std::string model_label, label;
  std::string along;  // "m" or "mu"
  int points = 0;     // along mu: the fixed m; along m: the smaller m
  double mu = 0.0;    // along m: the fixed mu; along mu: the smaller mu
  double to = 0.0;    // the next m or mu
  double q1_from = 0.0, q1_to = 0.0;
  double relative_drop() const { return q1_from > 0 ? (q1_from - q1_to) / q1_from : 0.0; }
};

// A run's gap as the report gives it: within the kernel's tie tolerance of 0 it is 0 (a Q1 that
// exceeds the best known by rounding gives -4.4e-16, which would read as better than the best).
double reported_gap(double gap);

// One solver label's case (m, mu) over every model of the log that has it: the spread of the
// models' best Q1, for a dataset of many objects ("Across the models", across_models.csv).
struct SpreadRow {
  std::string label, solver;
  int points = 0;
  double mu = 0.0;
  // What else the series tell apart: each model's refinement and candidates, the contacts'
  // settings (the series' key without its model).
  int dimension = 0;
  SeriesKey series;
  int models = 0;         // with a finished run
  int force_closure = 0;  // of them, with a best Q1 above 0
  Quartiles q1;           // of the models' best Q1
  std::string weakest;    // the model of the least best Q1 (the first, in a tie)
  std::optional<double> gap_median;  // the median over the models of their median gap
};

// From this many models on, a report opens its per-model sections with the spread over the
// models: below it the sections are short enough to read model by model (and every committed
// report, of five models, stays as it was).
inline constexpr int kSpreadModels = 10;

struct GapRow {
  std::string label, solver;
  int runs = 0;       // finished runs with a gap
  Quartiles gap;
  double mean = 0;
  int at_best = 0;    // gap <= 1e-9
  int within_1 = 0, within_5 = 0;
  std::vector<double> sorted;  // every gap, ascending (for the figure)
};

// The time a label needs to come within 1 % and 5 % of a case's best known Q1.
struct TargetRow {
  std::string model_label, label;
  int points = 0;
  double mu = 0.0;
  int runs = 0;
  double best_known_q1 = 0.0;
  int reached_1 = 0, reached_5 = 0;
  // Medians over the seeds, a seed that never came within counting as infinitely slow: empty
  // when half or more never did.
  std::optional<double> seconds_1, evaluations_1, seconds_5, evaluations_5;
};

// --- The paper's findings ---------------------------------------------------------------------

enum class Verdict { holds, does_not_hold, not_tested };
std::string to_string(Verdict verdict);  // "holds", "does not hold", "not tested"

struct Finding {
  std::string id;         // "grows-with-m", ...
  std::string claim;      // the paper's words
  std::string criterion;  // the numeric test, in words
  Verdict verdict = Verdict::not_tested;
  std::optional<double> measured;  // the number the verdict rests on
  double threshold = 0.0;
  std::string detail;     // by how much, and where
};

// The criteria's thresholds (documented in reports/README.md; the tests recompute with them).
inline constexpr double kDropTolerance = 1e-9;     // relative: a smaller fall is rounding
inline constexpr double kLittleGain = 0.10;        // "little gain": at most 10 % of the larger Q1
inline constexpr double kFlatStep = 0.05;          // "flat": a rise of at most 5 %
inline constexpr double kLargeRise = 0.25;         // "large rise": at least 25 %
inline constexpr double kStepFactor = 2.0;         // "a step": twice the mean of the other rises
inline constexpr double kNearlyLinear = 0.95;      // "nearly linear": R^2 of a line at least 0.95

// Every finding tested against the cases (any order).
std::vector<Finding> assess_findings(const std::vector<CaseRow>& cases);

// The name datasets/generate.cpp declares a reference object of datasets/ with ("pawn" for
// datasets/pawn-1248.off, in any folder), empty for any other model: the findings about one
// object (the pawn's step, the tetrahedron's flat steps) are about the models of that name.
std::string reference_object(const std::string& model);

// The coefficient of determination of the least-squares line through (x, y), and its slope.
struct LineFit {
  double slope = 0.0;
  double r2 = 0.0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// --- Against a baseline run log --------------------------------------------------------------

// One case (model, m, mu) of this run log or of the baseline's (a second run log, such as the
// same sweep with other limits): the best Q1 of the case in each, and what the case cost in
// each (totals over its finished runs). A side is empty (0 runs) when its log lacks the case.
struct BaselineRow {
  SeriesKey series;
  std::string model_label;  // as this run log names the series (the baseline's, for its own cases)
  int dimension = 0;
  int points = 0;
  double mu = 0.0;
  std::optional<double> q1, baseline_q1;
  int runs = 0, baseline_runs = 0;
  long long evaluations = 0, baseline_evaluations = 0;
  double seconds = 0.0, baseline_seconds = 0.0;
  // (q1 - baseline_q1) / baseline_q1: negative where this run found less; empty when a side
  // lacks the case or the baseline's Q1 is 0.
  std::optional<double> relative_difference() const;
};

// The counts and totals of baseline rows (a model's, or all of them): cases in both logs, lower,
// equal and higher within kDropTolerance, the sum of relative differences (for the mean), the
// evaluations and seconds of each side, and the largest drop and rise.
struct BaselineTally {
  int both = 0, lower = 0, equal = 0, higher = 0, only_here = 0, only_baseline = 0;
  double sum = 0, seconds = 0, baseline_seconds = 0;
  long long evaluations = 0, baseline_evaluations = 0;
  const BaselineRow* drop = nullptr;  // the largest drop, and the largest rise, if any
  const BaselineRow* rise = nullptr;
  void add(const BaselineRow& row);
};

// The baseline's rows with each model renamed to this log's identity of the same file, where the
// two sweeps name it differently (another root, an absolute path): matched by the hash of the
// file that experiment.json records for each model, when exactly one model of `log` has it. A
// log from before the hash was recorded matches by name alone.
void align_models(const harness::RunLog& log, harness::RunLog& baseline);

// Every case of either table, in the order of cases.csv (series, m, mu).
std::vector<BaselineRow> compare_cases(const std::vector<CaseRow>& cases, const std::vector<CaseRow>& baseline);

// --- The whole report -------------------------------------------------------------------------

// Which start of a multi-start solver (the paper's protocol) gave the kept result, per label:
// ties between starts go to the earlier one, as the solver keeps them.
struct StartWins {
  std::string label, solver, start;
  int wins = 0;   // runs whose kept result came from this start
  int runs = 0;   // finished runs of the label that name a start
};

struct Report {
  std::vector<StartWins> starts;
  std::vector<CaseRow> cases;
  std::vector<LabelRow> labels;
  std::vector<Drop> drops;
  std::vector<GapRow> gaps;
  std::vector<SpreadRow> spread;  // empty below kSpreadModels models
  std::vector<TargetRow> targets;
  std::vector<Finding> findings;
  std::vector<BaselineRow> baseline;  // empty without a baseline run log
};

Report analyse(const harness::RunLog& log);

struct ReportOptions {
  std::string run_dir;
  std::string baseline;  // a second run log to compare with, case by case; empty = none
  std::string output;
  bool figures = true;        // render them with gnuplot (data and scripts are written anyway)
  std::string gnuplot;        // the program; empty = "gnuplot" on PATH
  std::string command_line;   // how the report was made, for its summary
};

struct ReportOutcome {
  Report report;
  std::vector<std::string> figures;  // names without extension, under figures/
  bool rendered = false;             // gnuplot drew them (SVG and PNG of each)
  std::string not_rendered_reason;   // when not
  // The runs the sweep planned (experiment.json's plan_runs; 0 when the log does not say) and
  // the rows the log holds: fewer rows than planned is an interrupted sweep, a shard or a partial
  // merge, whose findings rest on part of the sweep.
  std::size_t planned = 0, recorded = 0;
  bool partial() const { return recorded < planned; }
};

// "Incomplete run log: 9 of the sweep's 24 planned runs are recorded (why); the findings are on
// partial data": what the summary and the command say first of a partial log.
std::string incomplete_note(const harness::RunLog& log, const ReportOutcome& outcome);

// Reads the run log (and the baseline's), writes the report into a temporary folder beside
// `output`, then puts it in place of `output` (a folder; one already there is replaced whole).
// Throws InputError or std::invalid_argument for a run log that is missing or cannot be read and
// for an output that cannot be written, std::runtime_error when gnuplot fails.
ReportOutcome write_report(const ReportOptions& options);

// The gnuplot on PATH (or `wanted` when it is a path), empty when there is none.
std::string find_program(const std::string& wanted);

}  // namespace holdfast::report
