// `holdfast sweep`, `holdfast sweep merge` and `holdfast recommend`: the benchmark harness on the
// command line (the harness itself is the library in src/harness/).
#pragma once

#include <harness/sweep_spec.h>

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::cli {

struct SweepCommandOptions {
  std::string config;
  harness::SweepFlags flags;
  int jobs = 0;
  std::string shard;
  bool resume = false;
  std::string check;  // a regression table
  std::optional<double> check_max_seconds;
  bool refresh = false;
  std::string root = ".";
  std::string output;
  bool quiet = false;
  bool progress = false;  // --progress
  bool skip_unreadable = false;  // --skip-unreadable
  // sweep merge
  std::vector<std::string> merge_dirs;
  std::string merge_output;
  bool merge_partial = false;  // --partial: runs missing from the merge are no failure
};

struct RecommendOptions {
  std::string model;
  harness::SweepFlags flags;
  double target = 0.0;
  int jobs = 1;
  bool json = false;
  bool quiet = false;
  bool progress = false;  // --progress
};

// The subcommands, added to the program's parser; run() runs the one that was parsed.
class HarnessCommands {
 public:
  explicit HarnessCommands(CLI::App& app);
  bool parsed() const;
  // Exit status: 0 done; 1 a regression check found moved rows, no m reached the target, or a
  // merge lacks runs of the sweep (without --partial); 2 bad usage or input (thrown as
  // InputError / std::invalid_argument); 130 or 143 when SIGINT or SIGTERM interrupted the runs
  // (every finished run is kept); 3 a forced end (interrupt.h).
  int run(const std::vector<std::string>& command_line, std::ostream& out, std::ostream& err);

 private:
  CLI::App* sweep_ = nullptr;
  CLI::App* merge_ = nullptr;
  CLI::App* recommend_ = nullptr;
  std::unique_ptr<SweepCommandOptions> sweep_options_;
  std::unique_ptr<RecommendOptions> recommend_options_;
};

int sweep_command(const SweepCommandOptions& options, const std::vector<std::string>& command_line, std::ostream& out,
                  std::ostream& err);
int sweep_merge_command(const SweepCommandOptions& options, std::ostream& out, std::ostream& err);
int recommend_command(const RecommendOptions& options, std::ostream& out, std::ostream& err);

}  // namespace holdfast::cli
