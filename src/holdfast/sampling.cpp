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

namespace {

// A leaf of the farthest-point tree once its candidate is in the sequence (or a padding leaf).
constexpr double kOutOfSequence = -std::numeric_limits<double>::infinity();

// The threshold of argmax_lowest_id: values at or above it tie with `largest`.
double tie_threshold(double largest) {
  return std::isinf(largest) ? largest : largest - kTieTolerance * std::max(std::abs(largest), 1e-300);
}

}  // namespace

int argmax_lowest_id(const std::vector<int>& ids, const std::vector<double>& value_by_id) {
  if (ids.empty()) return -1;
  double largest = -std::numeric_limits<double>::infinity();
  for (int id : ids) largest = std::max(largest, value_by_id[id]);
  const double threshold = tie_threshold(largest);
  int best = -1;
  for (int id : ids) {
    if (value_by_id[id] >= threshold && (best < 0 || id < best)) best = id;
  }
  return best;
}

FarthestPointSequence::FarthestPointSequence(const ElementGraph& graph, std::vector<int> candidates, int start)
    : graph_(graph),
      candidates_(std::move(candidates)),
      leaf_of_(graph.size(), -1),
      nearest_(graph.size(), std::numeric_limits<double>::infinity()),
      remaining_(candidates_.size()),
      start_(start) {
  std::sort(candidates_.begin(), candidates_.end());
  if (!std::binary_search(candidates_.begin(), candidates_.end(), start)) {
    throw std::invalid_argument("the start element " + std::to_string(start) + " is not a candidate");
  }
  const auto repeated = std::adjacent_find(candidates_.begin(), candidates_.end());
  if (repeated != candidates_.end()) {
    throw std::invalid_argument("candidate element " + std::to_string(*repeated) + " is repeated");
  }
  for (std::size_t i = 0; i < candidates_.size(); ++i) leaf_of_[candidates_[i]] = static_cast<int>(i);
  while (leaves_ < candidates_.size()) leaves_ *= 2;
  tree_.assign(2 * leaves_, kOutOfSequence);
  for (std::size_t i = 0; i < candidates_.size(); ++i) tree_[leaves_ + i] = nearest_[candidates_[i]];
  rebuild();
}

void FarthestPointSequence::rebuild() {
  for (std::size_t k = leaves_ - 1; k >= 1; --k) tree_[k] = std::max(tree_[2 * k], tree_[2 * k + 1]);
}

void FarthestPointSequence::set_leaf(int leaf, double value) {
  std::size_t k = leaves_ + static_cast<std::size_t>(leaf);
  tree_[k] = value;
  for (k /= 2; k >= 1; k /= 2) {
    const double updated = std::max(tree_[2 * k], tree_[2 * k + 1]);
    if (updated == tree_[k]) break;  // nothing above changes either
    tree_[k] = updated;
  }
}

int FarthestPointSequence::next() {
  if (remaining_ == 0) return -1;
  int chosen = start_;
  if (started_) {
    // The lowest id among the remaining candidates within the tie margin of the largest
    // distance, exactly as argmax_lowest_id picks it: the leftmost leaf at or above the
    // threshold (removed leaves hold -infinity, below any threshold).
    const double threshold = tie_threshold(tree_[1]);
    std::size_t k = 1;
    while (k < leaves_) k = tree_[2 * k] >= threshold ? 2 * k : 2 * k + 1;
    chosen = candidates_[k - leaves_];
  }
  started_ = true;
  --remaining_;
  set_leaf(leaf_of_[chosen], kOutOfSequence);
  lowered_.clear();
  graph_.lower_distances(chosen, nearest_, &lowered_);
  if (lowered_.size() >= candidates_.size() / 4) {  // a quarter or more change: rebuild, O(n)
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      if (tree_[leaves_ + i] != kOutOfSequence) tree_[leaves_ + i] = nearest_[candidates_[i]];
    }
    rebuild();
  } else {
    for (int e : lowered_) {
      const int leaf = leaf_of_[e];
      if (leaf < 0) continue;
      const double held = tree_[leaves_ + static_cast<std::size_t>(leaf)];
      if (held != kOutOfSequence && held != nearest_[e]) set_leaf(leaf, nearest_[e]);
    }
  }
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
