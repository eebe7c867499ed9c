#include "report/summary.h"

#include "report/format.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <set>

namespace holdfast::report {
namespace {

std::string settings_phrase(const LabelRow& r) {
  return r.label + (r.label != r.solver ? " (" + r.solver + ")" : "") + (r.settings.empty() ? "" : ", " + r.settings);
}

std::string md_cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// A figure in the summary: its PNG, and a link to its SVG.
std::string figure_markdown(const Figure& f) {
  return fmt::format("![{}](figures/{}.png) ([SVG](figures/{}.svg))", f.caption, f.name, f.name);
}

// A section of the figures whose names begin with `prefix` (none: no section), after its text.
std::string figure_section(const std::vector<Figure>& figures, const std::string& prefix, const std::string& title,
                           const std::string& text) {
  std::string shown;
  for (const auto& f : figures) {
    if (f.name.rfind(prefix, 0) == 0) shown += figure_markdown(f) + "\n\n";
  }
  return shown.empty() ? std::string() : "\n## " + title + "\n\n" + text + "\n\n" + shown;
}

// The section of the summary that sets this run log beside the baseline's, per model.
std::string baseline_markdown(const Report& r, const ReportOptions& options, const harness::RunLog& baseline_log,
                              const std::vector<Figure>& figures) {
  const auto& e = baseline_log.experiment;
  auto text_of = [&e](const char* key) {
    return e.is_object() && e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string("?");
  };
  std::string md = fmt::format(
      "\n## Against the baseline\n\nThe best Q1 of each case (model, m, mu) in this run log against the same case in "
      "the baseline run log `{}` ({} rows; sweep `{}` of {} at commit {}): relative difference = (Q1 - baseline Q1) / "
      "baseline Q1, negative where this run found less, equal within {} relative. Evaluations and seconds are the "
      "totals over each case's runs (seconds are wall time, which the machine's load moves; evaluations do not "
      "move). Every case is in `baseline.csv`.\n\n",
      options.baseline, baseline_log.rows.size(), text_of("name"), text_of("date"), text_of("git_commit").substr(0, 12),
      short_number(kDropTolerance));
  auto at = [](const BaselineRow* row, bool model) {
    if (!row) return std::string("—");
    return fmt::format("{} ({}m = {}, mu = {})", percent(row->relative_difference().value_or(0.0)),
                       model ? row->model_label + ", " : "", row->points, short_number(row->mu));
  };
  std::vector<std::string> order;
  std::map<std::string, BaselineTally> models;
  BaselineTally all;
  for (const auto& row : r.baseline) {
    if (!models.count(row.model_label)) order.push_back(row.model_label);
    models[row.model_label].add(row);
    all.add(row);
  }
  md +=
      "| model | cases in both | lower | equal | higher | mean relative difference | largest drop | largest rise | "
      "evaluations | baseline evaluations | seconds | baseline seconds "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& model : order) {
    const BaselineTally& s = models.at(model);
    if (s.both == 0) continue;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(model), s.both,
                      s.lower, s.equal, s.higher, percent(s.sum / s.both), at(s.drop, false), at(s.rise, false),
                      s.evaluations, s.baseline_evaluations, short_number(s.seconds), short_number(s.baseline_seconds));
  }
  if (all.both > 0) {
    md += fmt::format(
        "\nOver the {} cases in both: {} lower, {} equal, {} higher; mean relative difference {}; the largest "
        "drop {}, the largest rise {}; {} evaluations and {} s here against {} and {} s in the baseline.\n",
        all.both, all.lower, all.equal, all.higher, percent(all.sum / all.both), at(all.drop, true), at(all.rise, true),
        all.evaluations, short_number(all.seconds), all.baseline_evaluations, short_number(all.baseline_seconds));
  } else {
    md += "\nThe two run logs have no case in common.\n";
  }
  if (all.only_here > 0 || all.only_baseline > 0) {
    md += fmt::format("\n{} only in this run log, {} only in the baseline (left out of the numbers above).\n",
                      plural(all.only_here, "case"), plural(all.only_baseline, "case"));
  }
  md += "\n";
  for (const auto& f : figures) {
    if (f.name.rfind("baseline-", 0) == 0) md += figure_markdown(f) + "\n";
  }
  return md;
}

