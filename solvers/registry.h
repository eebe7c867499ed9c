// The table of solvers by stable id: the ids used on the command line, in every CSV row and in
// every report. An explicit list, no static-initialiser registration; each entry is derived from
// the solver's own type (see the traits listed in holdfast/solver.h).
#pragma once

#include <holdfast/solver.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace holdfast {

struct SolverEntry {
  std::string id;
  std::string summary;
  std::vector<Setting> settings;  // declared, in order, with the defaults of its Options
  // The limits it honours (its type's honoured_limits()), read when asked: a solver may honour
  // limits of the table in effect (walk_limits_and), which a ScopedLimitTable changes.
  std::function<std::vector<Limit>()> honours;
  bool deterministic = false;  // no random choice: every seed gives the same result
  // Throws std::invalid_argument naming a setting that is bad or not declared.
  std::function<std::unique_ptr<Solver>(const ParamMap&, const RunSettings&)> make;

  std::vector<Limit> honoured_limits() const { return honours ? honours() : std::vector<Limit>{}; }
  // Throws std::invalid_argument for a limit of `termination` this solver does not honour.
  void require_honoured(const Termination& termination) const {
    require_honoured_limits(termination, id, honoured_limits());
  }
};

// The entry of solver type S, read from its traits.
template <typename S>
SolverEntry solver_entry() {
  using Options = typename S::Options;
  return {S::kId, S::kSummary, Options::declaration().settings(), &S::honoured_limits, S::kDeterministic,
          [](const ParamMap& params, const RunSettings& run) -> std::unique_ptr<Solver> {
            return std::make_unique<S>(Options::declaration().parse(params, std::string("--solver ") + S::kId), run);
          }};
}

const std::vector<SolverEntry>& solver_registry();

// The entry of `id`; throws std::invalid_argument naming the known ids.
const SolverEntry& find_solver(const std::string& id);

// Builds solver `id` from `params`; throws std::invalid_argument for an unknown id or setting.
std::unique_ptr<Solver> make_solver(const std::string& id, const ParamMap& params, const RunSettings& run = {});

}  // namespace holdfast
