// Why a search stops: one struct of optional limits shared by every solver, checked by one
// function, so every main loop reads `while (!term.should_stop(state))`. The limits are one
// table (LimitTable): each entry names a limit (its flag), what it bounds and the status it stops
// with, and from that table come validation, the stop rule, messages, JSON, the command line's
// flags, the sweep's keys and the solvers' honoured-limit lists.
#pragma once

#include "holdfast/name_table.h"
#include "holdfast/settings.h"

#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <string_view>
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
  long long evaluations = 0;    // evaluations since the solve (or, in a walk's state, the walk) began
  double seconds = 0.0;         // since the solve began
};

// A limit, named by the flag that sets it (without "--"): the key of its LimitTable entry. The
// name is not owned: a string literal.
class Limit {
 public:
  constexpr explicit Limit(std::string_view name) : name_(name) {}
  std::string name() const { return std::string(name_); }
  friend constexpr bool operator==(Limit a, Limit b) { return a.name_ == b.name_; }
  friend constexpr bool operator!=(Limit a, Limit b) { return !(a == b); }

  // The production limits.
  static const Limit target, max_visits, max_stall, max_evaluations, time_limit;

 private:
  std::string_view name_;
};
inline constexpr Limit Limit::target{"target"};
inline constexpr Limit Limit::max_visits{"max-visited"};
inline constexpr Limit Limit::max_stall{"max-stall"};
inline constexpr Limit Limit::max_evaluations{"max-evaluations"};
inline constexpr Limit Limit::time_limit{"time-limit"};

// The names of the limits in effect, in table order: target, max-visited, max-stall,
// max-evaluations, time-limit (and those a ScopedLimitTable adds).
const NameTable<Limit>& limit_names();

struct Termination {
  std::optional<double> target_quality;    // stop once a force-closure set reaches it
  std::optional<long long> max_visits;     // per walk (each start of a multi-start search)
  std::optional<long long> max_stall;      // per walk
  std::optional<long long> max_evaluations;  // for the whole solve
  std::optional<double> time_limit;        // seconds, for the whole solve
  // Limits a table adds beyond the members above, by name: a test's fake one (ScopedLimitTable);
  // the production table adds none.
  std::map<std::string, SettingData> added;
  const std::atomic<bool>* cancel = nullptr;  // set to true from elsewhere to stop

  // The limits as settings, one per entry of the table in effect, named by its flag: what every
  // front end parses (the command line's flags, the Python module's keywords, the server's
  // keys, the sweep's keys) and lists.
  static const SettingsDeclaration<Termination>& declaration();

  // Throws std::invalid_argument naming a bad limit.
  void validate() const;

  // The limits that are set, in table order (the cancel flag is no limit: every solver honours it).
  std::vector<Limit> given_limits() const;

  // A limit met by `state`: the target and the walk's limits, then the budget; when several are
  // met at once, the first in Status's order. Empty to go on.
  std::optional<Status> should_stop(const SearchState& state) const;

  // Only the cancel flag and the limits that bound the whole solve (time, evaluations).
  std::optional<Status> budget_exhausted(long long evaluations, double seconds) const;
};

// What a limit bounds: a quantity of SearchState; a limit stops once it is reached (quality:
// once a force-closure set's measure reaches it).
enum class Quantity { quality, visits, stall, evaluations, seconds };
// For each walk of a search (should_stop), or for the whole solve (should_stop and
// budget_exhausted, which sees evaluations and seconds only).
enum class LimitScope { walk, solve };

// One entry of the limit table.
struct LimitDeclaration {
  Limit limit;
  SettingKind kind = SettingKind::integer;  // integer: a whole number >= 1; number: see `positive`
  std::string absent = "none";              // the word for not set, also its default
  std::string help = "";
  Quantity bounds = Quantity::evaluations;
  LimitScope scope = LimitScope::walk;
  Status stops_with = Status::evaluation_limit;
  bool positive = false;                    // a number: > 0 (else any finite number)
  // Refusals of a value built in code (validate()): an integer's "--NAME (what) must be >= 1,
  // got N" (empty: no parenthesis), a number's "--NAME: what".
  std::string what = "";
  // Where its value lives: a member of Termination, or Termination::added when both are null.
  std::optional<long long> Termination::*integer_member = nullptr;
  std::optional<double> Termination::*number_member = nullptr;

  std::string flag() const { return "--" + limit.name(); }
  // Its value in `termination` (int64 or double), empty when not set.
  std::optional<SettingData> value(const Termination& termination) const;
  void set(Termination& termination, std::optional<SettingData> value) const;
  // "--max-stall 40", as messages show it.
  std::string text(const Termination& termination) const;
  bool reached(const Termination& termination, const SearchState& state) const;
};

// The limits, in order, with what is derived from them once: the settings declaration and the
// names. Throws std::logic_error for an entry that is malformed (a repeated name, a member of
// the wrong kind, a limit of the whole solve that bounds neither evaluations nor seconds).
class LimitTable {
 public:
  explicit LimitTable(std::vector<LimitDeclaration> entries);
  const std::vector<LimitDeclaration>& entries() const { return entries_; }
  // Throws std::invalid_argument for a limit not in the table.
  const LimitDeclaration& entry(Limit limit) const;
  const SettingsDeclaration<Termination>& declaration() const { return declaration_; }
  const NameTable<Limit>& names() const { return names_; }

 private:
  std::vector<LimitDeclaration> entries_;
  SettingsDeclaration<Termination> declaration_;
  NameTable<Limit> names_;
};

// The five production limits.
const LimitTable& production_limit_table();
// The table in effect, which everything reads: the production one, or a ScopedLimitTable's.
const LimitTable& limit_table();

// For its lifetime, `table` is the table in effect: how a test adds a fake limit (an entry
// bound to Termination::added, over a copy of the production entries) and sees every front end
// take it. Not thread-safe: made before any run starts, on one thread; scopes nest.
class ScopedLimitTable {
 public:
  explicit ScopedLimitTable(std::vector<LimitDeclaration> entries);
  ~ScopedLimitTable();
  ScopedLimitTable(const ScopedLimitTable&) = delete;
  ScopedLimitTable& operator=(const ScopedLimitTable&) = delete;

 private:
  LimitTable table_;
  const LimitTable* previous_;
};

// The limits of the table in effect, in order, that bound each walk, with those of `also`: what
// a solver whose walks stop through should_stop honours (swap, with the budgets it shares).
std::vector<Limit> walk_limits_and(const std::vector<Limit>& also);

// Throws std::invalid_argument naming the first limit set in `termination` that `solver` does not
// honour: "--target does not apply to --solver exhaustive (it honours --time-limit and
// --max-evaluations)". The command line and the benchmark harness both check through it.
void require_honoured_limits(const Termination& termination, const std::string& solver,
                             const std::vector<Limit>& honoured);

}  // namespace holdfast
