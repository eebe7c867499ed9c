// Regression checks: a committed table of reference runs (the columns of runs.csv; q1, q2 and
// elements are the expected values) is run again, and every row whose Q1 or Q2 moved by more
// than the tolerance (relative), or whose elements changed, is named.
#pragma once

#include "harness/run_row.h"
#include "harness/sweep.h"

#include <registry.h>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::harness {

struct CheckOptions {
  std::string table;
  std::string root = ".";  // the folder the table's model paths are relative to
  int jobs = 0;
  // Only the rows recorded as taking at most this many seconds (a fast subset for tests).
  std::optional<double> max_row_seconds;
  bool refresh = false;      // write the recomputed values back into the table
  double tolerance = 1e-9;   // relative, for q1 and q2
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const SweepProgress&)> on_progress;
};

struct CheckedRow {
  long line = 0;  // of the table
  RunRow expected, actual;
  std::vector<std::string> changes;  // "q1 0.0909600823 -> 0.0911 (relative 1.8e-03)", ...
};

struct CheckOutcome {
  std::size_t table_rows = 0;
  std::size_t checked = 0;
  std::vector<CheckedRow> moved;
  bool interrupted = false;
};

// Throws InputError(table, line, ...) for a table that cannot be read, a model that cannot be
// loaded or a solver or setting that does not exist, before any run starts.
CheckOutcome check_regression(const CheckOptions& options, const SolverList& solvers = solver_registry());

// "line 4 (datasets/pawn-1248.off m 7 mu 0.1 swap seed 1): q1 ... -> ...; elements ... -> ..."
std::string moved_text(const CheckedRow& row);

}  // namespace holdfast::harness
