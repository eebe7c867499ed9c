// exhaustive: every m-subset of the candidates, the best by the problem's score (Q1 or Q2 among
// force-closure sets). Ties, within kQualityTolerance, go to the lexicographically smallest set,
// whatever the number of threads. The true optimum on small models, the yardstick for heuristics.
//
// Branch and bound (Q1): a swap result is the first incumbent; the subsets are searched depth
// first in rank order, in chunks of a fixed prefix, and a subtree is skipped when, along some
// stored direction, the largest support of its chosen contacts and of every later candidate
// (support_bound.h) cannot reach the best known score within the tie tolerance. So the
// optimum, ties and all, is that of the plain enumeration (prune = false). Each chunk improves
// its own best, so counts and results do not depend on the thread count. Under the L-infinity
// force norm the search enumerates every subset (no bound is kept for it).
#pragma once

#include <holdfast/declared_solver.h>

#include <cstdint>
#include <string>
#include <vector>

namespace holdfast {

struct ExhaustiveOptions {
  // Refuse problems with more subsets than this (they would run for hours).
  std::uint64_t max_subsets = 2'000'000;
  bool prune = true;  // branch and bound: subtrees that cannot reach the best known set are skipped

  // max-subsets, prune.
  static const SettingsDeclaration<ExhaustiveOptions>& declaration();
  // Throws std::invalid_argument naming a bad value.
  void validate() const { declaration().validate(*this); }
};

// C(n, k), saturated at UINT64_MAX.
std::uint64_t binomial(std::uint64_t n, std::uint64_t k);

class ExhaustiveSolver : public DeclaredSolver<ExhaustiveSolver, ExhaustiveOptions> {
 public:
  static constexpr const char* kId = "exhaustive";
  static constexpr const char* kSummary = "every m-subset of the candidates: the proved optimum";
  static constexpr bool kDeterministic = true;
  // A walk's limits (target, visits, stall) mean nothing to an enumeration.
  static std::vector<Limit> honoured_limits() { return {Limit::time_limit, Limit::max_evaluations}; }

  // Runs on `run.thread_count()` threads; the result does not depend on them.
  explicit ExhaustiveSolver(ExhaustiveOptions options = {}, RunSettings run = {})
      : DeclaredSolver(std::move(options), run) {}

 protected:
  // Throws std::invalid_argument when the number of subsets exceeds max_subsets, or for a limit
  // it does not honour.
  Result search(const Problem& problem, const Termination& termination) override;
};

}  // namespace holdfast
