#include "holdfast/sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holdfast {

const NameTable<Sampling>& sampling_names() {
  static const NameTable<Sampling> names(
      "sampling", {{Sampling::deterministic, "deterministic"}, {Sampling::random, "random"}, {Sampling::manual, "manual"}});
  return names;
}

std::string to_string(Sampling sampling) { return sampling_names().to_string(sampling); }
Sampling sampling_from_string(const std::string& name) { return sampling_names().from_string(name); }

int argmax_lowest_id(const std::vector<int>& ids, const std::vector<double>& value_by_id) {
  if (ids.empty()) return -1;
  double largest = -std::numeric_limits<double>::infinity();
  for (int id : ids) largest = std::max(largest, value_by_id[id]);
  const double threshold =
      std::isinf(largest) ? largest : largest - kTieTolerance * std::max(std::abs(largest), 1e-300);
  int best = -1;
  for (int id : ids) {
    if (value_by_id[id] >= threshold && (best < 0 || id < best)) best = id;
  }
  return best;
}

FarthestPointSequence::FarthestPointSequence(const ElementGraph& graph, std::vector<int> candidates, int start)
    : graph_(graph),
      remaining_(std::move(candidates)),
      nearest_(graph.size(), std::numeric_limits<double>::infinity()),
      start_(start) {
  std::sort(remaining_.begin(), remaining_.end());
  if (!std::binary_search(remaining_.begin(), remaining_.end(), start)) {
    throw std::invalid_argument("the start element " + std::to_string(start) + " is not a candidate");
  }
}

int FarthestPointSequence::next() {
  if (remaining_.empty()) return -1;
  const int chosen = started_ ? argmax_lowest_id(remaining_, nearest_) : start_;
  started_ = true;
  remaining_.erase(std::lower_bound(remaining_.begin(), remaining_.end(), chosen));
  graph_.lower_distances(chosen, nearest_);
  return chosen;
}

std::vector<int> farthest_point_order(const ElementGraph& graph, const std::vector<int>& candidates, int start,
                                      int count) {
  FarthestPointSequence sequence(graph, candidates, start);
  const int n = count < 0 ? static_cast<int>(candidates.size()) : std::min<int>(count, candidates.size());
  std::vector<int> order;
  order.reserve(n);
  while (static_cast<int>(order.size()) < n) order.push_back(sequence.next());
  return order;
}

std::vector<int> random_order(const std::vector<int>& candidates, int start, Rng& rng) {
  std::vector<int> rest;
  rest.reserve(candidates.size());
  for (int id : candidates) {
    if (id != start) rest.push_back(id);
  }
  if (rest.size() + 1 != candidates.size()) {
    throw std::invalid_argument("the start element " + std::to_string(start) + " is not a candidate");
  }
  std::sort(rest.begin(), rest.end());  // the order given must not matter, only the seed
  rng.shuffle(rest);
  rest.insert(rest.begin(), start);
  return rest;
}

namespace {

std::vector<double> distances_to(const Model& model, const Eigen::Vector3d& point, double sign) {
  std::vector<double> values(model.element_count());
  for (int e = 0; e < model.element_count(); ++e) values[e] = sign * (model.centre(e) - point).norm();
  return values;
}

}  // namespace

int closest_element(const Model& model, const std::vector<int>& candidates, const Eigen::Vector3d& point) {
  // Closest = largest negated distance; the tie margin is relative, so it works either way.
  return argmax_lowest_id(candidates, distances_to(model, point, -1.0));
}

int furthest_element(const Model& model, const std::vector<int>& candidates, const Eigen::Vector3d& point) {
  return argmax_lowest_id(candidates, distances_to(model, point, 1.0));
}

}  // namespace holdfast
