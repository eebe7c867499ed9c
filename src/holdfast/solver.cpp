#include "holdfast/solver.h"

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
  Result result = search(problem, termination);
  result.solver = name();
  result.seed = run_.seed;
  result.seconds = clock.seconds();
  if (result.message.empty()) result.message = status_message(result.status, termination);
  add_element_contacts(problem, result);
  for (auto& run : result.runs) add_element_contacts(problem, run);
  return result;
}

}  // namespace holdfast
