// Why a search stops: one struct of optional limits shared by every solver, checked by one
// function, so every main loop reads `while (!term.should_stop(state))`.
#pragma once

#include "holdfast/name_table.h"
#include "holdfast/settings.h"

#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace holdfast {

enum class Status {
  exhausted,         // every candidate (or the whole sequence) was visited
  target_reached,    // the target quality was reached
  stalled,           // the allowed number of visits without improvement passed
  visit_limit,       // the allowed number of visited elements was reached
  time_limit,
  evaluation_limit,
  proved_optimal,    // exhaustive search: no better set exists
  cancelled,
  skipped,           // one start of a multi-start search that never ran: the budget was spent
  not_run,           // no search made this result (a Result before a solve, a given start)
};

const NameTable<Status>& status_names();
std::string to_string(Status status);

// What a solver reports about its run so far.
struct SearchState {
  bool best_force_closure = false;
  double best_measure = 0.0;    // the measure (Q1 or Q2) of the best set, when force closure
  long long visits = 0;         // elements visited by the current walk, the initial ones included
  long long stall = 0;          // visits since the last improvement
  long long evaluations = 0;    // evaluations since the solve began
  double seconds = 0.0;         // since the solve began
};

// The limits of a Termination, each named by the flag that sets it. Every solver declares which
// it honours, and a limit it does not honour is refused rather than silently ignored.
enum class Limit { target, max_visits, max_stall, max_evaluations, time_limit };
const NameTable<Limit>& limit_names();  // target, max-visited, max-stall, max-evaluations, time-limit

struct Termination {
  std::optional<double> target_quality;    // stop once a force-closure set reaches it
  std::optional<long long> max_visits;     // per walk (each start of a multi-start search)
  std::optional<long long> max_stall;      // per walk
  std::optional<long long> max_evaluations;  // for the whole solve
  std::optional<double> time_limit;        // seconds, for the whole solve
  const std::atomic<bool>* cancel = nullptr;  // set to true from elsewhere to stop

  // The limits as settings, one per Limit, named by its flag: what every front end parses
  // (the command line's flags, the Python module's keywords, the server's keys) and lists.
  static const SettingsDeclaration<Termination>& declaration();

  // Throws std::invalid_argument naming a bad limit.
  void validate() const;

  // The limits that are set, in the order of Limit (the cancel flag is no limit: every solver
  // honours it).
  std::vector<Limit> given_limits() const;

  // The first limit that `state` meets (the target, then the walk's limits, then the budget);
  // empty to go on.
  std::optional<Status> should_stop(const SearchState& state) const;

  // Only the limits that bound the whole solve (time, evaluations, cancel).
  std::optional<Status> budget_exhausted(long long evaluations, double seconds) const;
};

// Throws std::invalid_argument naming the first limit set in `termination` that `solver` does not
// honour: "--target does not apply to --solver exhaustive (it honours --time-limit and
// --max-evaluations)". The command line and the benchmark harness both check through it.
void require_honoured_limits(const Termination& termination, const std::string& solver,
                             const std::vector<Limit>& honoured);

}  // namespace holdfast
