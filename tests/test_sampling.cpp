#include "test_support.h"

#include <holdfast/element_graph.h>
#include <holdfast/model_io.h>
#include <holdfast/sampling.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

using namespace holdfast;

namespace {

std::vector<int> all_elements(const Model& model) {
  std::vector<int> ids(model.element_count());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

// Farthest-point order straight from the definition, over precomputed all-pairs distances.
std::vector<int> naive_farthest_point(const Model& model, const ElementGraph& graph, int start) {
  const int n = model.element_count();
  std::vector<std::vector<double>> d(n);
  for (int e = 0; e < n; ++e) d[e] = graph.distances_from(e);
  std::vector<int> order = {start};
  std::vector<bool> used(n, false);
  used[start] = true;
  while (static_cast<int>(order.size()) < n) {
    double best = -1;
    int chosen = -1;
    for (int x = 0; x < n; ++x) {
      if (used[x]) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (int s : order) nearest = std::min(nearest, d[s][x]);
      if (nearest > best * (1 + 1e-12)) {  // ties (within rounding) keep the lower id
        best = nearest;
        chosen = x;
      }
    }
    order.push_back(chosen);
    used[chosen] = true;
  }
  return order;
}

}  // namespace

// The square's segments 0..3 from segment 0: segment 2 is two steps away; then 1 and 3 tie at
// one step and the lower id goes first.
TEST(Sampling, FarthestPointOnTheSquareByHand) {
  const Model square = load_model(test::dataset("square.xy"));
  for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
    const ElementGraph graph(square, Neighborhood::extended, kind);
    EXPECT_EQ(farthest_point_order(graph, all_elements(square), 0), (std::vector<int>{0, 2, 1, 3}));
    EXPECT_EQ(farthest_point_order(graph, all_elements(square), 3), (std::vector<int>{3, 1, 0, 2}));
  }
}

// The 3 x 1 rectangle's 8 segments (bottom 0-2, right 3, top 4-6, left 7) from segment 0.
// Discrete: 4 is 4 steps away; then 2 and 6 tie at 2 (2 first); then 6; then the rest at 1.
// Euclidean: the corner steps (3-4 type) cost sqrt(1/2) < 1, so after 0, 4, 2, 6 the segments
// 1 and 5 (at 1) come before 3 and 7 (at sqrt(1/2)).
TEST(Sampling, FarthestPointOnTheRectangleByHand) {
  const Model rectangle = load_model(test::dataset("rectangle-3x1.xy"));
  const ElementGraph discrete(rectangle, Neighborhood::extended, DistanceKind::discrete);
  EXPECT_EQ(farthest_point_order(discrete, all_elements(rectangle), 0), (std::vector<int>{0, 4, 2, 6, 1, 3, 5, 7}));
  const ElementGraph euclidean(rectangle, Neighborhood::extended, DistanceKind::euclidean);
  EXPECT_EQ(farthest_point_order(euclidean, all_elements(rectangle), 0), (std::vector<int>{0, 4, 2, 6, 1, 5, 3, 7}));
}

// The tetrahedron refined once: face 0 = (v0, v1, v2) becomes elements 0..3, element 3 its
// central triangle. Seen from it, the three corner triangles at the opposite vertex v3 are
// furthest: 4 steps across edges (own corners 1, the six corners across face 0's edges 2, the
// other faces' centres 3), 2 through shared vertices (the other centres touch face 0's edge
// midpoints). They are element 5 (face (v0, v3, v1), corner at v3), 10 and 13; 5 comes first.
TEST(Sampling, FarthestPointOnTheRefinedTetrahedronByHand) {
  const Model tetrahedron = refine(load_model(test::dataset("tetrahedron.off")), 1);
  const ElementGraph standard(tetrahedron, Neighborhood::standard, DistanceKind::discrete);
  const ElementGraph extended(tetrahedron, Neighborhood::extended, DistanceKind::discrete);
  const auto by_edge = standard.distances_from(3), by_vertex = extended.distances_from(3);
  for (int apex_corner : {5, 10, 13}) {
    EXPECT_EQ(by_edge[apex_corner], 4.0);
    EXPECT_EQ(by_vertex[apex_corner], 2.0);
  }
  EXPECT_EQ(*std::max_element(by_edge.begin(), by_edge.end()), 4.0);
  EXPECT_EQ(*std::max_element(by_vertex.begin(), by_vertex.end()), 2.0);
  EXPECT_EQ(std::count(by_edge.begin(), by_edge.end(), 2.0), 6);
  for (auto neighborhood : {Neighborhood::standard, Neighborhood::extended}) {
    for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
      const ElementGraph graph(tetrahedron, neighborhood, kind);
      const auto order = farthest_point_order(graph, all_elements(tetrahedron), 3, 2);
      EXPECT_EQ(order, (std::vector<int>{3, 5}));
    }
  }
}

