#include "holdfast/solver.h"

#include <string>

namespace holdfast {
namespace {

void add_element_contacts(const Problem& problem, Result& result) {
  result.dimension = problem.model().dimension();
  if (!result.contacts.empty()) return;
  for (int element : result.elements) {
    result.contacts.push_back({problem.model().centre(element), problem.model().inward_normal(element), element});
  }
}

}  // namespace

Result Solver::solve(const Problem& problem, const Termination& termination) {
  termination.validate();
  require_honoured_limits(termination, name(), limits());
  const Stopwatch clock;
  const long long unevaluable_before = problem.unevaluable_sets();
  Result result = search(problem, termination);
  result.solver = name();
  result.seed = run_.seed;
  result.seconds = clock.seconds();
  if (result.message.empty()) {
    const bool no_set = result.elements.empty() && result.contacts.empty();
    result.message = no_set && result.status == Status::cancelled ? "cancelled before any set was evaluated"
                                                                  : status_message(result.status, termination);
  }
  result.unevaluable = problem.unevaluable_sets() - unevaluable_before;
  if (result.unevaluable > 0) {
    result.message += "; " + std::to_string(result.unevaluable) +
                      (result.unevaluable == 1 ? " evaluation" : " evaluations") +
                      " met a nearly flat set beyond the linf kernel, ranked below every set whose Q1 is known";
  }
  add_element_contacts(problem, result);
  for (auto& run : result.runs) add_element_contacts(problem, run);
  return result;
}

}  // namespace holdfast