// The runs that failed, by model and message (each once, with its count): the tables show such a
// case as dashes, and a dataset's corrupt or open scans are found here. Empty when none failed.
std::string failed_runs_markdown(const harness::RunLog& log) {
  std::map<std::pair<std::string, std::string>, int> failures;  // (model, error) -> runs
  std::size_t failed = 0;
  for (const auto& row : log.rows) {
    if (!row.failed()) continue;
    ++failed;
    ++failures[{row.model, row.error}];
  }
  if (failed == 0) return "";
  constexpr std::size_t kListed = 20;
  std::string md = fmt::format("\n## Failed runs\n\n{} of the {} runs failed (status `error`):\n\n| model | runs | "
                               "error |\n|---|---|---|\n",
                               failed, log.rows.size());
  std::size_t listed = 0;
  for (const auto& [key, runs] : failures) {
    if (listed++ == kListed) break;
    md += fmt::format("| {} | {} | {} |\n", md_cell(key.first), runs, md_cell(key.second));
  }
  if (failures.size() > kListed) {
    md += fmt::format("\nand {} more (model, error) pairs: runs.csv has every row's.\n", failures.size() - kListed);
  }
  return md;
}

// The spread over the models of each case but its model (a dataset of many objects): which m and
// mu hold most of them, and which object holds least.
std::string spread_markdown(const std::vector<SpreadRow>& spread) {
  if (spread.empty()) return "";
  // What tells the rows of one label and case apart when the log has more than one kind of series.
  auto series_text = [](const SpreadRow& s) {
    const SeriesKey& k = s.series;
    std::string text = fmt::format("{}D", s.dimension);
    if (k.refine > 0) text += fmt::format(", refined {} time{}", k.refine, k.refine == 1 ? "" : "s");
    if (!k.candidates.empty()) text += ", candidates " + k.candidates;
    if (s.dimension == 3) text += fmt::format(", {} cone edges", k.cone_edges);
    return text + ", " + k.cone_norm + ", " + k.force_norm;
  };
  std::set<std::string> kinds;
  for (const auto& s : spread) kinds.insert(series_text(s));
  const bool several = kinds.size() > 1;
  std::string md = fmt::format(
      "\n## Across the models\n\nFor each solver label and case (m, mu{}): over the models that have it, the "
      "spread of each model's best Q1 (the best of the label's runs), how many are force closure (best Q1 above 0), "
      "the model with the least, and the median of the models' median gaps. `across_models.csv`; the sections below "
      "give each model's.\n\n| label | m | mu |{} models | force closure | min | 25 % | median | 75 % | max | weakest "
      "model | median gap |\n|---|---|---|{}---|---|---|---|---|---|---|---|---|\n",
      several ? "; and its series: dimension, refinement, candidates, contact settings" : "", several ? " series |" : "", several ? "---|" : "");
  for (const auto& s : spread) {
    const auto measured = [&](double value) { return s.models > 0 ? short_number(value) : std::string("—"); };
    const std::string contact = several ? " " + md_cell(series_text(s)) + " |" : "";
    md += fmt::format("| {} | {} | {} |{} {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(s.label), s.points,
                      short_number(s.mu), contact, s.models, s.force_closure, measured(s.q1.min), measured(s.q1.q25),
                      measured(s.q1.median), measured(s.q1.q75), measured(s.q1.max),
                      s.weakest.empty() ? "—" : md_cell(s.weakest), s.gap_median ? percent(*s.gap_median) : "—");
  }
  return md;
}

}  // namespace

