// Model: construction, validation, inward normals, centroid, content, adjacency, refinement.
// Expected values are worked out by hand (comments give the arithmetic) or by brute force.
#include "test_support.h"

#include <holdfast/contact.h>
#include <holdfast/errors.h>
#include <holdfast/model.h>
#include <holdfast/model_io.h>
#include <holdfast/polygon_io.h>
#include <holdfast/random.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace holdfast;
using holdfast::test::contains;
using holdfast::test::dataset;
using holdfast::test::input_error;

namespace {

std::vector<Eigen::Vector2d> points2(std::initializer_list<std::array<double, 2>> list) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : list) out.emplace_back(p[0], p[1]);
  return out;
}

// The cube of cube.off, by hand: [-1,1]^3, outward triangles.
std::vector<Eigen::Vector3d> cube_vertices() {
  return {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
}
std::vector<std::array<int, 3>> cube_triangles() {
  return {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
}

std::vector<int> neighbours(const Adjacency& adjacency, int e) {
  return {adjacency.neighbors.begin() + adjacency.offsets[e], adjacency.neighbors.begin() + adjacency.offsets[e + 1]};
}

int shared_vertices(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  int shared = 0;
  for (int u : a)
    for (int v : b) shared += u == v;
  return shared;
}

// Brute force over all pairs: triangles sharing >= `at_least` vertices, ascending.
std::vector<int> brute_neighbours(const Model& model, int t, int at_least) {
  std::vector<int> list;
  for (int o = 0; o < model.element_count(); ++o) {
    if (o != t && shared_vertices(model.triangles()[t], model.triangles()[o]) >= at_least) list.push_back(o);
  }
  return list;
}

}  // namespace

// ------------------------------------------------------------------------------------------- 2D

TEST(Model2d, UnitSquareCounterClockwiseNormalsAreExact) {
  const Model square = Model::polygon(points2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  ASSERT_EQ(square.dimension(), 2);
  ASSERT_EQ(square.element_count(), 4);
  EXPECT_FALSE(square.reversed());
  // Segment 0 runs (0,0)->(1,0): the inside is above it, etc.
  const Eigen::Vector3d expected[4] = {{0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 0, 0}};
  for (int e = 0; e < 4; ++e) EXPECT_EQ(square.inward_normal(e), expected[e]) << "segment " << e;
}

TEST(Model2d, ClockwiseSquareStillHasInwardNormals) {
  // (0,0) (0,1) (1,1) (1,0): segment 0 is the left side, 1 the top, 2 the right, 3 the bottom.
  const Model square = Model::polygon(points2({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
  EXPECT_TRUE(square.reversed());
  const Eigen::Vector3d expected[4] = {{1, 0, 0}, {0, -1, 0}, {-1, 0, 0}, {0, 1, 0}};
  for (int e = 0; e < 4; ++e) EXPECT_EQ(square.inward_normal(e), expected[e]) << "segment " << e;
  EXPECT_DOUBLE_EQ(square.content(), 1.0);
  EXPECT_TRUE(square.centroid().isApprox(Eigen::Vector3d(0.5, 0.5, 0), 1e-15));
  // Every inward normal points towards the centroid from the segment's midpoint.
  for (int e = 0; e < 4; ++e) EXPECT_GT(square.inward_normal(e).dot(square.centroid() - square.centre(e)), 0.0);
}

TEST(Model2d, ReversedHelperFlipsOrientationAndKeepsNormalsInward) {
  const Model lshape = load_model(dataset("lshape.xy"));
  const Model flipped = holdfast::test::reversed(lshape);
  EXPECT_FALSE(lshape.reversed());
  EXPECT_TRUE(flipped.reversed());
  for (int e = 0; e < lshape.element_count(); ++e) {
    const int r = holdfast::test::reversed_id(lshape, e);
    EXPECT_TRUE(flipped.inward_normal(r).isApprox(lshape.inward_normal(e), 1e-15)) << e;
    EXPECT_TRUE(flipped.centre(r).isApprox(lshape.centre(e), 1e-15)) << e;
  }
  EXPECT_DOUBLE_EQ(flipped.content(), lshape.content());
}

TEST(Model2d, AreaAndCentroidByHand) {
  const Model square = load_model(dataset("square.xy"));
  EXPECT_NEAR(square.content(), 1.0, 1e-15);
  EXPECT_NEAR((square.centroid() - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 0.0, 1e-15);

  // Triangle (0,0) (2,0) (0,1): area 2*1/2 = 1, centroid = vertex mean (2/3, 1/3).
  const Model triangle = load_model(dataset("triangle.xy"));
  ASSERT_EQ(triangle.element_count(), 3);
  EXPECT_NEAR(triangle.content(), 1.0, 1e-15);
  EXPECT_NEAR((triangle.centroid() - Eigen::Vector3d(2.0 / 3, 1.0 / 3, 0)).norm(), 0.0, 1e-15);

  // L-shape = [0,2]x[0,1] (area 2, centroid (1, 1/2)) + [0,1]x[1,2] (area 1, centroid (1/2, 3/2)):
  // area 3, centroid ((2 + 1/2)/3, (1 + 3/2)/3) = (5/6, 5/6).
  const Model lshape = load_model(dataset("lshape.xy"));
  ASSERT_EQ(lshape.element_count(), 6);
  EXPECT_NEAR(lshape.content(), 3.0, 1e-15);
  EXPECT_NEAR((lshape.centroid() - Eigen::Vector3d(5.0 / 6, 5.0 / 6, 0)).norm(), 0.0, 1e-15);
}

TEST(Model2d, ElementCentresAreMidpointsAndSizesAreLengths) {
  const Model triangle = load_model(dataset("triangle.xy"));
  // (0,0)-(2,0), (2,0)-(0,1), (0,1)-(0,0).
  EXPECT_EQ(triangle.centre(0), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(triangle.centre(1), Eigen::Vector3d(1, 0.5, 0));
  EXPECT_EQ(triangle.centre(2), Eigen::Vector3d(0, 0.5, 0));
  EXPECT_DOUBLE_EQ(triangle.element_size(0), 2.0);
  EXPECT_DOUBLE_EQ(triangle.element_size(1), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(triangle.element_size(2), 1.0);
  // The hypotenuse's inward normal: the left normal of (-2, 1) is (-1, -2) / sqrt 5.
  EXPECT_TRUE(triangle.inward_normal(1).isApprox(Eigen::Vector3d(-1, -2, 0) / std::sqrt(5.0), 1e-15));
  const auto ends = triangle.element_vertices(2);
  EXPECT_EQ(ends[0], 2);
  EXPECT_EQ(ends[1], 0);  // the last segment joins the first vertex
}

TEST(Model2d, RadiusAbout) {
  const Model square = load_model(dataset("square.xy"));
  // Farthest vertex from the centre (1/2, 1/2) is any corner: sqrt(1/4 + 1/4).
  EXPECT_NEAR(square.radius_about(square.centroid()), std::sqrt(2.0) / 2, 1e-15);
  EXPECT_NEAR(square.radius_about(Eigen::Vector3d::Zero()), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(square.radius_about(Eigen::Vector3d(3, 0, 0)), std::sqrt(9.0 + 1.0), 1e-15);
  // Triangle about (2/3, 1/3): distances sqrt5/3, sqrt17/3, sqrt8/3.
  const Model triangle = load_model(dataset("triangle.xy"));
  EXPECT_NEAR(triangle.radius_about(triangle.centroid()), std::sqrt(17.0) / 3, 1e-15);
}

TEST(Model2d, AdjacencyIsPreviousAndNextSegment) {
  const Model lshape = load_model(dataset("lshape.xy"));
  const int n = lshape.element_count();
  for (const auto kind : {Neighborhood::standard, Neighborhood::extended}) {
    const Adjacency& adjacency = lshape.adjacency(kind);
    ASSERT_EQ(static_cast<int>(adjacency.offsets.size()), n + 1);
    for (int e = 0; e < n; ++e) {
      std::vector<int> expected = {(e + n - 1) % n, (e + 1) % n};
      std::sort(expected.begin(), expected.end());
      EXPECT_EQ(neighbours(adjacency, e), expected) << "segment " << e;
      EXPECT_EQ(adjacency.degree(e), 2);
    }
  }
}

// ------------------------------------------------------------------------------------------- 3D

TEST(Model3d, CubeNormalsPointInwardVolumeAndCentroid) {
  const Model cube = load_model(dataset("cube.off"));
  ASSERT_EQ(cube.dimension(), 3);
  ASSERT_EQ(cube.element_count(), 12);
  ASSERT_EQ(cube.vertex_count(), 8);
  EXPECT_FALSE(cube.reversed());
  EXPECT_NEAR(cube.content(), 8.0, 1e-14);
  EXPECT_NEAR(cube.centroid().norm(), 0.0, 1e-15);
  for (int t = 0; t < 12; ++t) {
    EXPECT_LT(cube.inward_normal(t).dot(cube.centre(t) - cube.centroid()), 0.0) << t;
    EXPECT_NEAR(cube.inward_normal(t).norm(), 1.0, 1e-15);
    // The triangle lies on the face where one centre coordinate is +-1; inward = -sign * axis.
    int axis = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(std::abs(cube.centre(t)[k]) - 1.0) < 1e-15) axis = k;
    ASSERT_GE(axis, 0) << t;
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    expected[axis] = cube.centre(t)[axis] > 0 ? -1.0 : 1.0;
    EXPECT_TRUE(cube.inward_normal(t).isApprox(expected, 1e-15)) << t;
    EXPECT_NEAR(cube.element_size(t), 2.0, 1e-15);  // half of a 2x2 face
  }
  // Triangle 0 = vertices 0, 2, 1: centre ((-1+1+1)/3, (-1+1-1)/3, -1).
  EXPECT_TRUE(cube.centre(0).isApprox(Eigen::Vector3d(1.0 / 3, -1.0 / 3, -1), 1e-15));
}

TEST(Model3d, RewoundCubeHasTheSameInwardNormals) {
  const Model cube = load_model(dataset("cube.off"));
  const Model rewound = holdfast::test::reversed(cube);
  EXPECT_TRUE(rewound.reversed());
  EXPECT_NEAR(rewound.content(), 8.0, 1e-14);
  EXPECT_NEAR(rewound.centroid().norm(), 0.0, 1e-15);
  for (int t = 0; t < 12; ++t) {
    EXPECT_TRUE(rewound.inward_normal(t).isApprox(cube.inward_normal(t), 1e-15)) << t;
    EXPECT_LT(rewound.inward_normal(t).dot(rewound.centre(t)), 0.0) << t;
  }
}

TEST(Model3d, TetrahedronVolumeIsEightThirds) {
  // Regular, edge 2 sqrt 2: V = a^3 / (6 sqrt 2) = 16 sqrt 2 / (6 sqrt 2) = 8/3.
  // Equivalently the cube [-1,1]^3 (8) minus four corner tetrahedra of 4/3 each.
  const Model tetra = load_model(dataset("tetrahedron.off"));
  ASSERT_EQ(tetra.element_count(), 4);
  EXPECT_NEAR(tetra.content(), 8.0 / 3.0, 1e-14);
  EXPECT_NEAR(tetra.centroid().norm(), 0.0, 1e-15);
  for (int t = 0; t < 4; ++t) {
    // Each face is opposite one vertex v; the inward normal points towards it: v / |v|... the
    // face's normal is parallel to -v_opposite outward, so inward = +v_opposite / sqrt 3.
    std::set<int> face(tetra.triangles()[t].begin(), tetra.triangles()[t].end());
    int opposite = -1;
    for (int v = 0; v < 4; ++v)
      if (!face.count(v)) opposite = v;
    EXPECT_TRUE(tetra.inward_normal(t).isApprox(tetra.vertices()[opposite] / std::sqrt(3.0), 1e-15)) << t;
    EXPECT_NEAR(tetra.element_size(t), std::sqrt(3.0) / 4 * 8, 1e-14);  // equilateral, side^2 = 8
  }
}

TEST(Model3d, TranslatedMeshKeepsVolumeAndMovesCentroid) {
  const Model tetra = load_model(dataset("tetrahedron.off"));
  const Eigen::Vector3d shift(1000.25, -2000.5, 3.75);
  const Model moved = holdfast::test::transformed(tetra, Eigen::Matrix3d::Identity(), shift);
  EXPECT_NEAR(moved.content(), 8.0 / 3.0, 1e-12);
  EXPECT_NEAR((moved.centroid() - shift).norm(), 0.0, 1e-11);
}

// -------------------------------------------------------------------------------------- refusals

namespace {

// `text` read as the polygon file NAME is refused on `line`: the message begins NAME:LINE: and
// says `says`.
void expect_polygon_refused(const std::string& text, const std::string& name, long line, const std::string& says) {
  std::istringstream in(text);
  const holdfast::test::Caught caught = input_error([&] { read_polygon(in, name); });
  EXPECT_EQ(caught.line, line);
  EXPECT_TRUE(contains(caught.message, name + ":" + std::to_string(line) + ":")) << caught.message;
  EXPECT_TRUE(contains(caught.message, says)) << caught.message;
}

}  // namespace

TEST(ModelRefusals, PolygonNeedsThreeVertices) {
  const std::string message = input_error([] { Model::polygon(points2({{0, 0}, {1, 0}}), "two.xy"); }).message;
  EXPECT_TRUE(contains(message, "two.xy")) << message;
  EXPECT_TRUE(contains(message, "at least 3 vertices")) << message;
  EXPECT_TRUE(contains(message, "2")) << message;
}

TEST(ModelRefusals, RepeatedConsecutiveVertexNamesTheLine) {
  // Line 1 comment, 2 blank, vertices on lines 3, 4, 5 (repeat of 4), 6.
  expect_polygon_refused("# a square with a doubled corner\n\n0 0\n1 0\n1 0\n1 1\n0 1\n", "dup.xy", 5, "repeats");
}

TEST(ModelRefusals, LastVertexEqualToFirst) {
  expect_polygon_refused("0 0\n1 0\n1 1\n0 1\n0 0\n", "closed.xy", 5, "last vertex");
  // Also without a file: the message still says what is wrong.
  const std::string direct =
      input_error([] { Model::polygon(points2({{0, 0}, {1, 0}, {1, 1}, {0, 0}})); }).message;
  EXPECT_TRUE(contains(direct, "last vertex")) << direct;
}

TEST(ModelRefusals, ZeroAreaPolygon) {
  const std::string message = input_error([] { Model::polygon(points2({{0, 0}, {1, 0}, {2, 0}}), "flat.xy"); }).message;
  EXPECT_TRUE(contains(message, "flat.xy")) << message;
  EXPECT_TRUE(contains(message, "zero area")) << message;
  // A figure eight has signed area 0 too, (0,0) (1,1) (1,0) (0,1) -> +1/2 - 1/2, but what is
  // wrong with it is that it crosses itself, and that is what it is refused for.
  const std::string eight = input_error([] { Model::polygon(points2({{0, 0}, {1, 1}, {1, 0}, {0, 1}})); }).message;
  EXPECT_TRUE(contains(eight, "intersects itself: segments 0 and 2 cross")) << eight;
}

TEST(ModelRefusals, SelfIntersectingPolygonsNameTheSegmentsAndTheLine) {
  // Vertex 5 lies on segment 0: segments 0 and 4 (which ends there) touch, and so do 0 and 5;
  // the lowest pair is named, with the file line of the later segment's first vertex.
  const auto touching = input_error([] {
    Model::polygon(points2({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {3, 2}, {2, 0}, {0, 4}}), "t.xy", {2, 3, 4, 5, 6, 7, 8});
  });
  EXPECT_EQ(touching.message, "t.xy:6: the polygon intersects itself: segments 0 and 4 touch (segment i joins vertex i "
                              "to vertex i + 1)");
  // A vertex visited twice (a figure eight through vertex 1 = vertex 4).
  const auto twice = input_error([] { Model::polygon(points2({{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}})); });
  EXPECT_TRUE(contains(twice.message, "segments 0 and 3 touch")) << twice.message;
  // Overlapping collinear sides that are not neighbours.
  const auto overlap = input_error([] { Model::polygon(points2({{0, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 0}, {1, 0}, {1, -1}, {0, -1}})); });
  EXPECT_TRUE(contains(overlap.message, "intersects itself")) << overlap.message;
  // A spike: segment 1 goes back along segment 0.
  const auto spike = input_error([] { Model::polygon(points2({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), "s.xy", {1, 2, 3, 4}); });
  EXPECT_EQ(spike.message, "s.xy:2: the polygon folds back on itself: segments 0 and 1 overlap at vertex 1");
  // Within 1e-12 of the size counts as touching, as for repeated vertices; 1e-9 apart does not.
  EXPECT_TRUE(input_error([] { Model::polygon(points2({{0, 0}, {4, 0}, {4, 4}, {2, 1e-13}, {0, 4}})); }).thrown);
  EXPECT_NO_THROW(Model::polygon(points2({{0, 0}, {4, 0}, {4, 4}, {2, 1e-8}, {0, 4}})));
}

namespace {

// The lowest pair (i < j) of non-adjacent sides that cross or come within `tolerance`, over
// every pair: the oracle for the grid search of Model::polygon.
std::pair<int, int> brute_force_crossing(const std::vector<Eigen::Vector2d>& v, double tolerance) {
  const int n = static_cast<int>(v.size());
  auto distance = [](const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (a + t * (b - a) - p).norm();
  };
  auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double z = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return (z > 0) - (z < 0);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours across the closing vertex
      const auto &a = v[i], &b = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
      const bool cross = side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
      const double gap = std::min({distance(c, a, b), distance(d, a, b), distance(a, c, d), distance(b, c, d)});
      if (cross || gap <= tolerance) return {i, j};
    }
  }
  return {-1, -1};
}

}  // namespace

// Random outlines around a point, many simple and some not; clusters of tiny sides among long
// ones make the grid search refine its cells. Its answer is the brute force's, pair for pair.
TEST(ModelRefusals, SelfIntersectionMatchesBruteForceOnRandomPolygons) {
  Rng rng(2024);
  int refused = 0, accepted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 4 + static_cast<int>(rng.below(trial % 3 == 0 ? 400 : 40));
    std::vector<Eigen::Vector2d> v;
    for (int i = 0; i < n; ++i) {
      // Angles in order give a star-shaped (simple) outline; a few swaps make it cross itself.
      const double angle = 2 * M_PI * (i + 0.5 * rng.uniform()) / n;
      double radius = 1.0 + rng.uniform();
      if (trial % 3 == 0 && i > n / 4) radius = 1e-3 * (1.0 + rng.uniform());  // a dense cluster near the middle
      v.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
    }
    for (int swaps = static_cast<int>(rng.below(3)); swaps > 0; --swaps) {
      std::swap(v[rng.below(n)], v[rng.below(n)]);
    }
    double diagonal = 0.0;
    {
      Eigen::Vector2d lo = v[0], hi = v[0];
      for (const auto& p : v) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      diagonal = (hi - lo).norm();
    }
    bool degenerate = false;  // repeated vertices and fold-backs are refused before the search
    for (int i = 0; i < n; ++i) {
      const auto &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
      const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      if ((b - a).norm() <= 1e-12 * diagonal || (a + t * (b - a) - c).norm() <= 1e-12 * diagonal) degenerate = true;
      const double u = std::clamp((a - b).dot(c - b) / (c - b).squaredNorm(), 0.0, 1.0);
      if ((b + u * (c - b) - a).norm() <= 1e-12 * diagonal) degenerate = true;
    }
    if (degenerate) continue;
    const auto [i, j] = brute_force_crossing(v, 1e-12 * diagonal);
    try {
      Model::polygon(v, "random.xy");
      EXPECT_EQ(i, -1) << "trial " << trial << ": sides " << i << " and " << j << " meet, but the polygon was accepted";
      ++accepted;
    } catch (const InputError& error) {
      const std::string expected = "segments " + std::to_string(i) + " and " + std::to_string(j) + " ";
      EXPECT_TRUE(contains(error.what(), expected)) << "trial " << trial << ": " << error.what() << ", expected "
                                                    << expected;
      ++refused;
    }
  }
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 50);
}

// 200,000 vertices on a circle are accepted. Pushing vertex 3 out past the opposite side makes
// sides 2 and 3 cross the circle there; nothing crosses sides 0 and 1, so the pair named is side
// 2 and the first side it crosses, found here by trying every side against side 2.
TEST(ModelRefusals, SelfIntersectionOnALargePolygon) {
  const int n = 200'000;
  std::vector<Eigen::Vector2d> circle(n);
  for (int i = 0; i < n; ++i) circle[i] = {std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)};
  EXPECT_NO_THROW(Model::polygon(circle));
  circle[3] = -1.5 * circle[3];
  auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double z = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return (z > 0) - (z < 0);
  };
  int first = -1;
  for (int j = 4; j < n && first < 0; ++j) {
    const auto &a = circle[2], &b = circle[3], &c = circle[j], &d = circle[(j + 1) % n];
    if (side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0) first = j;
  }
  ASSERT_GT(first, 90'000);
  const std::string message = input_error([&] { Model::polygon(circle); }).message;
  EXPECT_TRUE(contains(message, "segments 2 and " + std::to_string(first) + " cross")) << message;
}

TEST(ModelRefusals, TwoSeparatePartsAreRefusedWithTheirCount) {
  // The tetrahedron of tetrahedron.off, twice (the second moved by 10 along x), then three times.
  std::vector<Eigen::Vector3d> vertices = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const std::vector<std::array<int, 3>> one = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  std::vector<std::array<int, 3>> triangles = one;
  ASSERT_NO_THROW(Model::mesh(vertices, triangles));
  for (int copy = 1; copy <= 2; ++copy) {
    for (int k = 0; k < 4; ++k) vertices.push_back(vertices[k] + Eigen::Vector3d(10.0 * copy, 0, 0));
    for (const auto& t : one) triangles.push_back({t[0] + 4 * copy, t[1] + 4 * copy, t[2] + 4 * copy});
    const std::string message = input_error([&] { Model::mesh(vertices, triangles, "parts.off"); }).message;
    EXPECT_EQ(message, "parts.off: the mesh has " + std::to_string(copy + 1) +
                           " connected parts (closed surfaces that share no edge); holdfast takes one object per file");
  }
}

TEST(ModelRefusals, NonFinitePolygonVertex) {
  const std::string message =
      input_error([] { Model::polygon(points2({{0, 0}, {1, 0}, {std::nan(""), 1}}), "nan.xy"); }).message;
  EXPECT_TRUE(contains(message, "finite")) << message;
}

TEST(ModelRefusals, MeshWithABoundaryCountsThreeEdges) {
  auto triangles = cube_triangles();
  triangles.erase(triangles.begin() + 5);  // the hole's three sides are the only open edges
  // Read as an open surface; what evaluates it refuses it unless told --allow-open.
  const Model holed = Model::mesh(cube_vertices(), triangles, "holed.off");
  EXPECT_FALSE(holed.closed());
  EXPECT_EQ(holed.boundary_edges(), 3);
  const std::string message = input_error([&] { torque_frame(holed, ContactSettings{}); }).message;
  EXPECT_TRUE(contains(message, "holed.off")) << message;
  EXPECT_TRUE(contains(message, "not closed")) << message;
  EXPECT_TRUE(contains(message, ": 3 ")) << message;
  EXPECT_TRUE(contains(message, "--allow-open")) << message;
}

TEST(ModelRefusals, ThreeTrianglesOnOneEdge) {
  // The cube plus a fin (0, 1, 8): edge 0-1 carries three triangles (1 non-manifold edge) and
  // the fin's other two edges are boundary edges: 3 offending edges.
  auto vertices = cube_vertices();
  vertices.emplace_back(0, -3, -3);
  auto triangles = cube_triangles();
  triangles.push_back({0, 1, 8});
  const std::string message = input_error([&] { Model::mesh(vertices, triangles, "fin.off"); }).message;
  EXPECT_TRUE(contains(message, "not closed")) << message;
  EXPECT_TRUE(contains(message, ": 3 ")) << message;
}

TEST(ModelRefusals, TwoTetrahedraSharingAnEdgeIsNonManifold) {
  // Two closed tetrahedra glued along edge 0-1 only: that edge has four triangles, nothing else
  // is wrong, so exactly 1 offending edge.
  std::vector<Eigen::Vector3d> vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
  std::vector<std::array<int, 3>> triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2},
                                               {0, 4, 1}, {0, 1, 5}, {1, 4, 5}, {0, 5, 4}};
  // Sanity of the construction: each half alone is a closed tetrahedron.
  ASSERT_NO_THROW(Model::mesh(vertices, {triangles.begin(), triangles.begin() + 4}));
  const std::string message = input_error([&] { Model::mesh(vertices, triangles, "bowtie.off"); }).message;
  EXPECT_TRUE(contains(message, "not closed")) << message;
  EXPECT_TRUE(contains(message, ": 1 ")) << message;
}

TEST(ModelRefusals, InconsistentOrientationCountsThreeEdges) {
  auto triangles = cube_triangles();
  std::swap(triangles[7][1], triangles[7][2]);  // its 3 edges now run the same way as the neighbours'
  const std::string message = input_error([&] { Model::mesh(cube_vertices(), triangles, "flip.off"); }).message;
  EXPECT_TRUE(contains(message, "flip.off")) << message;
  EXPECT_TRUE(contains(message, "not consistently oriented")) << message;
  EXPECT_TRUE(contains(message, ": 3 ")) << message;
}

TEST(ModelRefusals, RepeatedVertexInATriangle) {
  auto triangles = cube_triangles();
  triangles[4] = {0, 1, 1};
  std::vector<long> lines(12);
  for (int t = 0; t < 12; ++t) lines[t] = 20 + t;
  const holdfast::test::Caught caught =
      input_error([&] { Model::mesh(cube_vertices(), triangles, "rep.off", lines); });
  const long line = caught.line;
  const std::string& message = caught.message;
  EXPECT_EQ(line, 24);
  EXPECT_TRUE(contains(message, "rep.off:24:")) << message;
  EXPECT_TRUE(contains(message, "triangle 4 repeats a vertex")) << message;
}

TEST(ModelRefusals, ZeroAreaTriangleInAClosedMesh) {
  // Split cube edge 0-2 (the diagonal shared by triangles 0 = (0,2,1) and 1 = (0,3,2)) at its
  // midpoint 8 on one side only, and close the gap with the flat triangle (0, 2, 8): the mesh is
  // closed and consistently oriented, and triangle 13 has zero area.
  auto vertices = cube_vertices();
  vertices.emplace_back(0, 0, -1);
  auto triangles = cube_triangles();
  triangles[0] = {0, 8, 1};
  triangles.push_back({8, 2, 1});
  triangles.push_back({0, 2, 8});
  const std::string message = input_error([&] { Model::mesh(vertices, triangles, "sliver.off"); }).message;
  EXPECT_TRUE(contains(message, "triangle 13 has zero area")) << message;
  // Without the sliver trick (a proper split of both triangles) the mesh is accepted.
  auto fixed = cube_triangles();
  fixed[0] = {0, 8, 1};
  fixed[1] = {0, 3, 8};
  fixed.push_back({8, 2, 1});
  fixed.push_back({8, 3, 2});
  const Model split = Model::mesh(vertices, fixed);
  EXPECT_NEAR(split.content(), 8.0, 1e-14);
}

TEST(ModelRefusals, VertexIndexOutOfRange) {
  auto triangles = cube_triangles();
  triangles[11] = {3, 4, 99};
  const std::string message = input_error([&] { Model::mesh(cube_vertices(), triangles, "range.off"); }).message;
  EXPECT_TRUE(contains(message, "vertex 99")) << message;
  EXPECT_TRUE(contains(message, "8 vertices")) << message;
  triangles[11] = {3, 4, -1};
  const std::string negative = input_error([&] { Model::mesh(cube_vertices(), triangles, "range.off"); }).message;
  EXPECT_TRUE(contains(negative, "vertex -1")) << negative;
}

TEST(ModelRefusals, TooFewTrianglesAndNonFiniteVertices) {
  const std::string few = input_error([] {
    Model::mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}, "two.off");
  }).message;
  EXPECT_TRUE(contains(few, "two.off")) << few;
  auto vertices = cube_vertices();
  vertices[3].y() = std::numeric_limits<double>::infinity();
  const std::string inf = input_error([&] { Model::mesh(vertices, cube_triangles(), "inf.off"); }).message;
  EXPECT_TRUE(contains(inf, "finite")) << inf;
}

