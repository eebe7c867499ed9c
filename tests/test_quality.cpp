#include "test_support.h"

#include <holdfast/contact.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/random.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <memory>

using namespace holdfast;

namespace {

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

Eigen::MatrixXd set_wrenches(const Problem& problem, const std::vector<int>& set) {
  Eigen::MatrixXd w;
  problem.wrenches().gather(set, w);
  return w;
}

}  // namespace

TEST(Quality, HypercubeHasUnitBallAndVolumeTwoToTheD) {
  for (int d : {3, 6}) {
    const Quality q = compute_quality(test::hypercube_vertices(d));
    EXPECT_TRUE(q.force_closure);
    EXPECT_NEAR(q.q1, 1.0, 1e-12);
    EXPECT_NEAR(q.q2, std::pow(2.0, d), 1e-9);
    EXPECT_NEAR(q.q3, 1.0 / std::pow(2.0, d), 1e-12);
    EXPECT_NEAR(q.signed_q1, 1.0, 1e-12);
  }
}

TEST(Quality, CrossPolytopeClosedForm) {
  for (int d : {3, 6}) {
    const Quality q = compute_quality(test::cross_polytope_vertices(d));
    EXPECT_NEAR(q.q1, 1.0 / std::sqrt(d), 1e-12);
    EXPECT_NEAR(q.q2, std::pow(2.0, d) / factorial(d), 1e-12);
  }
}

TEST(Quality, SimplexAroundTheOriginMatchesLinearAlgebra) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int d = trial % 2 ? 6 : 3;
    // d + 1 points whose convex weights 1/(d+1) put the origin strictly inside.
    const Eigen::MatrixXd p = test::simplex_about_origin(rng, d);
    const Quality q = compute_quality(p);
    // Volume |det(p_i - p_0)| / d!; each facet omits one vertex.
    Eigen::MatrixXd edges(d, d);
    for (int i = 1; i <= d; ++i) edges.col(i - 1) = p.col(i) - p.col(0);
    EXPECT_NEAR(q.q2, std::abs(edges.determinant()) / factorial(d), 1e-9 * q.q2);
    double q1 = 1e300;
    for (const auto& a : test::simplex_facet_planes(p)) q1 = std::min(q1, 1.0 / a.norm());
    EXPECT_NEAR(q.q1, q1, 1e-9 * q1);
  }
}

TEST(Quality, OriginOutsideGivesMinusTheDistance) {
  Eigen::MatrixXd cube = test::hypercube_vertices(3);
  cube.array() += 2.0;  // [1, 3]^3: nearest point (1, 1, 1)
  const Quality q = compute_quality(cube);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.q1, 0.0);
  EXPECT_NEAR(q.signed_q1, -std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(q.q2, 8.0, 1e-12);  // the volume does not need the origin inside
  EXPECT_EQ(q.q3, 0.0);
}

TEST(Quality, FlatSetsAreNotForceClosure) {
  // A square in the plane z = 0 around the origin: the origin is in H, but H is flat.
  Eigen::MatrixXd flat(3, 4);
  flat << 1, -1, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0;
  Quality q = compute_quality(flat);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.q1, 0.0);
  EXPECT_EQ(q.q2, 0.0);
  EXPECT_EQ(q.signed_q1, 0.0);
  // The same square lifted to z = 2: minus the distance 2.
  flat.row(2).setConstant(2.0);
  q = compute_quality(flat);
  EXPECT_NEAR(q.signed_q1, -2.0, 1e-12);
  EXPECT_EQ(q.q2, 0.0);
  // Fewer points than the dimension plus one, and a single point.
  q = compute_quality(Eigen::MatrixXd::Identity(6, 6));
  EXPECT_EQ(q.q1, 0.0);
  EXPECT_EQ(q.q2, 0.0);
  EXPECT_NEAR(q.signed_q1, -1.0 / std::sqrt(6.0), 1e-12);
  q = compute_quality(Eigen::MatrixXd::Ones(6, 1));
  EXPECT_NEAR(q.signed_q1, -std::sqrt(6.0), 1e-12);
}

