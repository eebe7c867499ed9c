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
// to those already in the sequence. Produced lazily: long sequences on big meshes are cheap
// when a search visits only part of them.
class FarthestPointSequence {
 public:
  FarthestPointSequence(const ElementGraph& graph, std::vector<int> candidates, int start);
  // The next element, or -1 once every candidate is in the sequence.
  int next();

 private:
  const ElementGraph& graph_;
  std::vector<int> remaining_;          // candidates not yet in the sequence, ascending
  std::vector<double> nearest_;         // distance to the sequence so far, by element id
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
