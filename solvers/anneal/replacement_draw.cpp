#include "anneal/replacement_draw.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace holdfast {

ReplacementDraw::ReplacementDraw(const Model& model, Neighborhood neighborhood, DistanceKind distance,
                                 const std::vector<int>& candidates)
    : graph_(model, neighborhood, distance), candidates_(candidates) {}

double ReplacementDraw::eccentricity(int element) const {
  double farthest = 0.0;
  for (double d : graph_.distances_from(element)) {
    if (std::isfinite(d)) farthest = std::max(farthest, d);
  }
  return farthest;
}

const std::vector<std::pair<double, int>>& ReplacementDraw::order_from(int member) {
  const auto known = orders_.find(member);
  if (known != orders_.end()) return known->second;
  if (orders_.size() >= kOrdersKept) orders_.clear();  // the rows are a cache: any row can be rebuilt
  // Sorted by (distance, id), the row serves every radius: a search stopped at any radius finds
  // the prefix of it.
  const std::vector<double> distances = graph_.distances_from(member);
  std::vector<std::pair<double, int>>& order = orders_[member];
  for (int id : candidates_) {
    if (std::isfinite(distances[id])) order.emplace_back(distances[id], id);
  }
  std::sort(order.begin(), order.end());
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
