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
  DistanceKind distance = DistanceKind::euclidean;
  Neighborhood neighborhood = Neighborhood::extended;
  // Each "closest", "furthest", "random" or an element id. Ignored with manual sampling, whose
  // sequence is the candidate list itself.
  std::vector<std::string> starts = {"closest", "furthest", "random"};
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming a bad value.
  void validate() const;
  ParamList to_params() const;
  // Settings: sampling, distance, neighborhood, starts (comma-separated), seed.
  static SwapOptions from_params(const ParamMap& params);
  static std::vector<std::string> setting_names();
};

class SwapSolver : public Solver {
 public:
  explicit SwapSolver(SwapOptions options = {});

  std::string name() const override { return "swap"; }
  Result solve(const Problem& problem, const Termination& termination) override;
  ParamList settings() const override { return options_.to_params(); }

  // The member of `set` that an incoming element replaces: the largest cosine between
  // normal-force wrench directions, ties to the lowest element id. Returns its position in `set`.
  static int member_to_replace(const Problem& problem, const std::vector<int>& set, int incoming);

 private:
  SwapOptions options_;
};

}  // namespace holdfast
