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
  // Why the search stopped; not-run until a solver says, as Ceres's Summary starts as a failure.
  Status status = Status::not_run;
  std::string message;         // the same in words, with the limit that stopped it ("--max-visited 300 reached")
  long long evaluations = 0;        // exact evaluations (counted by Problem::evaluate)
  long long pruned = 0;             // sets ruled out by a bound, never evaluated
  long long bound_evaluations = 0;  // support-value bounds computed (support_bound.h)
  long long visits = 0;        // elements visited (walk-based solvers)
  // Evaluations that met a set the linf kernel cannot evaluate (Problem::evaluate), ranked below
  // every set that resists; the message says so when there are any.
  long long unevaluable = 0;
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

  // One line for every front end: "swap: Q1 0.09096008232, force closure, elements 18 78 89 141
  // 504 670 1030; exhausted after 900 visits, 322 evaluations, 0.39 s".
  std::string brief_report() const;
};

// Why a solve with `termination` stopped with `status`, in words.
std::string status_message(Status status, const Termination& termination);

}  // namespace holdfast
