#include "holdfast/element_graph.h"

#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace holdfast {

HOLDFAST_DEFINE_ENUM_NAMES(DistanceKind, distance_kind, "distance",
                           {{DistanceKind::euclidean, "euclidean"}, {DistanceKind::discrete, "discrete"}})
HOLDFAST_DEFINE_ENUM_PARSER(DistanceKind, distance_kind)

ElementGraph::ElementGraph(const Model& model, Neighborhood neighborhood, DistanceKind kind)
    : adjacency_(model.adjacency(neighborhood)) {
  step_costs_.resize(adjacency_.neighbors.size(), 1.0);
  if (kind == DistanceKind::euclidean) {
    for (int e = 0; e < size(); ++e) {
      for (int k = adjacency_.offsets[e]; k < adjacency_.offsets[e + 1]; ++k) {
        step_costs_[k] = (model.centre(e) - model.centre(adjacency_.neighbors[k])).norm();
      }
    }
  }
}

std::vector<double> ElementGraph::distances_from(int source) const {
  std::vector<double> distances(size(), std::numeric_limits<double>::infinity());
  lower_distances(source, distances);
  return distances;
}

void ElementGraph::lower_distances(int source, std::vector<double>& nearest, std::vector<int>* lowered) const {
  // Dijkstra that only expands elements whose minimum it lowers: where the new source is not
  // closer, nothing beyond can get closer either (the old minimum obeys the triangle inequality).
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  nearest[source] = 0.0;
  if (lowered) lowered->push_back(source);
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [distance, e] = queue.top();
    queue.pop();
    if (distance > nearest[e]) continue;
    for (int k = adjacency_.offsets[e]; k < adjacency_.offsets[e + 1]; ++k) {
      const int next = adjacency_.neighbors[k];
      const double through = distance + step_costs_[k];
      if (through < nearest[next]) {
        nearest[next] = through;
        if (lowered) lowered->push_back(next);
        queue.emplace(through, next);
      }
    }
  }
}

}  // namespace holdfast
