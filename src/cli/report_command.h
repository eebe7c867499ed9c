// `holdfast report RUN_DIR [--baseline OTHER_RUN_DIR] -o OUT`: the report of a run log (src/report/run_report.h).
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace holdfast::cli {

struct ReportCommandOptions {
  std::string run_dir;
  std::string baseline;
  std::string output;
  bool no_figures = false;
  std::string gnuplot;
};

// Adds the subcommand to the program's parser.
CLI::App* add_report_command(CLI::App& app, ReportCommandOptions& options);

// Exit status 0; bad input (an unreadable run log, an output that cannot be written) is thrown
// as InputError or std::invalid_argument (exit 2); a failing gnuplot as std::runtime_error.
int report_command(const ReportCommandOptions& options, const std::vector<std::string>& command_line, std::ostream& out,
                   std::ostream& err);

}  // namespace holdfast::cli