// ------------------------------------------------------------------------------------- adjacency

TEST(ModelAdjacency, CubeStandardNeighbourhoodIsThreeEdgeNeighbours) {
  const Model cube = load_model(dataset("cube.off"));
  const Adjacency& standard = cube.adjacency(Neighborhood::standard);
  for (int t = 0; t < 12; ++t) {
    EXPECT_EQ(standard.degree(t), 3) << t;
    EXPECT_EQ(neighbours(standard, t), brute_neighbours(cube, t, 2)) << t;
  }
  // Triangle 0 (0,2,1): edge 0-2 with 1 (0,3,2), edge 2-1 with 6 (1,2,6), edge 1-0 with 4 (0,1,5).
  EXPECT_EQ(neighbours(standard, 0), (std::vector<int>{1, 4, 6}));
}

TEST(ModelAdjacency, CubeExtendedNeighbourhoodByHand) {
  // Triangles per vertex in cube.off: v0 5, v1 4, v2 5, v3 4, v4 5, v5 4, v6 5, v7 4. Triangle t
  // has sum(valence - 1) - 3 vertex neighbours (the 3 edge neighbours are met twice).
  // t0 (0,2,1): 4+4+3-3 = 8 ... t4 (0,1,5): 4+3+3-3 = 7.
  const int expected[12] = {8, 8, 8, 8, 7, 8, 8, 7, 7, 8, 8, 7};
  const Model cube = load_model(dataset("cube.off"));
  const Adjacency& extended = cube.adjacency(Neighborhood::extended);
  for (int t = 0; t < 12; ++t) {
    EXPECT_EQ(extended.degree(t), expected[t]) << t;
    EXPECT_EQ(neighbours(extended, t), brute_neighbours(cube, t, 1)) << t;
  }
}

