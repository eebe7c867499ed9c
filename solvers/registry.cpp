#include "registry.h"

#include "exhaustive/exhaustive.h"
#include "swap/swap.h"

#include <stdexcept>

namespace holdfast {

const std::vector<SolverEntry>& solver_registry() {
  static const std::vector<SolverEntry> entries = {
      {"swap", "the paper's one-point swap heuristic (reference solver)", SwapOptions::setting_names(),
       [](const ParamMap& params) { return std::make_unique<SwapSolver>(SwapOptions::from_params(params)); }},
      {"exhaustive", "every m-subset of the candidates: the proved optimum", ExhaustiveOptions::setting_names(),
       [](const ParamMap& params) {
         return std::make_unique<ExhaustiveSolver>(ExhaustiveOptions::from_params(params));
       }},
  };
  return entries;
}

std::unique_ptr<Solver> make_solver(const std::string& id, const ParamMap& params) {
  std::string known;
  for (const auto& entry : solver_registry()) {
    if (entry.id == id) return entry.make(params);
    known += (known.empty() ? "" : ", ") + entry.id;
  }
  throw std::invalid_argument("unknown solver '" + id + "' (available: " + known + ")");
}

}  // namespace holdfast
