#include "anneal/replacement_draw.h"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace holdfast {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

}  // namespace

ReplacementDraw::ReplacementDraw(const Model& model, Neighborhood neighborhood, DistanceKind distance,
                                 const std::vector<int>& candidates)
    : adjacency_(model.adjacency(neighborhood)),
      step_costs_(adjacency_.neighbors.size(), 1.0),
      candidates_(candidates),
      is_candidate_(model.element_count(), 0),
      distance_(model.element_count(), kUnreached) {
  // The same step costs as the swap's distances (ElementGraph): 1, or the distance between centres.
  if (distance == DistanceKind::euclidean) {
    for (int e = 0; e < model.element_count(); ++e) {
      for (int k = adjacency_.offsets[e]; k < adjacency_.offsets[e + 1]; ++k) {
        step_costs_[k] = (model.centre(e) - model.centre(adjacency_.neighbors[k])).norm();
      }
    }
  }
  for (int id : candidates_) is_candidate_[id] = 1;
}

void ReplacementDraw::forget_distances() {
  for (int e : touched_) distance_[e] = kUnreached;
  touched_.clear();
}

double ReplacementDraw::eccentricity(int element) {
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance_[element] = 0.0;
  touched_.push_back(element);
  queue.emplace(0.0, element);
  double farthest = 0.0;
  while (!queue.empty()) {
    const auto [d, e] = queue.top();
    queue.pop();
    if (d > distance_[e]) continue;
    farthest = d;
    for (int k = adjacency_.offsets[e]; k < adjacency_.offsets[e + 1]; ++k) {
      const int next = adjacency_.neighbors[k];
      if (d + step_costs_[k] < distance_[next]) {
        if (distance_[next] == kUnreached) touched_.push_back(next);
        distance_[next] = d + step_costs_[k];
        queue.emplace(distance_[next], next);
      }
    }
  }
  forget_distances();
  return farthest;
}

const std::vector<std::pair<double, int>>& ReplacementDraw::order_from(int member) {
  const auto known = orders_.find(member);
  if (known != orders_.end()) return known->second;
  if (orders_.size() >= kOrdersKept) orders_.clear();  // the rows are a cache: any row can be rebuilt
  // Dijkstra from the member over the whole graph; elements pop in order of (distance, id), the
  // order a search stopped at any radius pops them in, so the row serves every radius.
  std::vector<std::pair<double, int>>& order = orders_[member];
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance_[member] = 0.0;
  touched_.push_back(member);
  queue.emplace(0.0, member);
  while (!queue.empty()) {
    const auto [d, e] = queue.top();
    queue.pop();
    if (d > distance_[e]) continue;
    if (is_candidate_[e]) order.emplace_back(d, e);
    for (int k = adjacency_.offsets[e]; k < adjacency_.offsets[e + 1]; ++k) {
      const int next = adjacency_.neighbors[k];
      if (d + step_costs_[k] < distance_[next]) {
        if (distance_[next] == kUnreached) touched_.push_back(next);
        distance_[next] = d + step_costs_[k];
        queue.emplace(distance_[next], next);
      }
    }
  }
  forget_distances();
  return order;
}

int ReplacementDraw::near(int member, double radius, int fewest, const std::vector<char>& in_set, Rng& rng) {
  // The candidates by (distance, id) from the member, as far as the radius, or the nearest
  // `fewest` eligible ones when the radius holds fewer: the same on every platform.
  found_.clear();
  for (const auto& [d, e] : order_from(member)) {
    if (d > radius && static_cast<int>(found_.size()) >= fewest) break;
    if (!in_set[e]) found_.push_back(e);
  }
  if (found_.empty()) return -1;
  return found_[rng.below(found_.size())];
}

int ReplacementDraw::anywhere(const std::vector<char>& in_set, int set_size, Rng& rng) const {
  const std::size_t outside = candidates_.size() - static_cast<std::size_t>(set_size);
  if (outside == 0) return -1;
  // Rejection is cheap while the set is a small part of the candidates; otherwise count through.
  if (outside * 4 >= candidates_.size()) {
    for (;;) {
      const int id = candidates_[rng.below(candidates_.size())];
      if (!in_set[id]) return id;
    }
  }
  std::uint64_t pick = rng.below(outside);
  for (int id : candidates_) {
    if (in_set[id]) continue;
    if (pick-- == 0) return id;
  }
  return -1;
}

}  // namespace holdfast