TEST(ModelAdjacency, OctahedronExtendedMissesOnlyTheOppositeFace) {
  // Every octahedron vertex has 4 triangles: a triangle meets 3 x 3 = 9 others through its
  // vertices, its 3 edge neighbours twice, so 6 distinct; the 7th, the opposite face, shares
  // nothing. octahedron.off: face k (k < 4) around +z is opposite face 4 + (k + 2) % 4 around -z.
  const Model octa = load_model(dataset("octahedron.off"));
  ASSERT_EQ(octa.element_count(), 8);
  const int opposite[8] = {6, 7, 4, 5, 2, 3, 0, 1};
  for (int t = 0; t < 8; ++t) {
    // Check the claim about `opposite` from the coordinates: the opposite centre is -centre.
    EXPECT_TRUE(octa.centre(opposite[t]).isApprox(-octa.centre(t), 1e-15)) << t;
    std::vector<int> expected;
    for (int o = 0; o < 8; ++o)
      if (o != t && o != opposite[t]) expected.push_back(o);
    EXPECT_EQ(neighbours(octa.adjacency(Neighborhood::extended), t), expected) << t;
    EXPECT_EQ(octa.adjacency(Neighborhood::standard).degree(t), 3) << t;
  }
  // Face 0 (0,2,4) shares edge 2-4 with 1 (2,1,4), edge 4-0 with 3 (3,0,4), edge 0-2 with 4 (2,0,5).
  EXPECT_EQ(neighbours(octa.adjacency(Neighborhood::standard), 0), (std::vector<int>{1, 3, 4}));
}

