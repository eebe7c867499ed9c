// Progress on standard error, once a run has lasted more than a second: on a terminal one line
// redrawn at most ten times a second and erased at the end; elsewhere (a Slurm log, a pipe)
// nothing unless asked for (--progress), and then a line of its own every kLogSeconds.
#pragma once

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace holdfast::cli {

constexpr int kLogSeconds = 10;
// The help of --progress.
std::string progress_flag_help();

class ProgressLine {
 public:
  enum class Mode { off, redrawn, logged };
  // off under --quiet; redrawn when `out` is standard error and that is a terminal; logged with
  // --progress otherwise (a Slurm log, a pipe, a test's stream), else off.
  static Mode mode(bool quiet, bool forced, const std::ostream& out);
  // Writes to `out`: standard error (std::cerr) in the program, a test's stream in a test.
  ProgressLine(Mode mode, std::ostream& out);
  ~ProgressLine();
  void update(const std::string& line);
  void finish();

  static bool stderr_is_terminal();

 private:
  Mode mode_;
  std::ostream& out_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace holdfast::cli