TEST(Sampling, FarthestPointMatchesTheDefinitionOnTheRefinedTetrahedron) {
  const Model tetrahedron = refine(load_model(test::dataset("tetrahedron.off")), 1);
  ASSERT_EQ(tetrahedron.element_count(), 16);
  std::vector<std::vector<int>> orders;
  for (auto neighborhood : {Neighborhood::standard, Neighborhood::extended}) {
    for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
      const ElementGraph graph(tetrahedron, neighborhood, kind);
      for (int start : {0, 3, 13}) {
        const auto order = farthest_point_order(graph, all_elements(tetrahedron), start);
        EXPECT_EQ(order, naive_farthest_point(tetrahedron, graph, start));
        if (start == 0) orders.push_back(order);
      }
    }
  }
  // The neighbourhood changes the sequence: the standard and extended discrete orders differ.
  EXPECT_NE(orders[0], orders[2]);
}

TEST(Sampling, FarthestPointOverCandidatesOnly) {
  const Model model = refine(load_model(test::dataset("cube.off")), 1);
  const ElementGraph graph(model, Neighborhood::extended, DistanceKind::euclidean);
  const std::vector<int> candidates = {40, 3, 17, 25, 8};
  const auto order = farthest_point_order(graph, candidates, 17);
  ASSERT_EQ(order.size(), candidates.size());
  EXPECT_EQ(order.front(), 17);
  EXPECT_TRUE(std::is_permutation(order.begin(), order.end(), candidates.begin()));
  // The second element maximises the distance from the start among the candidates.
  const auto from = graph.distances_from(17);
  for (int c : candidates) EXPECT_LE(from[c], from[order[1]] * (1 + 1e-12));
  EXPECT_THROW(farthest_point_order(graph, candidates, 5), std::invalid_argument);
  // Lazy and whole agree.
  FarthestPointSequence lazy(graph, candidates, 17);
  for (int expected : order) EXPECT_EQ(lazy.next(), expected);
  EXPECT_EQ(lazy.next(), -1);
}

TEST(Sampling, RandomOrderIsASeededPermutation) {
  const Model ellipse = load_model(test::dataset("ellipse-2x1-400.xy"));
  const auto ids = all_elements(ellipse);
  Rng a(5), b(5), c(6);
  const auto first = random_order(ids, 17, a);
  const auto again = random_order(ids, 17, b);
  const auto other = random_order(ids, 17, c);
  EXPECT_EQ(first.front(), 17);
  EXPECT_TRUE(std::is_permutation(first.begin(), first.end(), ids.begin()));
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  // Only the seed matters, not the order the candidates come in.
  auto shuffled = ids;
  std::reverse(shuffled.begin(), shuffled.end());
  Rng d(5);
  EXPECT_EQ(random_order(shuffled, 17, d), first);
}

