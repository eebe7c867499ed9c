// Where an annealing move may go: a replacement for one member of the current set, drawn from the
// member's neighbourhood on the element graph (shortest paths over neighbouring elements, as the
// swap's distances) or from anywhere among the candidates. Only candidates are ever drawn.
#pragma once

#include <holdfast/element_graph.h>
#include <holdfast/model.h>
#include <holdfast/random.h>

#include <unordered_map>
#include <utility>
#include <vector>

namespace holdfast {

class ReplacementDraw {
 public:
  ReplacementDraw(const Model& model, Neighborhood neighborhood, DistanceKind distance,
                  const std::vector<int>& candidates);

  // The largest shortest-path distance from `element` to an element it reaches.
  double eccentricity(int element) const;

  // A candidate outside the set (`in_set` by element id) within graph distance `radius` of
  // `member`, uniformly among those; when fewer than `fewest` are that close, uniformly among the
  // `fewest` nearest (ties to the lower ids), so that a cold chain still has a choice; -1 when no
  // candidate outside the set is reachable from `member`.
  int near(int member, double radius, int fewest, const std::vector<char>& in_set, Rng& rng);

  // A candidate outside the set of `set_size` candidates, uniformly; -1 when every candidate is in it.
  int anywhere(const std::vector<char>& in_set, int set_size, Rng& rng) const;

 private:
  // Rows of candidates by distance kept at most (each one per candidate): enough for the members
  // of a set and those that left it lately, bounded for large models.
  static constexpr std::size_t kOrdersKept = 64;

  // The candidates reachable from `member`, by (distance, id), with their distances.
  const std::vector<std::pair<double, int>>& order_from(int member);

  ElementGraph graph_;  // the swap's distances: each step 1, or the distance between centres
  std::vector<int> candidates_;
  std::vector<int> found_;  // scratch of near(), kept between draws
  std::unordered_map<int, std::vector<std::pair<double, int>>> orders_;  // by member
};

}  // namespace holdfast
