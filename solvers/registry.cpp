#include "registry.h"

#include "anneal/anneal.h"
#include "exhaustive/exhaustive.h"
#include "polish/polish.h"
#include "swap/swap.h"

#include <stdexcept>

namespace holdfast {

const std::vector<SolverEntry>& solver_registry() {
  // One line per solver.
  static const std::vector<SolverEntry> entries = {
      solver_entry<SwapSolver>(),
      solver_entry<ExhaustiveSolver>(),
      solver_entry<PolishSolver>(),
      solver_entry<AnnealSolver>(),
  };
  return entries;
}

const SolverEntry& find_solver(const std::string& id) {
  std::vector<std::string> known;
  for (const auto& entry : solver_registry()) {
    if (entry.id == id) return entry;
    known.push_back(entry.id);
  }
  throw std::invalid_argument("unknown solver '" + id + "' (expected " + join_alternatives(known) + ")");
}

std::unique_ptr<Solver> make_solver(const std::string& id, const ParamMap& params, const RunSettings& run) {
  return find_solver(id).make(params, run);
}

}  // namespace holdfast
