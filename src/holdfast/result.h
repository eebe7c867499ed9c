// What a solver returns: the chosen set, its quality, why the search stopped, what it cost, and
// the trace of improvements (the quality-versus-time curve).
#pragma once

#include "holdfast/contact.h"
#include "holdfast/quality.h"
#include "holdfast/termination.h"

#include <cstdint>
#include <string>
#include <vector>

namespace holdfast {

// One improvement of the best set.
struct TracePoint {
  double seconds = 0.0;        // since the solve began
  long long evaluations = 0;   // since the solve began
  bool force_closure = false;
  double value = 0.0;          // the score's value (see Problem::score)
};

struct Result {
  std::string solver;          // registry id
  std::vector<int> elements;   // the chosen elements, ascending
  // The chosen contacts in model coordinates (point, inward normal, host element), in the order
  // of `elements`: their centres for a discrete solver.
  std::vector<Contact> contacts;
  int dimension = 3;           // of the model: contacts print 2 or 3 coordinates
  Quality quality;             // every measure of `elements`
  Status status = Status::exhausted;
  long long evaluations = 0;        // exact evaluations (counted by Problem::evaluate)
  long long pruned = 0;             // sets ruled out by a bound, never evaluated
  long long bound_evaluations = 0;  // support-value bounds computed (support_bound.h)
  long long visits = 0;        // elements visited (walk-based solvers)
  // Which elements the search visited, ascending, for pictures: a walk-based solver's visits
  // (swap: the union over its walks). Empty when the solver does not record them; exhaustive
  // enumerates subsets of every candidate and visits none in this sense.
  std::vector<int> visited_elements;
  double seconds = 0.0;
  std::uint64_t seed = 0;
  std::string start;           // how the walk began: closest, furthest, random, an id, manual
  int start_element = -1;      // the element it began from (-1 when there is none)
  std::vector<TracePoint> trace;
  std::vector<Result> runs;    // one per start, for multi-start solvers
};

}  // namespace holdfast
