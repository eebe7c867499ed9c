// The interface every solver implements (solvers live in solvers/<id>/, apart from the kernel).
#pragma once

#include "holdfast/problem.h"
#include "holdfast/result.h"
#include "holdfast/run_settings.h"
#include "holdfast/settings.h"
#include "holdfast/termination.h"

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// Called now and then by long solves: the fraction done (0..1, or < 0 when unknown) and a short
// line saying where the solve is.
using ProgressCallback = std::function<void(double fraction, const std::string& line)>;

// Every solver derives from Solver and, for the registry (solvers/registry.cpp), declares:
//   using Options = ...;                       // with static declaration() (see settings.h)
//   static constexpr const char* kId = "...";  // the stable id of --solver, CSV rows, reports
//   static constexpr const char* kSummary = "...";
//   static constexpr bool kDeterministic = ...;   // no random choice: every seed, same result
//   static std::vector<Limit> honoured_limits();  // the Termination limits it obeys
//   Solver(Options, RunSettings)
class Solver {
 public:
  explicit Solver(RunSettings run = {}) : run_(run) { run_.validate(); }
  virtual ~Solver() = default;
  virtual std::string name() const = 0;  // the registry id
  // The search, then what every result carries whichever solver made it: the chosen contacts'
  // poses (the element centres, unless the solver moved them).
  Result solve(const Problem& problem, const Termination& termination);
  // The options in effect, in declaration order, typed (see SettingsDeclaration::values).
  virtual SettingValues settings() const = 0;
  const RunSettings& run_settings() const { return run_; }

  void set_progress(ProgressCallback callback) { progress_ = std::move(callback); }

 protected:
  // What each solver implements. Sets `elements` (ascending) and, if its contacts are not the
  // elements' centres, `contacts`.
  virtual Result search(const Problem& problem, const Termination& termination) = 0;
  void report_progress(double fraction, const std::string& line) const {
    if (progress_) progress_(fraction, line);
  }

 private:
  RunSettings run_;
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

}  // namespace holdfast