// The outputs are pinned: a change to the mapping from the engine (or a std distribution
// slipping in) changes the sequences, the random starts and every seeded result.
TEST(Sampling, RngIsPlatformIndependent) {
  // std::mt19937_64's 10000th output is fixed by the C++ standard; ours is derived from it.
  std::mt19937_64 engine(5489u);
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);

  // derive_seed(s, k) is output k + 1 of splitmix64 seeded with s: the reference outputs for
  // seed 0 (Vigna's splitmix64.c) are e220a8397b1dcdaf, 6e789e6aa1b965f4, 06c45d188009454f.
  EXPECT_EQ(derive_seed(0, 0), 0xe220a8397b1dcdafull);
  EXPECT_EQ(derive_seed(0, 1), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(derive_seed(0, 2), 0x06c45d188009454full);
  EXPECT_EQ(derive_seed(1, 0), 0x910a2dec89025cc1ull);
  EXPECT_EQ(derive_seed(1, 1), 0xbeeb8da1658eec67ull);
  EXPECT_EQ(derive_seed(42, 7), 0xccf635ee9e9e2fa4ull);
  EXPECT_EQ(derive_seed(UINT64_MAX, 0), 0xe4d971771b652c20ull);

  // The first outputs of std::mt19937_64(123), fixed by the standard's definition of the engine.
  const std::vector<std::uint64_t> raw = {5777523539921853504ull, 10256004525803361771ull, 17308305258728183101ull,
                                          13582745572890801790ull, 3549292889148046380ull, 3599698824668116388ull};
  std::mt19937_64 reference(123);
  for (std::uint64_t value : raw) ASSERT_EQ(reference(), value);

  // Computed once by hand from std::mt19937_64(123)'s first outputs (a 5-line program printing
  // them): for so small an n none is rejected, so below(n) is the output modulo n.
  Rng small(123);
  std::vector<std::uint64_t> sevens;
  for (int i = 0; i < 10; ++i) sevens.push_back(small.below(7));
  EXPECT_EQ(sevens, (std::vector<std::uint64_t>{1, 5, 3, 0, 4, 1, 5, 4, 5, 3}));
  EXPECT_EQ(sevens[0], raw[0] % 7);  // far below the rejection limit: a plain remainder

  // For n = 2^63 + 1 every draw at or above n is rejected (the limit is n itself): raw outputs
  // 1, 2 and 3 are, so the second value is raw output 4.
  Rng big(123);
  const std::uint64_t n = (1ull << 63) + 1;
  EXPECT_EQ(big.below(n), raw[0]);
  EXPECT_EQ(big.below(n), raw[4]);
  EXPECT_EQ(big.below(n), raw[5]);

  Rng primes(123);
  std::vector<std::uint64_t> large;
  for (int i = 0; i < 5; ++i) large.push_back(primes.below(1'000'000'007ull));
  EXPECT_EQ(large, (std::vector<std::uint64_t>{479189011, 11330593, 570047142, 811583451, 302996332}));

  // uniform(): the top 53 bits over 2^53, exactly.
  Rng unit(123);
  EXPECT_EQ(unit.uniform(), 0x1.40b78c3219ff6p-2);
  EXPECT_EQ(unit.uniform(), 0x1.1ca94b8e1e9dap-1);
  EXPECT_EQ(unit.uniform(), 0x1.e066e7dbe509ap-1);
  EXPECT_EQ(0x1.40b78c3219ff6p-2, static_cast<double>(raw[0] >> 11) * 0x1.0p-53);

  // Fisher-Yates from the back with below(i): for i = 10 down to 2, swap values[i - 1] with
  // values[output % i], the outputs as above (computed once by hand the same way).
  Rng shuffler(123);
  std::vector<int> values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  shuffler.shuffle(values);
  EXPECT_EQ(values, (std::vector<int>{9, 2, 1, 7, 8, 6, 0, 5, 3, 4}));
}

// Rectangle centred at the origin: segments 1 and 5 (bottom and top middle) are closest at 0.5;
// segments 3 and 7 (the short sides) furthest at 1.5. Ties go to the lower id.
TEST(Sampling, ClosestAndFurthestByHand) {
  const Model rectangle = load_model(test::dataset("rectangle-3x1.xy"));
  const auto ids = all_elements(rectangle);
  EXPECT_EQ(closest_element(rectangle, ids, rectangle.centroid()), 1);
  EXPECT_EQ(furthest_element(rectangle, ids, rectangle.centroid()), 3);
  EXPECT_EQ(closest_element(rectangle, {7, 5, 2}, rectangle.centroid()), 5);
  EXPECT_EQ(furthest_element(rectangle, {7, 5, 2}, rectangle.centroid()), 7);
}

TEST(Sampling, TiesWithinRoundingGoToTheLowestId) {
  std::vector<double> values = {1.0, 3.0, 3.0 - 1e-15, 2.0};
  EXPECT_EQ(argmax_lowest_id({3, 2, 1, 0}, values), 1);
  values[2] = 3.0 + 1e-15;
  EXPECT_EQ(argmax_lowest_id({0, 1, 2, 3}, values), 1);
  values[2] = 3.0 + 1e-9;
  EXPECT_EQ(argmax_lowest_id({0, 1, 2, 3}, values), 2);
  EXPECT_EQ(argmax_lowest_id({}, values), -1);
}
