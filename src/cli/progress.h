// A progress line on standard error, shown only on a terminal and only once a run has lasted
// more than a second; redrawn at most ten times a second and erased at the end.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace holdfast::cli {

class ProgressLine {
 public:
  // `enabled` false (not a terminal, or --quiet) makes every call a no-op.
  explicit ProgressLine(bool enabled);
  ~ProgressLine();
  void update(const std::string& line);
  void finish();

  static bool stderr_is_terminal();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace holdfast::cli
