// The tables of a run log (cases, labels, drops, gaps, starts, time to target): analyse().
#include "report/run_report.h"

#include "report/grouping.h"
#include "report/statistics.h"

#include <harness/run_row.h>
#include <holdfast/parallel.h>
#include <holdfast/sampling.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace holdfast::report {

double reported_gap(double gap) { return std::abs(gap) <= kTieTolerance ? 0.0 : gap; }

namespace {

std::vector<CaseRow> cases_of(const harness::RunLog& log, const SeriesNames& names) {
  using Key = std::tuple<SeriesKey, int, double>;
  std::map<Key, CaseRow> cases;
  for (const auto& row : log.rows) {
    if (!usable(row)) continue;
    const Key key{series_of(row), row.points, row.mu};
    auto [it, fresh] = cases.try_emplace(key);
    CaseRow& c = it->second;
    if (fresh) {
      c.series = series_of(row);
      c.label = series_label(c.series, row.dimension, names);
      c.dimension = row.dimension;
      c.element_count = row.element_count;
      c.points = row.points;
      c.mu = row.mu;
      c.q1 = row.quality.q1;
      c.best_label = row.label;
      c.best_known_q1 = row.best_known_q1;
      c.best_known_source = row.best_known_source;
    } else if (row.quality.q1 > c.q1) {
      c.q1 = row.quality.q1;
      c.best_label = row.label;
    }
    ++c.runs;
    c.evaluations += row.evaluations;
    c.seconds += row.seconds;
  }
  std::vector<CaseRow> out;
  out.reserve(cases.size());
  for (auto& [key, c] : cases) out.push_back(std::move(c));
  return out;
}

std::vector<LabelRow> labels_of(const harness::RunLog& log, const SeriesNames& names) {
  std::vector<LabelRow> out;
  for (const auto& [key, rows] : by_case_and_label(log, [](const harness::RunRow&) { return true; })) {
    LabelRow r;
    const auto& first = *rows.front();
    r.series = series_of(first);
    r.model_label = series_label(r.series, first.dimension, names);
    r.dimension = first.dimension;
    r.label = first.label;
    r.solver = first.solver;
    r.settings = harness::settings_text(first.settings);
    r.points = first.points;
    r.mu = first.mu;
    std::vector<double> q1, evaluations, seconds, gaps;
    for (const auto* row : rows) {
      if (!usable(*row)) {
        ++r.failed;
        continue;
      }
      ++r.runs;
      q1.push_back(row->quality.q1);
      evaluations.push_back(static_cast<double>(row->evaluations));
      seconds.push_back(row->seconds);
      r.seconds_total += row->seconds;
      if (row->gap) gaps.push_back(reported_gap(*row->gap));
      if (row->best_known_q1) r.best_known_q1 = row->best_known_q1;
      if (const auto& factor = row->quality.task_factor) r.task_factor_best = std::max(r.task_factor_best.value_or(*factor), *factor);
    }
    if (r.runs > 0) {
      r.q1_best = *std::max_element(q1.begin(), q1.end());
      r.q1_worst = *std::min_element(q1.begin(), q1.end());
      r.q1_median = *median(q1);
      r.evaluations_median = *median(evaluations);
      r.seconds_median = *median(seconds);
      r.gap_median = median(gaps);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Drop> drops_of(const std::vector<LabelRow>& labels) {
  // A label's line: series label and solver label -> mu -> m -> best Q1.
  std::map<std::pair<std::string, std::string>, ByMu> lines;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : labels) {
    if (r.runs == 0) continue;
    const auto key = std::pair{r.model_label, r.label};
    if (!lines.count(key)) order.push_back(key);
    lines[key][r.mu][r.points] = r.q1_best;
  }
  std::vector<Drop> drops;
  for (const auto& key : order) {
    for (const bool along_m : {true, false}) {
      for_each_step_along(lines.at(key), along_m, [&](int m, double mu, double to, double q_from, double q_to) {
        if (q_from > 0 && q_to < q_from * (1 - kDropTolerance)) {
          drops.push_back({key.first, key.second, along_m ? "m" : "mu", m, mu, to, q_from, q_to});
        }
      });
    }
  }
  return drops;
}

std::vector<SpreadRow> spread_of(const std::vector<LabelRow>& labels) {
  std::set<std::string> models;
  for (const auto& r : labels) models.insert(r.series.model);
  if (static_cast<int>(models.size()) < kSpreadModels) return {};
  // The label rows of each case but its model (label, m, mu and what else tells series apart:
  // refinement, candidates, the contacts' settings), in the order each first appears.
  std::vector<std::vector<const LabelRow*>> cases;
  std::map<std::tuple<std::string, int, double, int, SeriesKey>, std::size_t> case_of;
  for (const auto& r : labels) {
    SeriesKey series = r.series;
    series.model.clear();
    const auto [it, fresh] = case_of.try_emplace({r.label, r.points, r.mu, r.dimension, series}, cases.size());
    if (fresh) cases.emplace_back();
    cases[it->second].push_back(&r);
  }
  std::vector<SpreadRow> out;
  for (const auto& rows : cases) {
    SpreadRow s;
    s.label = rows.front()->label;
    s.solver = rows.front()->solver;
    s.points = rows.front()->points;
    s.mu = rows.front()->mu;
    s.dimension = rows.front()->dimension;
    s.series = rows.front()->series;
    s.series.model.clear();
    std::vector<double> best, gaps;
    double best_of_weakest = 0.0;
    for (const LabelRow* r : rows) {
      if (r->runs == 0) continue;
      if (best.empty() || r->q1_best < best_of_weakest) {
        best_of_weakest = r->q1_best;
        s.weakest = r->model_label;
      }
      best.push_back(r->q1_best);
      s.force_closure += r->q1_best > 0.0;
      if (r->gap_median) gaps.push_back(*r->gap_median);
    }
    s.models = static_cast<int>(best.size());
    if (s.models > 0) {
      std::sort(best.begin(), best.end());
      s.q1 = quartiles(best);
      s.gap_median = median(gaps);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<GapRow> gaps_of(const harness::RunLog& log) {
  std::vector<GapRow> out;
  for (const auto& label : label_order(log)) {
    GapRow g;
    g.label = label;
    for (const auto& row : log.rows) {
      if (row.label != label || !usable(row)) continue;
      g.solver = row.solver;
      if (row.gap) g.sorted.push_back(reported_gap(*row.gap));
    }
    std::sort(g.sorted.begin(), g.sorted.end());
    g.runs = static_cast<int>(g.sorted.size());
    if (g.runs > 0) {
      g.gap = quartiles(g.sorted);
      double sum = 0;
      for (double gap : g.sorted) {
        sum += gap;
        g.at_best += gap <= 1e-9;
        g.within_1 += gap <= 0.01;
        g.within_5 += gap <= 0.05;
      }
      g.mean = sum / g.runs;
    }
    out.push_back(std::move(g));
  }
  return out;
}

// The first point of a trace within `fraction` of `best`: its seconds and evaluations.
std::optional<std::pair<double, double>> reached(const std::vector<TracePoint>& trace, double best, double fraction) {
  for (const auto& p : trace) {
    if (p.force_closure && p.value >= (1 - fraction) * best) return std::pair{p.seconds, static_cast<double>(p.evaluations)};
  }
  return std::nullopt;
}

std::vector<TargetRow> targets_of(const harness::RunLog& log, const SeriesNames& names) {
  std::vector<TargetRow> out;
  for (const auto& [key, rows] : by_case_and_label(log, has_target)) {
    TargetRow t;
    const auto& first = *rows.front();
    t.model_label = series_label(series_of(first), first.dimension, names);
    t.label = first.label;
    t.points = first.points;
    t.mu = first.mu;
    t.best_known_q1 = *first.best_known_q1;
    std::vector<double> s1, e1, s5, e5;
    for (const auto* row : rows) {
      ++t.runs;
      const auto trace = full_trace(log, *row);
      const auto one = reached(trace, t.best_known_q1, 0.01), five = reached(trace, t.best_known_q1, 0.05);
      t.reached_1 += one.has_value();
      t.reached_5 += five.has_value();
      s1.push_back(one ? one->first : kInfinity);
      e1.push_back(one ? one->second : kInfinity);
      s5.push_back(five ? five->first : kInfinity);
      e5.push_back(five ? five->second : kInfinity);
    }
    t.seconds_1 = median(s1);
    t.evaluations_1 = median(e1);
    t.seconds_5 = median(s5);
    t.evaluations_5 = median(e5);
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<StartWins> starts_of(const harness::RunLog& log) {
  std::map<std::pair<std::string, std::string>, std::map<std::string, int>> wins;  // (label, solver) -> start -> wins
  for (const auto& row : log.rows) {
    if (row.status == "error" || row.start.empty()) continue;
    ++wins[{row.label, row.solver}][row.start];
  }
  std::vector<StartWins> table;
  for (const auto& [key, by_start] : wins) {
    int runs = 0;
    for (const auto& [start, count] : by_start) runs += count;
    for (const auto& [start, count] : by_start) table.push_back({key.first, key.second, start, count, runs});
  }
  return table;
}

}  // namespace

Report analyse(const harness::RunLog& log) {
  const SeriesNames names = series_names(log);
  Report report;
  // The tables that need no other, each with those made from it, on the threads of the machine.
  const std::vector<std::function<void()>> tables = {
      [&] {
        report.cases = cases_of(log, names);
        report.findings = assess_findings(report.cases);
      },
      [&] {
        report.labels = labels_of(log, names);
        report.drops = drops_of(report.labels);
        report.spread = spread_of(report.labels);
      },
      [&] { report.targets = targets_of(log, names); },
      [&] {
        report.gaps = gaps_of(log);
        report.starts = starts_of(log);
      },
  };
  parallel_for(tables.size(), thread_count(0), [&](std::size_t i) { tables[i](); });
  return report;
}

}  // namespace holdfast::report
