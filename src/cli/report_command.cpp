#include "report_command.h"

#include <report/run_report.h>

#include <fmt/core.h>

#include <ostream>

namespace holdfast::cli {

CLI::App* add_report_command(CLI::App& app, ReportCommandOptions& options) {
  auto* command = app.add_subcommand(
      "report",
      "tables, figures and a Markdown summary of a run log of 'holdfast sweep': Q1 against m and mu, "
      "monotonicity, gaps to the best known Q1, quality against time, the paper's findings tested, and "
      "optionally the run log against a baseline run log");
  command->add_option("RUN_DIR", options.run_dir, "the run log's folder (experiment.json, runs.jsonl, traces.jsonl)")
      ->required();
  command->add_option("-o,--output", options.output,
                      "the report's folder: summary.md, the CSV tables and figures/ (data, gnuplot scripts, SVG and "
                      "PNG); written beside it and put in place at the end, replacing an earlier report there (a "
                      "folder of other files is refused)")
      ->type_name("DIR")
      ->required();
  command
      ->add_option("--baseline", options.baseline,
                   "a second run log to set beside this one, case by case (model, m, mu): baseline.csv (the best Q1 "
                   "of each case in both, their relative difference (Q1 - baseline Q1) / baseline Q1, evaluations and "
                   "seconds), a figure per model (Q1 against m, this run solid, the baseline dashed) and a section of "
                   "the summary; e.g. the paper's sweep with its visit caps against the same sweep with every element "
                   "visited")
      ->type_name("RUN_DIR");
  command->add_flag("--no-figures", options.no_figures,
                    "write the figures' data and gnuplot scripts but do not run gnuplot (without gnuplot on PATH "
                    "that is what happens anyway, with a note)");
  command
      ->add_option("--gnuplot", options.gnuplot,
                   "the gnuplot program to draw with (default: gnuplot on PATH, the figures skipped with a note when "
                   "there is none; a PROGRAM given that does not exist is refused)")
      ->type_name("PROGRAM");
  return command;
}

int report_command(const ReportCommandOptions& options, const std::vector<std::string>& command_line, std::ostream& out,
                   std::ostream& err) {
  report::ReportOptions settings;
  settings.run_dir = options.run_dir;
  settings.baseline = options.baseline;
  settings.output = options.output;
  settings.figures = !options.no_figures;
  settings.gnuplot = options.gnuplot;
  // The summary shows the command as typed, from "holdfast" on (the program's path left out).
  std::string typed = "holdfast";
  for (std::size_t i = 1; i < command_line.size(); ++i) typed += " " + command_line[i];
  settings.command_line = typed;
  const report::ReportOutcome outcome = report::write_report(settings);

  const auto& r = outcome.report;
  if (outcome.partial()) {
    out << fmt::format("incomplete   {} of the sweep's {} planned runs recorded: the findings are on partial data\n",
                       outcome.recorded, outcome.planned);
  }
  out << fmt::format("report       {} ({} cases, {} solver labels, {} figures{})\n", options.output, r.cases.size(),
                     r.gaps.size(), outcome.figures.size(), outcome.rendered ? ", SVG and PNG" : ", not rendered");
  for (const auto& f : r.findings) {
    out << fmt::format("finding      {:<32} {}{}\n", f.id, report::to_string(f.verdict),
                       outcome.partial() ? " (partial data)" : "");
  }
  out << fmt::format("drops        {} (monotonicity.csv)\n", r.drops.size());
  if (!options.baseline.empty()) {
    report::BaselineTally tally;
    for (const auto& row : r.baseline) tally.add(row);
    out << fmt::format("baseline     {} ({} cases in both, {} lower here; baseline.csv)\n", options.baseline,
                       tally.both, tally.lower);
  }
  if (!outcome.rendered && !options.no_figures) {
    err << "holdfast report: figures not drawn: " << outcome.not_rendered_reason << '\n';
  }
  return 0;
}

}  // namespace holdfast::cli