TEST(Quality, BallOnlySkipsTheVolumeButNotTheBall) {
  Rng rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::MatrixXd p(6, 20);
    for (int i = 0; i < p.size(); ++i) p.data()[i] = 2 * rng.uniform() - (trial % 2 ? 0.7 : 1.0);
    const Quality all = compute_quality(p, QualityParts::all);
    const Quality ball = compute_quality(p, QualityParts::ball_only);
    EXPECT_EQ(all.q1, ball.q1);
    EXPECT_EQ(all.signed_q1, ball.signed_q1);
    EXPECT_EQ(all.force_closure, ball.force_closure);
    EXPECT_EQ(ball.q2, 0.0);
  }
}

// SPEC example: a frictionless square held at its four edge midpoints is not force closure
// (all four normal forces pass through the centre: no torque can be resisted).
TEST(Quality, FrictionlessSquareAtMidpointsIsNotForceClosure) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.0), 4);
  const Quality q = problem.report({0, 1, 2, 3});
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.q1, 0.0);
  EXPECT_EQ(q.q2, 0.0);      // the four wrenches lie in the plane tau = 0
  EXPECT_EQ(q.signed_q1, 0.0);  // ... which contains the origin
}

// Worked out by hand. Square [0,1]^2, centroid (1/2, 1/2), rho = sqrt(2)/2, lambda = sqrt(2).
// At each midpoint p = c - n/2 the edges n +- mu t give torque (p - c) x f = -+ mu/2, so the
// eight wrenches are two squares of area 5/2 in the planes tau = -+a, a = mu lambda / 2,
// rotated against each other: an antiprism. For mu = 1/2, a = sqrt(2)/4; its flat faces are
// nearest (the slanted ones are at 3a / sqrt(10 a^2 + 1/4) = 0.866), so Q1 = a. The prismatoid
// formula V = h/6 (A_low + A_high + 4 A_mid), with A_mid = 3, gives Q2 = (2a/6)(17) = 17a/3.
TEST(Quality, FrictionalSquareAtMidpointsClosedForm) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.5), 4);
  const Quality q = problem.report({0, 1, 2, 3});
  const double a = std::sqrt(2.0) / 4.0;
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.q1, a, 1e-14);
  EXPECT_NEAR(q.q2, 17.0 * a / 3.0, 1e-14);
  EXPECT_NEAR(q.q3, 3.0 / 17.0, 1e-14);
}

