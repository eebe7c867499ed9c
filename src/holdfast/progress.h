// What a long solve reports as it goes: a typed event that each front end renders its own way
// (the command line's progress line, Python's callback, the page's progress bar).
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace holdfast {

struct Progress {
  std::string solver;           // registry id
  double done = 0.0;            // work done so far, in `unit`
  double total = 0.0;           // the work planned, in `unit`; 0 when not known
  std::string unit;             // "visits", "subsets", "evaluations"
  std::optional<double> best;   // the best set's score so far (Q1, or signed Q1 when not force closure)
  bool best_force_closure = false;
  long long evaluations = 0;    // since the solve began
  double seconds = 0.0;         // since the solve began
  std::string detail;           // what else the solver says ("2 of 3 starts done"), or empty

  // done / total in 0..1; negative when the total is not known.
  double fraction() const { return total > 0.0 ? (done < total ? done / total : 1.0) : -1.0; }
};

using ProgressCallback = std::function<void(const Progress&)>;

// One line for a person: "swap: 412 of 900 visits, 2 of 3 starts done, best Q1 0.0909601,
// 3.2 s, about 4 s left". The time left is said only once a tenth of the work is done.
std::string progress_line(const Progress& progress);

}  // namespace holdfast
