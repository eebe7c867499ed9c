// The farthest-point sequence (a max tree, O(log n) per element) against the algorithm it
// replaced (reference_farthest_point.h): every remaining candidate scanned for each element, ties
// within kTieTolerance relative to the lowest id. The orders must be identical, ties included.
#include "reference_farthest_point.h"
#include "test_support.h"

#include <holdfast/element_graph.h>
#include <holdfast/model_io.h>
#include <holdfast/sampling.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

using namespace holdfast;

namespace {

std::vector<int> reference_order(const ElementGraph& graph, const std::vector<int>& candidates, int start, int count) {
  return reference::farthest_point_scan_order(graph, candidates, start, count);
}

std::vector<int> all_elements(const Model& model) {
  std::vector<int> ids(model.element_count());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

// The first position where the orders differ, for the failure message (-1: none).
long first_difference(const std::vector<int>& a, const std::vector<int>& b) {
  const auto [i, j] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  return i == a.end() && j == b.end() ? -1 : static_cast<long>(i - a.begin());
}

// Both orders of `count` elements (every candidate when -1) under every neighbourhood and
// distance, from each start; returns how many orders were compared.
int expect_same_orders(const Model& model, const std::vector<int>& candidates, const std::vector<int>& starts,
                       const std::string& name, int count = -1) {
  int compared = 0;
  for (auto neighborhood : {Neighborhood::standard, Neighborhood::extended}) {
    for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
      const ElementGraph graph(model, neighborhood, kind);
      for (int start : starts) {
        const int n = count < 0 ? static_cast<int>(candidates.size()) : count;
        const auto order = farthest_point_order(graph, candidates, start, n);
        const auto reference = reference_order(graph, candidates, start, n);
        EXPECT_EQ(first_difference(order, reference), -1)
            << name << ", " << to_string(neighborhood) << ", " << to_string(kind) << ", start " << start;
        ++compared;
      }
    }
  }
  return compared;
}

}  // namespace

TEST(FarthestPointReference, EveryBundledModelEveryStartKind) {
  int models = 0;
  for (const auto& file : test::list_dir(test::dataset(""))) {
    const bool contour = file.size() > 3 && file.compare(file.size() - 3, 3, ".xy") == 0;
    const bool mesh = file.size() > 4 && file.compare(file.size() - 4, 4, ".off") == 0;
    if (!contour && !mesh) continue;
    const Model model = load_model(test::dataset(file));
    const int n = model.element_count();
    expect_same_orders(model, all_elements(model), {0, n / 3, n - 1}, file);
    ++models;
  }
  EXPECT_EQ(models, 14);  // every .xy (6) and .off (8) of datasets/
}

// The paper's pawn refined once (4,992 triangles), over a seeded half of its elements: the
// elements that are not candidates still carry distances, but none of them is ever chosen.
TEST(FarthestPointReference, CandidateSubsetOfTheRefinedPawn) {
  const Model pawn = refine(load_model(test::dataset("pawn-1248.off")), 1);
  std::vector<int> candidates = all_elements(pawn);
  Rng rng(20);
  rng.shuffle(candidates);
  candidates.resize(candidates.size() / 2);
  EXPECT_EQ(expect_same_orders(pawn, candidates, {candidates[0], candidates[1]}, "pawn-1248 refined once"), 8);
}

// A scanned mesh (20,088 triangles): the whole sequence, both distances, two starts.
TEST(FarthestPointReference, RockerArmWholeSequence) {
  const std::string path = test::shared_mesh("rocker-arm.obj");
  if (path.empty()) GTEST_SKIP() << "no shared meshes";
  const Model arm = load_model(path);
  ASSERT_EQ(arm.element_count(), 20088);
  const int n = arm.element_count();
  for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
    const ElementGraph graph(arm, Neighborhood::extended, kind);  // the search's default neighbours
    for (int start : {0, n - 1}) {
      EXPECT_EQ(first_difference(farthest_point_order(graph, all_elements(arm), start),
                                 reference_order(graph, all_elements(arm), start, n)),
                -1)
          << to_string(kind) << ", start " << start;
    }
  }
}

// A refined shared mesh: spot refined once (23,424 triangles), whose split triangles give many
// exact ties under the discrete distance and near ties under the euclidean one.
TEST(FarthestPointReference, RefinedSpotWholeSequence) {
  const std::string path = test::shared_mesh("spot.obj");
  if (path.empty()) GTEST_SKIP() << "no shared meshes";
  const Model spot = refine(load_model(path), 1);
  ASSERT_EQ(spot.element_count(), 4 * 5856);
  for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
    const ElementGraph graph(spot, Neighborhood::extended, kind);
    EXPECT_EQ(first_difference(farthest_point_order(graph, all_elements(spot), 17),
                               reference_order(graph, all_elements(spot), 17, spot.element_count())),
              -1)
        << to_string(kind);
  }
}