TEST(ModelAdjacency, NamesRoundTrip) {
  EXPECT_EQ(neighborhood_from_string("standard"), Neighborhood::standard);
  EXPECT_EQ(neighborhood_from_string("extended"), Neighborhood::extended);
  EXPECT_EQ(to_string(Neighborhood::standard), "standard");
  EXPECT_EQ(to_string(Neighborhood::extended), "extended");
  EXPECT_THROW(neighborhood_from_string("Standard"), std::invalid_argument);
}

// ------------------------------------------------------------------------------------ refinement

TEST(ModelRefine, ElementCounts) {
  const Model dodeca = load_model(dataset("dodecahedron-60.off"));
  ASSERT_EQ(dodeca.element_count(), 60);
  EXPECT_EQ(refine(dodeca, 1).element_count(), 240);
  EXPECT_EQ(refine(dodeca, 2).element_count(), 960);

  const Model tetra = load_model(dataset("tetrahedron.off"));
  EXPECT_EQ(refine(tetra, 1).element_count(), 16);
  EXPECT_EQ(refine(tetra, 2).element_count(), 64);
  EXPECT_EQ(refine(tetra, 3).element_count(), 256);
  // New vertices: one per edge. Tetrahedron: 4 + 6 = 10; then 10 + 24 (16 * 3 / 2) = 34.
  EXPECT_EQ(refine(tetra, 1).vertex_count(), 10);
  EXPECT_EQ(refine(tetra, 2).vertex_count(), 34);

  const Model rectangle = load_model(dataset("rectangle-3x1.xy"));
  ASSERT_EQ(rectangle.element_count(), 8);
  EXPECT_EQ(refine(rectangle, 5).element_count(), 256);
  EXPECT_EQ(refine(rectangle, 5).vertex_count(), 256);

  EXPECT_EQ(refine(tetra, 0).element_count(), 4);
  EXPECT_THROW(refine(tetra, -1), std::invalid_argument);
  EXPECT_THROW(refine(tetra, 13), std::invalid_argument);
}

