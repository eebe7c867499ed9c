#include "report/csv_tables.h"

#include "report/format.h"

#include <harness/csv.h>

#include <algorithm>

namespace holdfast::report {
namespace {

std::string csv(const std::vector<std::string>& fields) { return harness::csv_line(fields); }

}  // namespace

std::string cases_csv(const std::vector<CaseRow>& cases) {
  std::string text = csv({"model", "dimension", "element_count", "points", "mu", "runs", "q1", "best_label",
                          "best_known_q1", "best_known_source"});
  for (const auto& c : cases) {
    text += csv({c.label, std::to_string(c.dimension), std::to_string(c.element_count), std::to_string(c.points),
                 number(c.mu), std::to_string(c.runs), number(c.q1), c.best_label, number(c.best_known_q1),
                 c.best_known_source});
  }
  return text;
}

std::string labels_csv(const std::vector<LabelRow>& labels) {
  // task_factor_best only when a run has a task factor: the committed reports have none, and
  // stay byte for byte.
  const bool task = std::any_of(labels.begin(), labels.end(), [](const LabelRow& r) { return r.task_factor_best.has_value(); });
  std::vector<std::string> header = {"model", "label", "solver", "points", "mu", "runs", "failed", "q1_best", "q1_median",
                                     "q1_worst", "evaluations_median", "seconds_median", "seconds_total", "best_known_q1",
                                     "gap_median", "settings"};
  if (task) header.insert(header.end() - 1, "task_factor_best");
  std::string text = csv(header);
  for (const auto& r : labels) {
    const bool any = r.runs > 0;  // runs counts the runs that finished
    std::vector<std::string> fields = {
        r.model_label, r.label, r.solver, std::to_string(r.points), number(r.mu), std::to_string(r.runs),
        std::to_string(r.failed), any ? number(r.q1_best) : "", any ? number(r.q1_median) : "",
        any ? number(r.q1_worst) : "", any ? number(r.evaluations_median) : "",
        any ? number(r.seconds_median) : "", number(r.seconds_total), number(r.best_known_q1),
        number(r.gap_median), r.settings};
    if (task) fields.insert(fields.end() - 1, number(r.task_factor_best));
    text += csv(fields);
  }
  return text;
}

std::string drops_csv(const std::vector<Drop>& drops) {
  std::string text = csv({"model", "label", "along", "points", "mu", "to", "q1_from", "q1_to", "relative_drop"});
  for (const auto& d : drops) {
    text += csv({d.model_label, d.label, d.along, std::to_string(d.points), number(d.mu), number(d.to),
                 number(d.q1_from), number(d.q1_to), number(d.relative_drop())});
  }
  return text;
}

std::string gaps_csv(const std::vector<GapRow>& gaps) {
  std::string text = csv({"label", "solver", "runs", "min", "q25", "median", "q75", "max", "mean", "at_best",
                          "within_1_percent", "within_5_percent"});
  for (const auto& g : gaps) {
    text += csv({g.label, g.solver, std::to_string(g.runs), number(g.gap.min), number(g.gap.q25),
                 number(g.gap.median), number(g.gap.q75), number(g.gap.max), number(g.mean), std::to_string(g.at_best), std::to_string(g.within_1),
                 std::to_string(g.within_5)});
  }
  return text;
}

std::string spread_csv(const std::vector<SpreadRow>& spread) {
  std::string text = csv({"label", "solver", "points", "mu", "dimension", "refine", "candidates", "cone_edges",
                          "cone_norm", "force_norm", "models", "force_closure", "q1_min", "q1_q25", "q1_median",
                          "q1_q75", "q1_max", "weakest_model", "gap_median"});
  for (const auto& s : spread) {
    const bool any = s.models > 0;
    text += csv({s.label, s.solver, std::to_string(s.points), number(s.mu), std::to_string(s.dimension),
                 std::to_string(s.series.refine), s.series.candidates,
                 s.dimension == 3 ? std::to_string(s.series.cone_edges) : "", s.series.cone_norm, s.series.force_norm, std::to_string(s.models), std::to_string(s.force_closure), any ? number(s.q1.min) : "",
                 any ? number(s.q1.q25) : "", any ? number(s.q1.median) : "", any ? number(s.q1.q75) : "",
                 any ? number(s.q1.max) : "", s.weakest, number(s.gap_median)});
  }
  return text;
}

std::string starts_csv(const std::vector<StartWins>& starts) {
  std::string text = csv({"label", "solver", "start", "wins", "runs", "share"});
  for (const auto& s : starts) {
    text += csv({s.label, s.solver, s.start, std::to_string(s.wins), std::to_string(s.runs),
                 number(static_cast<double>(s.wins) / s.runs)});
  }
  return text;
}

std::string targets_csv(const std::vector<TargetRow>& targets) {
  std::string text = csv({"model", "label", "points", "mu", "runs", "best_known_q1", "reached_1_percent",
                          "seconds_1_percent", "evaluations_1_percent", "reached_5_percent", "seconds_5_percent",
                          "evaluations_5_percent"});
  for (const auto& t : targets) {
    text += csv({t.model_label, t.label, std::to_string(t.points), number(t.mu), std::to_string(t.runs),
                 number(t.best_known_q1), std::to_string(t.reached_1), number(t.seconds_1), number(t.evaluations_1),
                 std::to_string(t.reached_5), number(t.seconds_5), number(t.evaluations_5)});
  }
  return text;
}

std::string baseline_csv(const std::vector<BaselineRow>& rows) {
  std::string text =
      csv({"model", "dimension", "points", "mu", "q1", "baseline_q1", "difference", "relative_difference", "runs",
           "baseline_runs", "evaluations", "baseline_evaluations", "seconds", "baseline_seconds"});
  for (const auto& r : rows) {
    const bool both = r.q1 && r.baseline_q1;
    text += csv({r.model_label, std::to_string(r.dimension), std::to_string(r.points), number(r.mu), number(r.q1),
                 number(r.baseline_q1), both ? number(*r.q1 - *r.baseline_q1) : "", number(r.relative_difference()),
                 std::to_string(r.runs), std::to_string(r.baseline_runs), r.runs ? std::to_string(r.evaluations) : "",
                 r.baseline_runs ? std::to_string(r.baseline_evaluations) : "", r.runs ? number(r.seconds) : "",
                 r.baseline_runs ? number(r.baseline_seconds) : ""});
  }
  return text;
}

std::string findings_csv(const std::vector<Finding>& findings) {
  std::string text = csv({"id", "verdict", "measured", "threshold", "claim", "criterion", "detail"});
  for (const auto& f : findings) {
    text += csv({f.id, to_string(f.verdict), number(f.measured), number(f.threshold), f.claim, f.criterion, f.detail});
  }
  return text;
}

}  // namespace holdfast::report
