// Distances between elements: shortest paths over the adjacency graph (SPEC section 4), each
// step costing 1 (discrete) or the Euclidean distance between the two centres (euclidean).
#pragma once

#include "holdfast/enum_names.h"
#include "holdfast/model.h"

#include <string>
#include <vector>

namespace holdfast {

enum class DistanceKind { euclidean, discrete };
HOLDFAST_DECLARE_ENUM_NAMES(DistanceKind, distance_kind);

class ElementGraph {
 public:
  ElementGraph(const Model& model, Neighborhood neighborhood, DistanceKind kind);

  int size() const { return static_cast<int>(adjacency_.offsets.size()) - 1; }

  // Shortest-path distance from `source` to every element (infinity where unreachable).
  std::vector<double> distances_from(int source) const;

  // nearest[x] = min(nearest[x], distance(source, x)) for every x. Only the part of the graph
  // where the minimum changes is explored, which makes farthest-point sampling cheap. Every
  // element lowered is appended to `lowered` (when given), perhaps more than once.
  void lower_distances(int source, std::vector<double>& nearest, std::vector<int>* lowered = nullptr) const;

 private:
  Adjacency adjacency_;
  std::vector<double> step_costs_;  // parallel to adjacency_.neighbors
};

}  // namespace holdfast
