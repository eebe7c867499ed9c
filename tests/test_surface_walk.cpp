// The surface walk of polish (solvers/polish/surface_walk.h): contacts moved along the contour or
// across the triangles, checked against positions worked out by hand.
#include "test_support.h"

#include <holdfast/model.h>
#include <holdfast/random.h>
#include <polish/surface_walk.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

using namespace holdfast;

namespace {

// Whether `point` lies on triangle `element` of `model` (within rounding): on its plane and on
// the inner side of each edge, computed apart from the walker.
bool on_triangle(const Model& model, int element, const Eigen::Vector3d& point) {
  const auto ids = model.element_vertices(element);
  const auto& v = model.vertices();
  const Eigen::Vector3d a = v[ids[0]], b = v[ids[1]], c = v[ids[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (std::abs((point - a).dot(n.normalized())) > 1e-12 * std::max(1.0, (b - a).norm())) return false;
  for (const auto& [p, q] : {std::pair(a, b), std::pair(b, c), std::pair(c, a)}) {
    if ((q - p).cross(point - p).dot(n) < -1e-12 * n.squaredNorm()) return false;
  }
  return true;
}

}  // namespace

// The unit square (0,0) (1,0) (1,1) (0,1): segment 0 runs along the bottom to the right,
// segment 1 up the right side, segment 3 down the left side.
TEST(SurfaceWalk, ContourCrossesFromSegmentToSegmentByArcLength) {
  const auto model = test::shared_dataset("square.xy");
  const SurfaceWalker walker(*model);
  const SurfacePlace middle = walker.place(0, Eigen::Vector3d(0.5, 0.0, 0.0));
  const Eigen::Vector3d along = walker.tangents(0)[0];
  EXPECT_TRUE(along.isApprox(Eigen::Vector3d::UnitX()));

  const SurfacePlace forward = walker.walk(middle, 0.75 * along);
  EXPECT_EQ(forward.element, 1);
  EXPECT_TRUE(walker.point(forward).isApprox(Eigen::Vector3d(1.0, 0.25, 0.0), 1e-15));
  EXPECT_EQ(walker.contact(forward).normal, model->inward_normal(1));

  const SurfacePlace backward = walker.walk(middle, -0.75 * along);
  EXPECT_EQ(backward.element, 3);
  EXPECT_TRUE(walker.point(backward).isApprox(Eigen::Vector3d(0.0, 0.25, 0.0), 1e-15));

  // Past three corners, and once around (the perimeter is 4) back to the start.
  const SurfacePlace far = walker.walk(middle, 2.75 * along);
  EXPECT_EQ(far.element, 3);
  EXPECT_NEAR((walker.point(far) - Eigen::Vector3d(0.0, 0.75, 0.0)).norm(), 0.0, 1e-15);
  const SurfacePlace around = walker.walk(middle, 4.0 * along);
  EXPECT_EQ(around.element, 0);
  EXPECT_NEAR((walker.point(around) - Eigen::Vector3d(0.5, 0.0, 0.0)).norm(), 0.0, 1e-15);
}

TEST(SurfaceWalk, ContourStopsAtAnElementItMayNotEnter) {
  const auto model = test::shared_dataset("square.xy");
  const SurfaceWalker walker(*model, {true, false, true, true});
  const SurfacePlace middle = walker.place(0, Eigen::Vector3d(0.5, 0.0, 0.0));
  const SurfacePlace stopped = walker.walk(middle, Eigen::Vector3d(0.75, 0.0, 0.0));
  EXPECT_EQ(stopped.element, 0);
  EXPECT_EQ(walker.point(stopped), Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(walker.walk(middle, Eigen::Vector3d(-0.75, 0.0, 0.0)).element, 3);  // the other way is open
}

// datasets/cube.off: the cube [-1, 1]^3; triangle 2 (vertices 4 5 6) lies on the top face z = 1,
// triangle 3 (4 6 7) beside it across the face's diagonal; triangles 6 and 7 make the side x = 1.
TEST(SurfaceWalk, MeshWalkIsStraightAcrossAFlatEdge) {
  const auto model = test::shared_dataset("cube.off");
  const SurfaceWalker walker(*model);
  const Eigen::Vector3d start = model->centre(2);
  const Eigen::Vector3d displacement = 0.8 * Eigen::Vector3d(-1.0, 1.0, 0.0).normalized();
  const SurfacePlace end = walker.walk(walker.place(2, start), displacement);
  EXPECT_EQ(end.element, 3);
  EXPECT_NEAR((walker.point(end) - (start + displacement)).norm(), 0.0, 1e-14);
}

TEST(SurfaceWalk, MeshWalkFoldsOverACreaseAndKeepsItsLength) {
  const auto model = test::shared_dataset("cube.off");
  const SurfaceWalker walker(*model);
  const Eigen::Vector3d start = model->centre(2);  // (1/3, -1/3, 1)
  ASSERT_TRUE(walker.tangents(2)[0].isApprox(Eigen::Vector3d::UnitX()));
  // 2/3 to the edge x = 1, then 1/2 down the side face.
  const SurfacePlace end = walker.walk(walker.place(2, start), Eigen::Vector3d(2.0 / 3.0 + 0.5, 0.0, 0.0));
  EXPECT_EQ(model->inward_normal(end.element), Eigen::Vector3d(-1.0, 0.0, 0.0));
  EXPECT_EQ(end.element, 7);
  EXPECT_NEAR((walker.point(end) - Eigen::Vector3d(1.0, -1.0 / 3.0, 0.5)).norm(), 0.0, 1e-14);
  // Once around the cube's belt (4 faces of 2) crosses 4 creases and 4 diagonals and comes back.
  const SurfacePlace around = walker.walk(walker.place(2, start), Eigen::Vector3d(8.0, 0.0, 0.0));
  EXPECT_EQ(around.element, 2);
  EXPECT_NEAR((walker.point(around) - start).norm(), 0.0, 1e-13);
}

TEST(SurfaceWalk, MeshWalkStopsOnTheEdgeOfAnElementItMayNotEnter) {
  const auto model = test::shared_dataset("cube.off");
  std::vector<bool> allowed(model->element_count(), true);
  allowed[7] = false;
  const SurfaceWalker walker(*model, allowed);
  const SurfacePlace end = walker.walk(walker.place(2, model->centre(2)), Eigen::Vector3d(1.5, 0.0, 0.0));
  EXPECT_EQ(end.element, 2);
  EXPECT_NEAR((walker.point(end) - Eigen::Vector3d(1.0, -1.0 / 3.0, 1.0)).norm(), 0.0, 1e-14);
}

// On a curved mesh every walk ends on its host triangle, never further (as the crow flies)
// than the length walked, and moves little for a small change of the displacement.
TEST(SurfaceWalk, MeshWalksOnThePawnStayOnTheSurfaceAndAreContinuous) {
  const auto model = test::shared_dataset("pawn-312.off");
  const SurfaceWalker walker(*model);
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int element = static_cast<int>(rng.below(model->element_count()));
    const auto tangents = walker.tangents(element);
    const double scale = walker.element_scale(element);
    const double u = (2.0 * rng.uniform() - 1.0) * 3.0, v = (2.0 * rng.uniform() - 1.0) * 3.0;
    const Eigen::Vector3d displacement = scale * (u * tangents[0] + v * tangents[1]);
    const SurfacePlace from = walker.place(element, model->centre(element));
    const SurfacePlace end = walker.walk(from, displacement);
    const Contact contact = walker.contact(end);
    EXPECT_TRUE(on_triangle(*model, contact.element, contact.point));
    EXPECT_EQ(contact.normal, model->inward_normal(contact.element));
    EXPECT_LE((contact.point - model->centre(element)).norm(), displacement.norm() * (1.0 + 1e-12));
    const Eigen::Vector3d nudged = displacement + 1e-7 * scale * tangents[0];
    EXPECT_LE((walker.point(walker.walk(from, nudged)) - contact.point).norm(), 1e-5 * scale);
  }
}

