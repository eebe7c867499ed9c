// The farthest-point sequence as it was before the max tree (one scan of every remaining
// candidate per element, O(n^2) per sequence): the reference the tree must match exactly, ties
// included (tests/test_farthest_point_reference.cpp), and the baseline it is timed against
// (bench/bench_kernel.cpp). Not for use in src/.
#pragma once

#include <holdfast/element_graph.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace holdfast::reference {

// Verbatim but for its name: a sorted vector of the remaining candidates, scanned twice per
// element (the largest distance, then the lowest id within 1e-12 relative of it).
class FarthestPointScan {
 public:
  FarthestPointScan(const ElementGraph& graph, std::vector<int> candidates, int start)
      : graph_(graph), remaining_(std::move(candidates)), nearest_(graph.size(), std::numeric_limits<double>::infinity()),
        start_(start) {
    std::sort(remaining_.begin(), remaining_.end());
  }

  int next() {
    if (remaining_.empty()) return -1;
    const int chosen = started_ ? argmax(remaining_, nearest_) : start_;
    started_ = true;
    remaining_.erase(std::lower_bound(remaining_.begin(), remaining_.end(), chosen));
    graph_.lower_distances(chosen, nearest_);
    return chosen;
  }

 private:
  static int argmax(const std::vector<int>& ids, const std::vector<double>& value_by_id) {
    double largest = -std::numeric_limits<double>::infinity();
    for (int id : ids) largest = std::max(largest, value_by_id[id]);
    const double threshold = std::isinf(largest) ? largest : largest - 1e-12 * std::max(std::abs(largest), 1e-300);
    int best = -1;
    for (int id : ids) {
      if (value_by_id[id] >= threshold && (best < 0 || id < best)) best = id;
    }
    return best;
  }

  const ElementGraph& graph_;
  std::vector<int> remaining_;
  std::vector<double> nearest_;
  int start_;
  bool started_ = false;
};

// Its first `count` elements.
inline std::vector<int> farthest_point_scan_order(const ElementGraph& graph, const std::vector<int>& candidates,
                                                  int start, int count) {
  FarthestPointScan sequence(graph, candidates, start);
  std::vector<int> order;
  order.reserve(count);
  for (int i = 0; i < count; ++i) order.push_back(sequence.next());
  return order;
}

}  // namespace holdfast::reference