// Worked out by hand. Twelve frictionless contacts on the cube [-1,1]^3, two per face at
// +-b along one tangent, chosen so that face pair x gives forces +-e_x with torques +-c e_z,
// pair y gives +-e_y with +-c e_x and pair z gives +-e_z with +-c e_y (c = lambda b,
// lambda = 1/sqrt(3)). H is the free sum of three rectangles [-1,1] x [-c,c] in orthogonal
// planes: its facets pick one edge of each rectangle, at distance 1/sqrt(sum 1/d_i^2), so
// Q1 = min(1, c)/sqrt(3); its volume is (2! 2! 2! / 6!) (4c)^3.
TEST(Quality, FrictionlessCubeFreeSumClosedForm) {
  const Model cube = load_model(test::dataset("cube.off"));
  const double b = 0.5;
  std::vector<Contact> contacts;
  for (double s : {-1.0, 1.0}) {
    for (double t : {-b, b}) {
      contacts.push_back({Eigen::Vector3d(s, t, 0), Eigen::Vector3d(-s, 0, 0)});
      contacts.push_back({Eigen::Vector3d(0, s, t), Eigen::Vector3d(0, -s, 0)});
      contacts.push_back({Eigen::Vector3d(t, 0, s), Eigen::Vector3d(0, 0, -s)});
    }
  }
  const ContactSettings settings = test::contact_settings(0.0);
  auto table = std::make_shared<const WrenchTable>(contacts, 3, settings, torque_frame(cube, settings));
  std::vector<int> all(contacts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const Quality q = Evaluator(table).evaluate(all);
  const double c = b / std::sqrt(3.0);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.q1, std::min(1.0, c) / std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(q.q2, 8.0 / 720.0 * std::pow(4 * c, 3), 1e-14);
}

TEST(Quality, AgreesWithBruteForceOnPlanarModels) {
  Rng rng(11);
  int closures = 0, checks = 0;
  for (const std::string name : {"square.xy", "triangle.xy", "lshape.xy", "rectangle-3x1.xy", "ellipse-2x1-400.xy"}) {
    const auto model = test::shared_dataset(name);
    for (double mu : {0.0, 0.1, 0.4}) {
      const int m = std::min(4, model->element_count());
      const Problem problem(model, test::contact_settings(mu), m);
      for (int trial = 0; trial < 12; ++trial) {
        const auto set = test::random_subset(rng, model->element_count(), 2 + static_cast<int>(rng.below(m - 1)));
        const Quality q = problem.report(set);
        const Eigen::MatrixXd w = set_wrenches(problem, set);
        const double expected = test::brute_force_q1(w);
        EXPECT_NEAR(q.q1, expected, 1e-9 * expected + 1e-12) << name << " mu " << mu;
        const double volume = test::brute_force_volume_3d(w);
        EXPECT_NEAR(q.q2, volume, 1e-9 * volume + 1e-12) << name << " mu " << mu;
        closures += q.force_closure;
        ++checks;
      }
    }
  }
  EXPECT_GT(closures, checks / 10);  // the comparison covered force-closure sets, not only zeros
}

TEST(Quality, AgreesWithBruteForceOnMeshes) {
  Rng rng(5);
  int closures = 0;
  struct Case {
    std::string name;
    double mu;
    int edges, points;
  };
  for (const Case& c : {Case{"octahedron.off", 0.0, 3, 8}, Case{"cube.off", 0.0, 3, 9}, Case{"pawn-312.off", 0.0, 3, 8},
                        Case{"cube.off", 0.3, 3, 4}, Case{"tetrahedron.off", 0.5, 4, 4},
                        Case{"dodecahedron-60.off", 0.2, 3, 4}}) {
    const auto model = test::shared_dataset(c.name);
    const Problem problem(model, test::contact_settings(c.mu, c.edges), c.points);
    for (int trial = 0; trial < 6; ++trial) {
      const auto set = test::random_subset(rng, model->element_count(), c.points);
      const Quality q = problem.report(set);
      const double expected = test::brute_force_q1(set_wrenches(problem, set));
      EXPECT_NEAR(q.q1, expected, 1e-9 * expected + 1e-12) << c.name;
      closures += q.force_closure;
    }
  }
  EXPECT_GT(closures, 3);
}

TEST(Quality, EvaluatorCountsEvaluationsButNotReports) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.5), 3);
  EXPECT_EQ(problem.evaluations(), 0);
  problem.evaluate({0, 1, 2});
  problem.evaluate({1, 2, 3});
  problem.report({0, 1, 2});
  EXPECT_EQ(problem.evaluations(), 2);
}

TEST(Quality, OrderOfTheSetDoesNotChangeABit) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1), 6);
  const Quality a = problem.report({5, 80, 120, 200, 260, 300});
  const Quality b = problem.report({300, 120, 5, 260, 80, 200});
  EXPECT_EQ(a.q1, b.q1);
  EXPECT_EQ(a.q2, b.q2);
  EXPECT_EQ(a.signed_q1, b.signed_q1);
}

