// write_report: reads the run logs, writes the tables, figures and summary into a temporary
// folder, renders the figures, then puts the folder in place of the output.
#include "report/run_report.h"

#include "report/csv_tables.h"
#include "report/figures.h"
#include "report/gnuplot.h"
#include "report/grouping.h"
#include "report/summary.h"

#include <holdfast/parallel.h>

#include <fmt/core.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace holdfast::report {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::invalid_argument(fmt::format("{}: cannot write the file", path.string()));
}

// A file of the report: its text made when it is written (a table), or already made (a figure's,
// written without a copy).
struct ReportFile {
  fs::path path;
  std::function<std::string()> make;
  const std::string* text = nullptr;
};

// Each text made and written on the threads of the machine: a log of 10^5 rows has a report of
// 24,000 files (each figure's script and data). Of files that share a path (two series whose
// labels slug alike), only the last is written, as writing them in order would leave it, and
// never two at once.
void write_files(const std::vector<ReportFile>& files) {
  std::vector<const ReportFile*> last;
  std::set<fs::path> seen;
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    if (seen.insert(it->path).second) last.push_back(&*it);
  }
  parallel_for(last.size(), thread_count(0), [&](std::size_t i) {
    const ReportFile& file = *last[i];
    if (file.text) {
      write_text(file.path, *file.text);
    } else {
      write_text(file.path, file.make());
    }
  });
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A run log's folder, read. `flag` comes before the folder in messages ("--baseline ").
harness::RunLog read_log_folder(const std::string& dir, const std::string& flag) {
  std::error_code error;
  if (!fs::exists(dir, error)) throw std::invalid_argument(fmt::format("{}{}: no such folder", flag, dir));
  if (!fs::is_directory(dir, error)) {
    throw std::invalid_argument(fmt::format("{}{}: is a file, not the folder of a run log", flag, dir));
  }
  if (!fs::exists(fs::path(dir) / "runs.jsonl", error)) {
    throw std::invalid_argument(fmt::format(
        "{}{}: not a run log (no runs.jsonl; give a folder written by holdfast sweep --output)", flag, dir));
  }
  harness::RunLog log = harness::read_run_log(dir);
  if (log.rows.empty()) {
    throw std::invalid_argument(fmt::format("{}{}: the run log has no runs (runs.jsonl is empty)", flag, dir));
  }
  return log;
}

// The report goes to a temporary folder beside `output`, which then takes the place of `output`.
// An existing `output` is replaced only when it is empty or an earlier report (its summary.md
// begins with the report's marker): a mistyped -o never wipes a folder of other files.
void refuse_foreign_output(const fs::path& output) {
  std::error_code error;
  if (!fs::exists(output, error)) return;
  if (!fs::is_directory(output, error)) {
    throw std::invalid_argument(fmt::format("-o {}: exists and is not a folder", output.string()));
  }
  if (fs::is_empty(output, error)) return;
  // Only its beginning: the summary of a log of 10^5 rows is 18 MB.
  const std::string marker = "<!-- holdfast report";
  std::string summary(marker.size(), '\0');
  std::ifstream(output / "summary.md", std::ios::binary).read(summary.data(), static_cast<std::streamsize>(summary.size()));
  if (summary != marker) {
    throw std::invalid_argument(fmt::format(
        "-o {}: the folder holds other files and no earlier report (summary.md); give a new or empty folder",
        output.string()));
  }
}

void put_in_place(const fs::path& staged, const fs::path& output) {
  std::error_code error;
  const fs::path old = output.string() + ".old-" + std::to_string(getpid());
  const bool existed = fs::exists(output, error);
  if (existed) {
    fs::rename(output, old, error);
    if (error) throw std::invalid_argument(fmt::format("-o {}: cannot replace the folder: {}", output.string(), error.message()));
  }
  fs::rename(staged, output, error);
  if (error) {
    if (existed) fs::rename(old, output, error);
    throw std::invalid_argument(fmt::format("-o {}: cannot write the folder: {}", output.string(), error.message()));
  }
  if (existed) fs::remove_all(old, error);
}

}  // namespace

