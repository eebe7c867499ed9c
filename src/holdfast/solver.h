// The interface every solver implements (solvers live in solvers/<id>/, apart from the kernel).
#pragma once

#include "holdfast/problem.h"
#include "holdfast/result.h"
#include "holdfast/termination.h"

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// Settings as name-value text: what a solver was built from, and what it lists in logs.
using ParamMap = std::map<std::string, std::string>;
using ParamList = std::vector<std::pair<std::string, std::string>>;

// Called now and then by long solves: the fraction done (0..1, or < 0 when unknown) and a short
// line saying where the solve is.
using ProgressCallback = std::function<void(double fraction, const std::string& line)>;

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;  // the registry id
  virtual Result solve(const Problem& problem, const Termination& termination) = 0;
  // The options in effect, in a stable order, for logs and reports.
  virtual ParamList settings() const = 0;

  void set_progress(ProgressCallback callback) { progress_ = std::move(callback); }

 protected:
  void report_progress(double fraction, const std::string& line) const {
    if (progress_) progress_(fraction, line);
  }

 private:
  ProgressCallback progress_;
};

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Reads "a,b,c" settings of a ParamMap with messages that name the setting.
std::string take_param(ParamMap& params, const std::string& name, const std::string& fallback);
long long parse_count_param(const std::string& name, const std::string& value);
std::uint64_t parse_seed_param(const std::string& value);
// Throws std::invalid_argument when `params` still holds settings `solver` does not take.
void reject_unknown_params(const ParamMap& params, const std::string& solver);

}  // namespace holdfast
