// swap: the paper's one-point swap heuristic (Rosell, Suárez, Penalba; SPEC section 4).
//
// From each start, a sampling sequence over the candidates gives the initial set (its first m
// elements) and then, one by one, the element to try: it replaces the member whose normal-force
// wrench direction is closest to its own, and the swap is kept only if the quality strictly grows.
// Several starts run one after the other; the best result is kept and every start's is reported.
#pragma once

#include <holdfast/element_graph.h>
#include <holdfast/model.h>
#include <holdfast/sampling.h>
#include <holdfast/solver.h>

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

  // sampling, distance, neighborhood, starts.
  static const SettingsDeclaration<SwapOptions>& declaration();
  // Throws std::invalid_argument naming a bad value.
  void validate() const { declaration().validate(*this); }
};

class SwapSolver : public Solver {
 public:
  using Options = SwapOptions;
  static constexpr const char* kId = "swap";
  static constexpr const char* kSummary = "the paper's one-point swap heuristic (reference solver)";
  static constexpr bool kDeterministic = false;  // random starts and random sampling draw from the seed
  static std::vector<Limit> honoured_limits();

  // `run.threads` is kept for the starts to run in parallel; they run one after the other today.
  explicit SwapSolver(SwapOptions options = {}, RunSettings run = {});

  std::string name() const override { return kId; }
  // Throws std::invalid_argument for manual sampling without a candidate list.
  Result solve(const Problem& problem, const Termination& termination) override;
  SettingValues settings() const override { return SwapOptions::declaration().values(options_); }

  // The member of `set` that an incoming element replaces: the largest cosine between
  // normal-force wrench directions, ties to the lowest element id. Returns its position in `set`.
  static int member_to_replace(const Problem& problem, const std::vector<int>& set, int incoming);

 private:
  SwapOptions options_;
};

}  // namespace holdfast