TEST(Quality, ScoresRankForceClosureFirst) {
  const Problem signed_problem(test::shared_dataset("square.xy"), test::contact_settings(0.5), 2);
  Quality closure;
  closure.force_closure = true;
  closure.q1 = 0.01;
  closure.signed_q1 = 0.01;
  Quality near, far;
  near.signed_q1 = -0.1;
  far.signed_q1 = -0.5;
  EXPECT_TRUE(is_better(signed_problem.score(closure), signed_problem.score(near)));
  EXPECT_TRUE(is_better(signed_problem.score(near), signed_problem.score(far)));
  const Problem paper(test::shared_dataset("square.xy"), test::contact_settings(0.5), 2, Measure::q1, {}, NonClosureRanking::zero);
  EXPECT_FALSE(is_better(paper.score(near), paper.score(far)));
  EXPECT_FALSE(is_better(paper.score(far), paper.score(near)));
  // Differences within rounding do not count as better.
  EXPECT_FALSE(is_better(Score{true, 1.0 + 1e-15}, Score{true, 1.0}));
  EXPECT_TRUE(is_better(Score{true, 1.0 + 1e-9}, Score{true, 1.0}));
}

// Frictionless contacts on segments 0, 3, 4 and 5 of the L-shape: the wrench segments between
// 0 and 3 and between 4 and 5 cross at (0, 0, 0.174), so the four wrenches are coplanar. qhull
// alone returns a sliver hull here (Q1 0.167 with no interior); the kernel must not.
TEST(Quality, CoplanarWrenchesAreFlatEvenWhereQhullIsNot) {
  const Problem problem(test::shared_dataset("lshape.xy"), test::contact_settings(0.0), 4);
  const Quality q = problem.report({0, 3, 4, 5});
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.q1, 0.0);
  EXPECT_EQ(q.q2, 0.0);
  // The origin lies off their plane: minus a distance between that to the plane and that to
  // the nearest wrench.
  const Eigen::MatrixXd w = set_wrenches(problem, {0, 3, 4, 5});
  const Eigen::Vector3d u = w.col(1) - w.col(0);
  const Eigen::Vector3d v = w.col(2) - w.col(0);
  const Eigen::Vector3d normal = u.cross(v).normalized();
  EXPECT_NEAR(normal.dot(w.col(3) - w.col(0)), 0.0, 1e-14);  // coplanar indeed
  const double to_plane = std::abs(normal.dot(w.col(0)));
  EXPECT_LE(q.signed_q1, -to_plane + 1e-12);
  EXPECT_GE(q.signed_q1, -std::sqrt(w.colwise().squaredNorm().minCoeff()) - 1e-12);
  EXPECT_GT(to_plane, 0.1);
}

// The critical directions bound signed Q1 from above, and the first one attains it: the nearest
// facet's normal for force-closure sets, the direction from the nearest point otherwise.
TEST(Quality, CriticalDirectionsBoundSignedQ1AndTheFirstAttainsIt) {
  Rng rng(11);
  int closure = 0, outside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int d = trial % 2 ? 6 : 3;
    Eigen::MatrixXd p(d, 3 * d);
    for (int i = 0; i < p.size(); ++i) p.data()[i] = 2 * rng.uniform() - (trial % 3 ? 1.0 : 0.4);
    Directions directions;
    const Quality q = compute_quality(p, QualityParts::ball_only, Kernel::hull, &directions);
    ASSERT_FALSE(directions.empty());
    EXPECT_LE(directions.size(), static_cast<std::size_t>(kMaxCriticalDirections));
    for (std::size_t k = 0; k < directions.size(); ++k) {
      EXPECT_NEAR(directions[k].norm(), 1.0, 1e-12);
      const double support = (p.transpose() * directions[k]).maxCoeff();
      if (k == 0) {
        EXPECT_NEAR(support, q.signed_q1, 1e-12);
      } else {
        EXPECT_GE(support, q.signed_q1 - 1e-12);
      }
    }
    (q.force_closure ? closure : outside)++;
  }
  EXPECT_GT(closure, 5);
  EXPECT_GT(outside, 5);
}