TEST(ModelRefine, KeepsContentAndCentroid) {
  for (const char* name : {"dodecahedron-60.off", "tetrahedron.off", "cube.off", "pawn-312.off"}) {
    const Model model = load_model(dataset(name));
    const Model fine = refine(model, 2);  // constructed, so still closed and consistently oriented
    EXPECT_NEAR(fine.content(), model.content(), 1e-12 * model.content()) << name;
    EXPECT_NEAR((fine.centroid() - model.centroid()).norm(), 0.0, 1e-12 * model.radius_about(model.centroid()))
        << name;
    EXPECT_EQ(fine.reversed(), model.reversed()) << name;
  }
  for (const char* name : {"rectangle-3x1.xy", "lshape.xy", "triangle.xy", "ellipse-2x1-400.xy"}) {
    const Model model = load_model(dataset(name));
    const Model fine = refine(model, 3);
    EXPECT_NEAR(fine.content(), model.content(), 1e-12 * model.content()) << name;
    EXPECT_NEAR((fine.centroid() - model.centroid()).norm(), 0.0, 1e-12 * model.radius_about(model.centroid()))
        << name;
  }
}

TEST(ModelRefine, RewoundMeshStaysRewound) {
  const Model cube = holdfast::test::reversed(load_model(dataset("cube.off")));
  const Model fine = refine(cube, 1);
  EXPECT_TRUE(fine.reversed());
  for (int t = 0; t < fine.element_count(); ++t) {
    EXPECT_TRUE(fine.inward_normal(t).isApprox(cube.inward_normal(t / 4), 1e-15)) << t;
  }
}

