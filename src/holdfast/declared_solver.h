// The part of a solver that its declarations already say, said once for every solver.
#pragma once

#include "holdfast/solver.h"

#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// A solver's id, the limits it honours and its settings come from Derived::kId,
// Derived::honoured_limits() and Options::declaration(); the options are validated on
// construction (std::invalid_argument naming a bad value). Derived declares the rest that
// solver.h lists and implements search().
template <typename Derived, typename OptionsType>
class DeclaredSolver : public Solver {
 public:
  using Options = OptionsType;
  DeclaredSolver(Options options, RunSettings run) : Solver(run), options_(std::move(options)) { options_.validate(); }
  std::string name() const override { return Derived::kId; }
  std::vector<Limit> limits() const override { return Derived::honoured_limits(); }
  SettingValues settings() const override { return Options::declaration().values(options_); }

 protected:
  Options options_;
};

}  // namespace holdfast