std::string report_title(const harness::RunLog& log) {
  const auto& e = log.experiment;
  if (e.is_object() && e.contains("name") && e["name"].is_string() && !e["name"].get<std::string>().empty()) {
    return e["name"].get<std::string>();
  }
  // A sweep of flags alone has no name: its models and solver labels, as the log first names them.
  std::vector<std::string> models, labels;
  std::set<std::string> seen_models, seen_labels;  // (a scan of the list per row is quadratic in the models)
  auto add = [](std::vector<std::string>& list, std::set<std::string>& seen, const std::string& item) {
    if (seen.insert(item).second) list.push_back(item);
  };
  std::set<std::string> model_paths;
  for (const auto& row : log.rows) {
    if (model_paths.insert(row.model).second) add(models, seen_models, basename_of(row.model));
    add(labels, seen_labels, row.label);
  }
  auto join = [](const std::vector<std::string>& list, std::size_t most) {
    std::string text;
    for (std::size_t i = 0; i < list.size() && i < most; ++i) text += (i ? ", " : "") + list[i];
    if (list.size() > most) text += fmt::format(" and {} more", list.size() - most);
    return text;
  };
  if (models.empty()) return "an unnamed sweep";
  return join(models, 4) + " by " + join(labels, 6);
}

std::string incomplete_note(const harness::RunLog& log, const ReportOutcome& outcome) {
  const auto& e = log.experiment;
  const nlohmann::json none;
  const auto& shard = e.is_object() && e.contains("shard") ? e["shard"] : none;
  std::string why;
  if (shard.is_object() && shard.value("count", 1) > 1) {
    why = fmt::format("shard {} of {}: merge the shards with holdfast sweep merge", shard.value("index", 0),
                      shard.value("count", 0));
  } else if (e.is_object() && e.value("status", "") == "incomplete") {
    why = "a merge of part of the sweep's shards";
  } else if (e.is_object() && (e.value("status", "") == "interrupted" || e.value("status", "") == "running")) {
    why = "the sweep was interrupted: holdfast sweep --resume continues it";
  } else {
    why = "runs are missing";
  }
  return fmt::format("Incomplete run log: {} of the sweep's {} planned runs are recorded ({}); the findings are on "
                     "partial data",
                     outcome.recorded, outcome.planned, why);
}