TEST(ModelRefine, TwoDimensionalChildrenAreTheHalves) {
  const Model lshape = load_model(dataset("lshape.xy"));
  const Model fine = refine(lshape, 1);
  ASSERT_EQ(fine.element_count(), 12);
  for (int e = 0; e < lshape.element_count(); ++e) {
    const auto ends = lshape.element_vertices(e);
    const Eigen::Vector3d a = lshape.vertices()[ends[0]], b = lshape.vertices()[ends[1]];
    // Children 2e and 2e+1 are the halves a..m and m..b; their centres are the quarter points.
    EXPECT_TRUE(fine.centre(2 * e).isApprox(0.75 * a + 0.25 * b, 1e-15)) << e;
    EXPECT_TRUE(fine.centre(2 * e + 1).isApprox(0.25 * a + 0.75 * b, 1e-15)) << e;
    EXPECT_EQ(fine.inward_normal(2 * e), lshape.inward_normal(e)) << e;
    EXPECT_EQ(fine.inward_normal(2 * e + 1), lshape.inward_normal(e)) << e;
    EXPECT_DOUBLE_EQ(fine.element_size(2 * e), lshape.element_size(e) / 2) << e;
  }
  // The original vertices come first in their places: vertex i of the model is vertex 2i.
  for (int i = 0; i < lshape.vertex_count(); ++i) EXPECT_EQ(fine.vertices()[2 * i], lshape.vertices()[i]);
}

