// swap: the paper's one-point swap heuristic (Rosell, Suárez, Penalba; SPEC section 4).
//
// From each start, a sampling sequence over the candidates gives the initial set (its first m
// elements) and then, one by one, the element to try: it replaces the member whose normal-force
// wrench direction is closest to its own, and the swap is kept only if the quality strictly grows.
// The starts run in parallel (one thread each, up to `threads`); the best result is kept and
// every start's is reported. Results do not depend on the number of threads: each start has its
// own share of the evaluation and time budgets, and the trace is merged as if the starts ran in
// lockstep (see solve()).
//
// Warm start (init): every walk may begin from a given set instead, its sequence then skipping
// the set's members; the walk is otherwise unchanged.
//
// Pruning: a trial set G - i + j is ruled out without an evaluation when its support-value bound
// (support_bound.h) along the current set's critical directions shows it cannot beat G; the
// chosen sets are exactly those of the plain search (prune = false).
#pragma once

#include <holdfast/declared_solver.h>
#include <holdfast/element_graph.h>
#include <holdfast/model.h>
#include <holdfast/sampling.h>

#include <cstdint>
#include <string>
#include <vector>

namespace holdfast {

struct SwapOptions {
  Sampling sampling = Sampling::deterministic;
  // The distance of farthest-point (deterministic) sampling; the other samplings measure none.
  DistanceKind distance = DistanceKind::euclidean;
  Neighborhood neighborhood = Neighborhood::extended;
  // Each "closest", "furthest", "random" or an element id. Not with manual sampling, whose
  // sequence is the candidate list itself (ignored there when set in code).
  std::vector<std::string> starts = {"closest", "furthest", "random"};
  bool prune = true;  // rule trial sets out by bounds before evaluating them
  // "sequence": each walk begins with the first m elements of its sampling sequence; or m element
  // ids ("3,17,42"): every walk begins with that set, and its sequence skips those elements.
  std::string init = "sequence";

  // sampling, distance, neighborhood, starts, prune, init.
  static const SettingsDeclaration<SwapOptions>& declaration();
  // Throws std::invalid_argument naming a bad value.
  void validate() const;
};

class SwapSolver : public DeclaredSolver<SwapSolver, SwapOptions> {
 public:
  static constexpr const char* kId = "swap";
  static constexpr const char* kSummary = "the paper's one-point swap heuristic (reference solver)";
  static constexpr bool kDeterministic = false;  // random starts and random sampling draw from the seed
  static std::vector<Limit> honoured_limits();

  // The starts run in parallel on `run.threads` threads (0 = every core).
  explicit SwapSolver(SwapOptions options = {}, RunSettings run = {}) : DeclaredSolver(std::move(options), run) {}

  // The member of `set` that an incoming element replaces: the largest cosine between
  // normal-force wrench directions, ties to the lowest element id. Returns its position in `set`.
  static int member_to_replace(const Problem& problem, const std::vector<int>& set, int incoming);

 protected:
  // Throws std::invalid_argument for manual sampling without a candidate list.
  Result search(const Problem& problem, const Termination& termination) override;
};

}  // namespace holdfast
