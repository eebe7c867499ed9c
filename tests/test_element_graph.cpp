#include "test_support.h"

#include <holdfast/element_graph.h>
#include <holdfast/model_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

using namespace holdfast;

namespace {

// All-pairs shortest paths by Floyd-Warshall over neighbours found directly from the triangles
// (shared edge: two common vertices; shared vertex: at least one): independent of Model.
std::vector<std::vector<double>> floyd_warshall(const Model& model, Neighborhood neighborhood, DistanceKind kind) {
  const int n = model.element_count();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (int a = 0; a < n; ++a) {
    d[a][a] = 0.0;
    const auto va = model.element_vertices(a);
    for (int b = 0; b < n; ++b) {
      if (a == b) continue;
      const auto vb = model.element_vertices(b);
      int common = 0;
      for (int i = 0; i < model.dimension(); ++i) {
        for (int j = 0; j < model.dimension(); ++j) common += va[i] == vb[j];
      }
      const bool neighbours = model.dimension() == 2 ? common >= 1
                              : neighborhood == Neighborhood::standard ? common >= 2
                                                                       : common >= 1;
      if (neighbours) d[a][b] = kind == DistanceKind::discrete ? 1.0 : (model.centre(a) - model.centre(b)).norm();
    }
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

}  // namespace

TEST(ElementGraph, SquareDistancesByHand) {
  const Model square = load_model(test::dataset("square.xy"));
  const auto discrete = ElementGraph(square, Neighborhood::extended, DistanceKind::discrete).distances_from(0);
  EXPECT_EQ(discrete, (std::vector<double>{0, 1, 2, 1}));
  // Midpoints of adjacent sides are sqrt(1/2) apart.
  const auto euclidean = ElementGraph(square, Neighborhood::extended, DistanceKind::euclidean).distances_from(0);
  EXPECT_NEAR(euclidean[1], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(euclidean[2], 2 * std::sqrt(0.5), 1e-15);
}

// On the octahedron, a face and its opposite share no vertex: 3 steps across edges, but 2
// through a shared vertex.
TEST(ElementGraph, StandardAndExtendedNeighbourhoodsDiffer) {
  const Model octahedron = load_model(test::dataset("octahedron.off"));
  // Face 0 is (+x, +y, +z); face 6 is (-x, -y, -z).
  const auto standard = ElementGraph(octahedron, Neighborhood::standard, DistanceKind::discrete).distances_from(0);
  const auto extended = ElementGraph(octahedron, Neighborhood::extended, DistanceKind::discrete).distances_from(0);
  EXPECT_EQ(standard[6], 3.0);
  EXPECT_EQ(extended[6], 2.0);
  for (int e = 1; e < 8; ++e) {
    if (e != 6) {
      EXPECT_EQ(extended[e], 1.0) << e;
    }
  }
}

TEST(ElementGraph, MatchesFloydWarshall) {
  for (const std::string name : {"tetrahedron.off", "octahedron.off", "cube.off", "lshape.xy", "dodecahedron-60.off"}) {
    Model model = load_model(test::dataset(name));
    if (model.element_count() < 20) model = refine(model, 1);
    for (auto neighborhood : {Neighborhood::standard, Neighborhood::extended}) {
      for (auto kind : {DistanceKind::discrete, DistanceKind::euclidean}) {
        const auto expected = floyd_warshall(model, neighborhood, kind);
        const ElementGraph graph(model, neighborhood, kind);
        for (int source = 0; source < model.element_count(); source += 7) {
          const auto distances = graph.distances_from(source);
          for (int e = 0; e < model.element_count(); ++e) {
            EXPECT_NEAR(distances[e], expected[source][e], 1e-12) << name << " " << source << "->" << e;
          }
        }
      }
    }
  }
}

TEST(ElementGraph, LowerDistancesKeepsTheMinimum) {
  const Model model = refine(load_model(test::dataset("cube.off")), 2);
  const ElementGraph graph(model, Neighborhood::extended, DistanceKind::euclidean);
  std::vector<double> nearest(model.element_count(), std::numeric_limits<double>::infinity());
  std::vector<double> expected = nearest;
  for (int source : {3, 77, 150, 190}) {
    graph.lower_distances(source, nearest);
    const auto from = graph.distances_from(source);
    for (int e = 0; e < model.element_count(); ++e) expected[e] = std::min(expected[e], from[e]);
    EXPECT_EQ(nearest, expected);
  }
}