TEST(ModelRefine, ThreeDimensionalChildrenSplitTheParent) {
  const Model octa = holdfast::test::transformed(load_model(dataset("octahedron.off")),
                                                    holdfast::test::rotation(0.3, {1, 2, 3}), {0.5, -2, 3}, 1.7);
  const Model fine = refine(octa, 1);
  ASSERT_EQ(fine.element_count(), 32);
  // The old vertices keep their ids; new ones come after.
  for (int v = 0; v < octa.vertex_count(); ++v) EXPECT_EQ(fine.vertices()[v], octa.vertices()[v]);
  EXPECT_EQ(fine.vertex_count(), 6 + 12);
  for (int e = 0; e < octa.element_count(); ++e) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int c = 4 * e; c < 4 * e + 4; ++c) {
      EXPECT_NEAR(fine.element_size(c), octa.element_size(e) / 4, 1e-14 * octa.element_size(e)) << c;
      EXPECT_TRUE(fine.inward_normal(c).isApprox(octa.inward_normal(e), 1e-14)) << c;
      // Each child lies in the parent's plane.
      EXPECT_NEAR(octa.inward_normal(e).dot(fine.centre(c) - octa.centre(e)), 0.0, 1e-14) << c;
      mean += fine.centre(c) / 4;
    }
    EXPECT_TRUE(mean.isApprox(octa.centre(e), 1e-14)) << e;
  }
}
