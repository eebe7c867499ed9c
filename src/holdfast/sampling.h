// Sampling sequences over candidate elements (SPEC section 4, step 1) and the named starts.
#pragma once

#include "holdfast/element_graph.h"
#include "holdfast/model.h"
#include "holdfast/name_table.h"
#include "holdfast/random.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace holdfast {

// Relative margin within which two distances (or cosines) count as tied; ties go to the lowest
// element id. Rounding must not decide between elements that symmetry makes equal.
constexpr double kTieTolerance = 1e-12;

enum class Sampling { deterministic, random, manual };
const NameTable<Sampling>& sampling_names();
std::string to_string(Sampling sampling);
Sampling sampling_from_string(const std::string& name);  // throws std::invalid_argument

// Among `ids`, the one whose value[id] is largest; values within kTieTolerance of the largest
// are tied and the lowest id wins. -1 when `ids` is empty.
int argmax_lowest_id(const std::vector<int>& ids, const std::vector<double>& value_by_id);

// Deterministic sampling: `start` first, then each next candidate maximises its graph distance
// to those already in the sequence (the choice of argmax_lowest_id over the remaining
// candidates, ties included). Produced lazily: long sequences on big meshes are cheap when a
// search visits only part of them. O(log n) per element plus the distance updates, which touch
// only the elements whose distance falls.
class FarthestPointSequence {
 public:
  // Throws std::invalid_argument when `start` is not a candidate or a candidate is repeated.
  FarthestPointSequence(const ElementGraph& graph, std::vector<int> candidates, int start);
  // The next element, or -1 once every candidate is in the sequence.
  int next();

 private:
  void set_leaf(int leaf, double value);
  void rebuild();

  const ElementGraph& graph_;
  std::vector<int> candidates_;  // ascending; candidate i is leaf i of tree_
  std::vector<int> leaf_of_;     // by element id: its leaf, -1 for an element that is no candidate
  std::size_t leaves_ = 1;       // a power of two >= the candidate count
  // Max tree: node k covers nodes 2k and 2k + 1, leaf i is node leaves_ + i and holds the
  // candidate's distance, -infinity once it is in the sequence (or for padding).
  std::vector<double> tree_;
  std::vector<double> nearest_;  // distance to the sequence so far, by element id
  std::vector<int> lowered_;     // elements whose distance the last update lowered
  std::size_t remaining_;
  int start_;
  bool started_ = false;
};

// The whole deterministic sequence (or its first `count` elements).
std::vector<int> farthest_point_order(const ElementGraph& graph, const std::vector<int>& candidates, int start,
                                      int count = -1);

// Random sampling: `start` first, then the other candidates in a seeded uniform random order.
std::vector<int> random_order(const std::vector<int>& candidates, int start, Rng& rng);

// The candidate whose centre is closest to (furthest from) `point`; ties to the lowest id.
int closest_element(const Model& model, const std::vector<int>& candidates, const Eigen::Vector3d& point);
int furthest_element(const Model& model, const std::vector<int>& candidates, const Eigen::Vector3d& point);

}  // namespace holdfast