std::string summary_markdown(const harness::RunLog& log, const harness::RunLog* baseline_log,
                             const ReportOptions& options, const ReportOutcome& outcome,
                             const std::vector<Figure>& figures) {
  const Report& r = outcome.report;
  const auto& e = log.experiment;
  auto text_of = [&e](const char* key) {
    return e.is_object() && e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string("?");
  };
  std::string md = "<!-- holdfast report: written by `holdfast report`; regenerate rather than edit -->\n";
  md += fmt::format("# Report: {}\n\n", report_title(log));
  // First, so that nobody reads the findings of part of a sweep as those of the whole.
  if (outcome.partial()) md += "**" + incomplete_note(log, outcome) + ".**\n\n";
  md += fmt::format("From the run log `{}` ({} rows; sweep of {} by holdfast {} at commit {}, {} build, on {}). "
                    "Regenerate with\n\n```\n{}\n```\n\n",
                    options.run_dir, log.rows.size(), text_of("date"), text_of("version"),
                    text_of("git_commit").substr(0, 12), text_of("build_type"), text_of("cpu_model"),
                    options.command_line.empty() ? "holdfast report " + options.run_dir + " -o " + options.output
                                                 : options.command_line);
  md += "The tables are CSV files beside this summary (columns in reports/README.md); the figures are drawn by gnuplot "
        "from the data and scripts in `figures/` (`cd figures && gnuplot render.gp`).";
  if (!outcome.rendered) md += " **The figures were not rendered here: " + outcome.not_rendered_reason + ".**";
  md += "\n\n";

  md += "## The paper's findings\n\nEach finding is tested on `cases.csv` (the best Q1 of any run of each model, m "
        "and mu) with the criterion given; reports/README.md explains the thresholds.\n\n";
  if (outcome.partial()) {
    md += fmt::format("**On partial data**: {} of the {} planned runs; a verdict may change once the sweep is "
                      "complete.\n\n",
                      outcome.recorded, outcome.planned);
  }
  // A finding the log has no case for (another object, a range of m or mu it lacks) is named in
  // one line, not given a row of its own: a custom sweep can test few of them.
  std::string untested;
  int tested = 0;
  for (const auto& f : r.findings) {
    if (f.verdict == Verdict::not_tested) {
      untested += (untested.empty() ? "" : "; ") + md_cell(f.claim);
    } else {
      ++tested;
    }
  }
  if (tested > 0) {
    md += "| finding | verdict | measured | threshold | criterion and detail |\n|---|---|---|---|---|\n";
    for (const auto& f : r.findings) {
      if (f.verdict == Verdict::not_tested) continue;
      md += fmt::format("| {} | **{}**{} | {} | {} | {}. {} |\n", md_cell(f.claim), to_string(f.verdict),
                        outcome.partial() ? " (partial data)" : "", short_number(f.measured),
                        short_number(f.threshold), md_cell(f.criterion), md_cell(f.detail));
    }
  } else {
    md += "None of the paper's findings can be tested on this run log.\n";
  }
  if (!untested.empty()) {
    md += fmt::format("\nNot tested (the log has no case for {}; `findings.csv` says why): {}.\n",
                      tested > 0 ? "them" : "any", untested);
  }

  if (baseline_log) md += baseline_markdown(r, options, *baseline_log, figures);

  md += failed_runs_markdown(log);
  md += spread_markdown(r.spread);

  md += "\n## Q1 against m and mu\n\n";
  // One section per model and solver label, its cases in one table: the label rows come case by
  // case (m, mu), so they are gathered by (model, label) in the order each first appears.
  std::vector<std::vector<const LabelRow*>> sections;
  std::map<std::pair<std::string, std::string>, std::size_t> section_of;
  for (const auto& row : r.labels) {
    const auto [it, fresh] = section_of.try_emplace({row.model_label, row.label}, sections.size());
    if (fresh) sections.emplace_back();
    sections[it->second].push_back(&row);
  }
  // A section's figures by name (a scan of every figure per section is quadratic in the models).
  std::map<std::string, std::vector<std::size_t>> figures_named;
  for (std::size_t i = 0; i < figures.size(); ++i) figures_named[figures[i].name].push_back(i);
  for (const auto& rows : sections) {
    const LabelRow& first = *rows.front();
    md += fmt::format("\n### {} — {}\n\n", md_cell(first.model_label), md_cell(settings_phrase(first)));
    const std::string base = slug(first.model_label) + "-" + slug(first.label);
    std::vector<std::size_t> shown;  // in the figures' order
    for (const char* kind : {"q1-m-", "q1-map-"}) {
      const auto named = figures_named.find(kind + base);
      if (named != figures_named.end()) shown.insert(shown.end(), named->second.begin(), named->second.end());
    }
    std::sort(shown.begin(), shown.end());
    for (const std::size_t i : shown) md += figure_markdown(figures[i]) + "\n\n";
    md += "| m | mu | runs | best Q1 | median Q1 | worst Q1 | best known | median gap | median evaluations | median "
          "seconds |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const LabelRow* row : rows) {
      // No run that finished: no Q1 to show (a 0 would read as "not force closure").
      const auto measured = [&](double value) { return row->runs > 0 ? short_number(value) : std::string("—"); };
      md += fmt::format("| {} | {} | {}{} | {} | {} | {} | {} | {} | {} | {} |\n", row->points, short_number(row->mu),
                        row->runs, row->failed ? fmt::format(" ({} failed)", row->failed) : "",
                        measured(row->q1_best), measured(row->q1_median), measured(row->q1_worst),
                        short_number(row->best_known_q1), row->gap_median ? percent(*row->gap_median) : "—",
                        measured(row->evaluations_median), measured(row->seconds_median));
    }
  }

  // A model and solver label with runs under both force norms: its Q1 under each, in one figure.
  md += figure_section(figures, "q1-norms-", "Q1 under both force norms",
                       "The best Q1 of each case under l1 (the contacts' total normal force at most 1, solid) and under "
                       "linf (each contact's at most 1, dashed), per model and solver label; the sections above have "
                       "each norm's numbers.");
  md += figure_section(figures, "task-m-", "The task factor",
                       "The largest task factor of each case's runs (the largest s such that s t lies in the wrench set "
                       "for every task wrench t: the fixture's safety factor against the task), per model and solver "
                       "label. The run logs have each run's in the column `task_factor`.");

  md += "\n## Monotonicity\n\nThe optimum can only grow with m and with mu; a heuristic's best Q1 (over its seeds) "
        "need not. Every drop (`monotonicity.csv`):\n\n";
  if (r.drops.empty()) {
    md += "No drop: every label's best Q1 grows (or stays) as m or mu grows.\n";
  } else {
    md += "| model | label | along | at | from | to | Q1 from | Q1 to | drop |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& d : r.drops) {
      const bool m = d.along == "m";
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(d.model_label), md_cell(d.label),
                        d.along, m ? "mu = " + short_number(d.mu) : fmt::format("m = {}", d.points),
                        m ? std::to_string(d.points) : short_number(d.mu), short_number(d.to), short_number(d.q1_from),
                        short_number(d.q1_to), percent(d.relative_drop()));
    }
  }

  md += "\n## Gap to the best known Q1, per solver\n\ngap = 1 - Q1 / best known Q1 of the case (an exhaustive optimum "
        "where the sweep proved one, else the best of any run). `gaps.csv`:\n\n";
  for (const auto& f : figures) {
    if (f.name == "gaps") md += figure_markdown(f) + "\n\n";
  }
  md += "| label | solver | runs | min | 25 % | median | 75 % | max | mean | at the best | within 1 % | within 5 % "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : r.gaps) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(g.label), g.solver,
                      g.runs, percent(g.gap.min), percent(g.gap.q25), percent(g.gap.median), percent(g.gap.q75),
                      percent(g.gap.max),
                      percent(g.mean), g.at_best, g.within_1, g.within_5);
  }

  for (const auto& f : figures) {
    if (f.name != "solvers") continue;
    md += "\n## The solvers case by case\n\nEach solver label's best Q1 in each case (model, m, mu), as a percentage "
          "of the case's best known Q1 (`table.csv` has the numbers):\n\n" +
          figure_markdown(f) + "\n";
  }

  if (!r.starts.empty()) {
    md += "\n## Which start wins\n\nFor each multi-start solver, how often the kept result came from each start "
          "(ties go to the earlier start, as the solver keeps them). `starts.csv`:\n\n| label | solver | start | wins "
          "| of runs | share |\n|---|---|---|---|---|---|\n";
    for (const auto& s : r.starts) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", md_cell(s.label), s.solver, s.start, s.wins, s.runs,
                        percent(static_cast<double>(s.wins) / s.runs));
    }
  }

  md +=
      "\n## Quality against time\n\nFrom `traces.jsonl`: each run's best Q1 so far, as a percentage of the best "
      "known Q1 of its case. One figure per model and m, one row of panels per mu, against quality evaluations "
      "(left) and wall time (right), every solver label in each panel: the median over the label's seeds, shaded "
      "from the worst to the best seed. Time to come within 1 % and 5 % of the best known Q1 (median over seeds, "
      "a seed that never did counting as infinitely slow: — when half or more never did). "
      "`time_to_target.csv`:\n\n";
  md += "| model | m | mu | label | runs | within 1 %: runs | seconds | evaluations | within 5 %: runs | seconds | "
        "evaluations |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : r.targets) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(t.model_label), t.points,
                      short_number(t.mu), md_cell(t.label), t.runs, t.reached_1, short_number(t.seconds_1),
                      short_number(t.evaluations_1), t.reached_5, short_number(t.seconds_5),
                      short_number(t.evaluations_5));
  }
  md += "\n";
  for (const auto& f : figures) {
    if (f.name.rfind("trace-", 0) == 0) {
      md += figure_markdown(f) + "\n";
    }
  }
  return md;
}

}  // namespace holdfast::report
