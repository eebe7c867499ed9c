#include "progress.h"

#include <unistd.h>

#include <iostream>
#include <string>

namespace holdfast::cli {

std::string progress_flag_help() {
  return "a line of progress every " + std::to_string(kLogSeconds) +
         " s on standard error also when it is not a terminal (a Slurm log, a pipe)";
}

ProgressLine::Mode ProgressLine::mode(bool quiet, bool forced, const std::ostream& out) {
  if (quiet) return Mode::off;
  if (&out == &std::cerr && stderr_is_terminal()) return Mode::redrawn;
  return forced ? Mode::logged : Mode::off;
}

ProgressLine::ProgressLine(Mode mode, std::ostream& out)
    : mode_(mode), out_(out), start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

bool ProgressLine::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressLine::update(const std::string& line) {
  if (mode_ == Mode::off) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const auto interval = mode_ == Mode::redrawn ? std::chrono::milliseconds(100) : std::chrono::seconds(kLogSeconds);
  if (now - start_ < std::chrono::seconds(1) || (shown_ && now - last_ < interval)) return;
  last_ = now;
  shown_ = true;
  if (mode_ == Mode::redrawn) {
    out_ << "\r\033[K" << line << std::flush;
  } else {
    out_ << "holdfast: " << line << std::endl;
  }
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (shown_ && mode_ == Mode::redrawn) out_ << "\r\033[K" << std::flush;
  shown_ = false;
}

}  // namespace holdfast::cli
