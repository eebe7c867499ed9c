// The interface every solver implements (solvers live in solvers/<id>/, apart from the kernel).
#pragma once

#include "holdfast/problem.h"
#include "holdfast/progress.h"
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
  // The Termination limits it obeys (its type's honoured_limits()): solve() refuses the others.
  virtual std::vector<Limit> limits() const = 0;
  // The frame every solver shares, around its search: the limits validated and checked against
  // those it honours (std::invalid_argument naming the first it does not), the clock, and what
  // every result carries whichever solver made it: the solver's id, the seed, the seconds and
  // the chosen contacts' poses (the element centres, unless the solver moved them).
  Result solve(const Problem& problem, const Termination& termination);
  // The options in effect, in declaration order, typed (see SettingsDeclaration::values).
  virtual SettingValues settings() const = 0;
  const RunSettings& run_settings() const { return run_; }

  void set_progress(ProgressCallback callback) { progress_ = std::move(callback); }

 protected:
  // What each solver implements. Sets `elements` (ascending) and, if its contacts are not the
  // elements' centres, `contacts`.
  virtual Result search(const Problem& problem, const Termination& termination) = 0;
  // Stamped with the solver's id before it reaches the callback.
  void report_progress(Progress progress) const {
    if (!progress_) return;
    progress.solver = name();
    progress_(progress);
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