ReportOutcome write_report(const ReportOptions& options) {
  const harness::RunLog log = read_log_folder(options.run_dir, "");
  std::optional<harness::RunLog> baseline_log;
  if (!options.baseline.empty()) {
    baseline_log = read_log_folder(options.baseline, "--baseline ");
    align_models(log, *baseline_log);
  }
  const fs::path output = fs::path(options.output).lexically_normal();
  if (output.empty() || output.filename() == "." || output.filename() == "..") {
    throw std::invalid_argument(fmt::format("-o {}: name a folder for the report", options.output));
  }
  std::error_code error;
  if (fs::exists(output, error) && fs::equivalent(output, options.run_dir, error)) {
    throw std::invalid_argument(fmt::format("-o {}: is the run log's own folder", options.output));
  }
  refuse_foreign_output(output);
  // A program the user named is looked for before any work: a mistyped path is bad usage, not the
  // "gnuplot is not installed" of a machine without the default one.
  if (options.figures && !options.gnuplot.empty() && find_program(options.gnuplot).empty()) {
    throw std::invalid_argument(fmt::format("--gnuplot {}: {}", options.gnuplot,
                                            options.gnuplot.find('/') != std::string::npos
                                                ? "no such program (or not executable)"
                                                : "no such program on PATH"));
  }

  ReportOutcome outcome;
  outcome.recorded = log.rows.size();
  if (log.experiment.is_object() && log.experiment.contains("plan_runs") &&
      log.experiment["plan_runs"].is_number_unsigned()) {
    outcome.planned = log.experiment["plan_runs"].get<std::size_t>();
  }
  outcome.report = analyse(log);
  if (baseline_log) outcome.report.baseline = compare_cases(outcome.report.cases, analyse(*baseline_log).cases);
  const auto figures = figures_of(log, outcome.report, options, series_names(log));

  const fs::path staged = output.string() + ".tmp-" + std::to_string(getpid());
  fs::remove_all(staged, error);
  fs::create_directories(staged / "figures", error);
  if (error) throw std::invalid_argument(fmt::format("-o {}: cannot create the folder: {}", options.output, error.message()));
  try {
    const Report& report = outcome.report;
    std::vector<ReportFile> files = {
        {staged / "cases.csv", [&] { return cases_csv(report.cases); }},
        {staged / "table.csv", [&] { return labels_csv(report.labels); }},
        {staged / "monotonicity.csv", [&] { return drops_csv(report.drops); }},
        {staged / "gaps.csv", [&] { return gaps_csv(report.gaps); }},
        {staged / "starts.csv", [&] { return starts_csv(report.starts); }},
        {staged / "time_to_target.csv", [&] { return targets_csv(report.targets); }},
        {staged / "findings.csv", [&] { return findings_csv(report.findings); }},
        {staged / "figures" / "render.gp", [&] { return render_script(figures); }},
    };
    if (baseline_log) files.push_back({staged / "baseline.csv", [&] { return baseline_csv(report.baseline); }});
    if (!report.spread.empty()) files.push_back({staged / "across_models.csv", [&] { return spread_csv(report.spread); }});
    for (const auto& f : figures) {
      if (!f.data.empty()) files.push_back({staged / "figures" / (f.name + ".dat"), nullptr, &f.data});
      if (!f.script.empty()) {
        files.push_back({staged / "figures" / (f.name + ".gp"), nullptr, &f.script});
        outcome.figures.push_back(f.name);
      }
    }
    write_files(files);

    const std::string gnuplot = options.figures ? find_program(options.gnuplot) : "";
    if (!options.figures) {
      outcome.not_rendered_reason = "--no-figures was given";
    } else if (gnuplot.empty()) {
      outcome.not_rendered_reason = fmt::format("{} was not found (apt-get install gnuplot-nox)",
                                                options.gnuplot.empty() ? "gnuplot" : options.gnuplot);
    } else {
      const fs::path log_file = staged / "gnuplot.log";
      const int status = run_gnuplot(gnuplot, staged / "figures", log_file);
      const std::string messages = read_text(log_file);
      fs::remove(log_file, error);
      if (status != 0) {
        const std::string first = messages.substr(0, messages.find_first_of('\n', messages.find_first_not_of("\n ")));
        throw std::runtime_error(fmt::format("gnuplot failed (exit status {}) drawing the figures: {}", status, first));
      }
      for (const auto& name : outcome.figures) {
        for (const char* ext : {".svg", ".png"}) {
          if (fs::file_size(staged / "figures" / (name + ext), error) == 0 || error) {
            throw std::runtime_error(fmt::format("gnuplot did not draw figures/{}{}", name, ext));
          }
        }
      }
      outcome.rendered = true;
    }
    write_text(staged / "summary.md",
               summary_markdown(log, baseline_log ? &*baseline_log : nullptr, options, outcome, figures));
    put_in_place(staged, output);
  } catch (...) {
    fs::remove_all(staged, error);
    throw;
  }
  return outcome;
}

}  // namespace holdfast::report
