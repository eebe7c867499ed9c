// The table of solvers by stable id: the ids used on the command line, in every CSV row and in
// every report. An explicit list, no static-initialiser registration.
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
  std::vector<std::string> settings;  // the ParamMap names the solver takes
  std::function<std::unique_ptr<Solver>(const ParamMap&)> make;
};

const std::vector<SolverEntry>& solver_registry();

// Builds solver `id` from `params`; throws std::invalid_argument for an unknown id or setting.
std::unique_ptr<Solver> make_solver(const std::string& id, const ParamMap& params);

}  // namespace holdfast
