// The LP check of Q1 (src/check): its two LPs against closed forms (hypercube, cross-polytope,
// simplex), its agreement with the kernel on the datasets and on random wrench sets, 2D and 3D,
// force closure or not, and that it catches a Q1 off by 1 % either way.
#include "test_support.h"

#include <check/lp_check.h>
#include <check/task_check.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/random.h>

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace holdfast;
using check::CheckOptions;
using check::CheckResult;
using check::LpStatus;

namespace {

Eigen::VectorXd random_unit(Rng& rng, int d) {
  Eigen::VectorXd u(d);
  for (int i = 0; i < d; ++i) u[i] = 2 * rng.uniform() - 1;
  return u.normalized();
}

// Fewer random rays than the command line's 64 keep the suite fast; the descent still runs.
CheckOptions quick_options() {
  CheckOptions options;
  options.random_directions = 16;
  return options;
}

std::string describe(const CheckResult& result) {
  return result.verdict + " (claimed " + std::to_string(result.claim.q1) + ", LP " + std::to_string(result.lp_q1) +
         ", s " + std::to_string(result.closure_s) + ")";
}

}  // namespace

// ----------------------------------------------------------------------- closed forms

// [-1, 1]^d: the ray along u leaves through the face of its largest coordinate, r(u) = 1/|u|_inf,
// and the plane it hits is that face, normal +-e_k. The uniform weights 1/2^d balance at the
// origin, and no weights can all be larger: s = 1/2^d.
TEST(LpCheckClosedForm, HypercubeRaysAndClosure) {
  Rng rng(3);
  for (int d : {3, 6}) {
    const Eigen::MatrixXd cube = test::hypercube_vertices(d);
    const check::ClosureLp closure = check::solve_closure_lp(cube);
    EXPECT_EQ(closure.status, LpStatus::optimal);
    EXPECT_NEAR(closure.s, 1.0 / (1 << d), 1e-13 * (1 << d));  // Ipopt's s errs by ~5e-14 n
    std::vector<Eigen::VectorXd> directions;
    for (int i = 0; i < 20; ++i) directions.push_back(random_unit(rng, d));
    directions.push_back(Eigen::VectorXd::Unit(d, 0));
    directions.push_back(Eigen::VectorXd::Ones(d).normalized());  // through a corner: r = sqrt(d)
    const std::vector<check::Ray> rays = check::shoot_rays(cube, directions);
    ASSERT_EQ(rays.size(), directions.size());
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const Eigen::VectorXd& u = directions[k];
      const double expected = 1.0 / u.cwiseAbs().maxCoeff();
      EXPECT_EQ(rays[k].status, LpStatus::optimal);
      EXPECT_NEAR(rays[k].distance, expected, 1e-14 * expected) << "d " << d << " ray " << k;
      EXPECT_NEAR(rays[k].primal_distance, expected, 1e-10 * expected);  // Ipopt alone
      EXPECT_GE(rays[k].dual_distance, expected * (1 - 1e-15));  // an upper bound by construction
      if (k < 21) {  // a face, not a corner: the hit normal is that face's
        Eigen::Index face;
        u.cwiseAbs().maxCoeff(&face);
        ASSERT_EQ(rays[k].hit_normal.size(), d);
        EXPECT_NEAR(std::abs(rays[k].hit_normal[face]), 1.0, 1e-9) << "d " << d << " ray " << k;
      }
    }
    EXPECT_NEAR(rays.back().distance, std::sqrt(d), 1e-10);  // a corner: no unique plane
    const CheckResult result = check::check_q1(cube, check::kernel_claim(cube), quick_options());
    EXPECT_TRUE(result.agrees) << describe(result);
    EXPECT_NEAR(result.lp_q1, 1.0, 1e-12);
    EXPECT_TRUE(result.lp_force_closure);
  }
}

// {x : |x|_1 <= 1}: r(u) = 1/|u|_1, Q1 = 1/sqrt(d) along (+-1, ..., +-1)/sqrt(d); s = 1/(2d).
TEST(LpCheckClosedForm, CrossPolytope) {
  Rng rng(5);
  for (int d : {3, 6}) {
    const Eigen::MatrixXd octahedron = test::cross_polytope_vertices(d);
    EXPECT_NEAR(check::solve_closure_lp(octahedron).s, 1.0 / (2 * d), 1e-12);
    std::vector<Eigen::VectorXd> directions;
    for (int i = 0; i < 20; ++i) directions.push_back(random_unit(rng, d));
    const auto rays = check::shoot_rays(octahedron, directions);
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const double expected = 1.0 / directions[k].lpNorm<1>();
      EXPECT_NEAR(rays[k].distance, expected, 1e-14 * expected) << "d " << d << " ray " << k;
    }
    // Without the kernel's directions the descent alone must reach a facet: from a random
    // start, the hit plane's normal is (+-1, ..., +-1)/sqrt(d), and the ray along it r = 1/sqrt(d).
    check::Claim blind;
    blind.q1 = 1.0 / std::sqrt(d);
    blind.force_closure = true;
    blind.source = "given";
    CheckOptions options = quick_options();
    options.random_directions = 4;
    const CheckResult result = check::check_q1(octahedron, blind, options);
    EXPECT_TRUE(result.agrees) << describe(result);
    EXPECT_NEAR(result.lp_q1, 1.0 / std::sqrt(d), 1e-12);
    EXPECT_EQ(result.critical_rays, 0);
    EXPECT_GT(result.descent_rays, 0);
  }
}

// d + 1 points around the origin: the weights that balance at the origin are unique (the
// barycentric coordinates of 0), so s is the smallest of them; each ray leaves through the
// facet whose plane it meets first, and Q1 is the nearest facet plane's distance.
TEST(LpCheckClosedForm, SimplexMatchesLinearAlgebra) {
  Rng rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    const int d = trial % 2 ? 6 : 3;
    Eigen::MatrixXd p = test::simplex_about_origin(rng, d);
    p.col(d) *= 0.5 + rng.uniform();
    Eigen::MatrixXd system(d + 1, d + 1);
    system << p, Eigen::RowVectorXd::Ones(d + 1);
    const Eigen::VectorXd barycentric = system.fullPivLu().solve(Eigen::VectorXd::Unit(d + 1, d));
    EXPECT_NEAR(check::solve_closure_lp(p).s, barycentric.minCoeff(), 1e-12) << "trial " << trial;

    // Facet j omits vertex j; its plane a . x = 1 (the origin is inside, so the offset is > 0).
    const std::vector<Eigen::VectorXd> planes = test::simplex_facet_planes(p);
    double q1 = 1e300;
    for (const auto& a : planes) q1 = std::min(q1, 1.0 / a.norm());
    std::vector<Eigen::VectorXd> directions;
    for (int i = 0; i < 10; ++i) directions.push_back(random_unit(rng, d));
    const auto rays = check::shoot_rays(p, directions);
    for (std::size_t k = 0; k < rays.size(); ++k) {
      double expected = 1e300;
      for (const auto& a : planes) {
        if (a.dot(directions[k]) > 0) expected = std::min(expected, 1.0 / a.dot(directions[k]));
      }
      EXPECT_NEAR(rays[k].distance, expected, 1e-13 * expected) << "trial " << trial << " ray " << k;
    }
    const CheckResult result = check::check_q1(p, check::kernel_claim(p), quick_options());
    EXPECT_TRUE(result.agrees) << describe(result);
    EXPECT_NEAR(result.lp_q1, q1, 1e-13 * q1);
  }
}

// ------------------------------------------------------------- degenerate and outside sets

TEST(LpCheck, OriginOutsideTheHull) {
  Eigen::MatrixXd shifted = test::hypercube_vertices(3);
  shifted.array() += 3.0;  // [2, 4]^3
  const check::ClosureLp closure = check::solve_closure_lp(shifted);
  EXPECT_NE(closure.status, LpStatus::failed);
  EXPECT_LT(closure.s, -0.01);
  // The line along e_x misses the cube; the diagonal enters at t = 2 sqrt3 and leaves at 4 sqrt3.
  // Ipopt says so, or gives up: either way no distance comes of it.
  const check::Ray missing = check::shoot_ray(shifted, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(missing.status == LpStatus::infeasible || missing.status == LpStatus::failed) << to_string(missing.status);
  EXPECT_NEAR(check::shoot_ray(shifted, Eigen::Vector3d::Ones()).distance, 4 * std::sqrt(3.0), 1e-10);
  const CheckResult result = check::check_q1(shifted, check::kernel_claim(shifted), quick_options());
  EXPECT_TRUE(result.agrees) << describe(result);
  EXPECT_EQ(result.lp_q1, 0.0);
  EXPECT_TRUE(result.rays.empty());  // s < 0 settles it
  EXPECT_FALSE(result.lp_force_closure);
}

// A cancel flag set before the check stops its first LP: no estimate, no agreement, and a
// verdict that says so (the flag set during a solve: CliInterrupt's tests, through Ipopt's
// intermediate callback).
TEST(LpCheck, ACancelFlagStopsTheCheck) {
  const Eigen::MatrixXd cube = test::hypercube_vertices(3);
  const std::atomic<bool> cancel{true};
  CheckOptions options = quick_options();
  options.ipopt.cancel = &cancel;
  const CheckResult result = check::check_q1(cube, check::kernel_claim(cube), options);
  EXPECT_TRUE(result.cancelled);
  EXPECT_FALSE(result.agrees);
  EXPECT_EQ(result.closure_status, LpStatus::cancelled);
  EXPECT_TRUE(result.rays.empty());
  EXPECT_TRUE(std::isnan(result.lp_q1));
  EXPECT_EQ(result.verdict, "interrupted: Ipopt was still on the force-closure LP, and no ray was shot");
  EXPECT_EQ(check::shoot_ray(cube, Eigen::Vector3d::UnitX(), options.ipopt).status, LpStatus::cancelled);
  // The task check's ray LPs alike: cancelled, measuring nothing, agreeing with nothing.
  const check::TaskCheck task = check::check_task_factor(cube, Eigen::Matrix3d::Identity(), 1.0, 0, options.ipopt);
  EXPECT_TRUE(task.cancelled);
  EXPECT_FALSE(task.agrees);
  EXPECT_TRUE(task.rays.empty());
  // Not cancelled, the same check agrees.
  EXPECT_TRUE(check::check_q1(cube, check::kernel_claim(cube), quick_options()).agrees);
}

TEST(LpCheck, OriginOffTheAffineHullIsInfeasible) {
  // A square in the plane z = 1: no weights of any sign put the origin in that plane.
  Eigen::MatrixXd lifted(3, 4);
  lifted << 1, -1, 0, 0, 0, 0, 1, -1, 1, 1, 1, 1;
  const check::ClosureLp closure = check::solve_closure_lp(lifted);
  EXPECT_EQ(closure.status, LpStatus::infeasible);
  EXPECT_EQ(closure.s, -std::numeric_limits<double>::infinity());
  const CheckResult result = check::check_q1(lifted, check::kernel_claim(lifted), quick_options());
  EXPECT_TRUE(result.agrees) << describe(result);
  EXPECT_EQ(result.lp_q1, 0.0);
}

// Seven frictionless contacts on the refined octahedron whose wrenches have rank 5 in 6D (the
// refined faces share the octahedron's 8 normals): the force-closure LP's equality rows are
// dependent. Mehrotra's algorithm diverged on it (s -> -1e21); the default strategy solves it.
TEST(LpCheck, RankDeficientForceClosureLp) {
  const Problem problem(test::shared_dataset("octahedron.off", 2), test::contact_settings(0.0), 7);
  Eigen::MatrixXd wrenches;
  problem.wrenches().gather({32, 43, 61, 68, 74, 118, 120}, wrenches);
  const check::ClosureLp closure = check::solve_closure_lp(wrenches / wrenches.colwise().norm().maxCoeff());
  EXPECT_EQ(closure.status, LpStatus::optimal);
  EXPECT_NEAR(closure.s, -0.1, 1e-12);
  const CheckResult result = check::check_q1(wrenches, check::kernel_claim(wrenches), quick_options());
  EXPECT_TRUE(result.agrees) << describe(result);
  check::IpoptSettings mehrotra;
  mehrotra.mehrotra = true;
  // Why it is off by default: it fails at the tolerance (then the retry at 1000 x it succeeds).
  EXPECT_TRUE(check::solve_closure_lp(wrenches / wrenches.colwise().norm().maxCoeff(), mehrotra).retried);
  EXPECT_FALSE(closure.retried);
}

// Degenerate force-closure LPs on which Ipopt fails at some tolerance: frictionless sets on the
// refined octahedron (dependent rows) and cube (the origin on H's boundary, one weight forced to
// 0). The LP is tried again with the other algorithm, then at 1000 x the tolerance. Both sets are
// flat, so the check itself solves the LP on W in a basis of its span, where it may not fail at all.
TEST(LpCheck, FailedSolvesAreTriedAgain) {
  struct Case {
    std::string model;
    std::vector<int> set;
    double tolerance;
  };
  for (const Case& c : {Case{"octahedron.off", {0, 8, 16, 45, 50, 95, 110}, 1e-15},
                        Case{"cube.off", {7, 16, 21, 26, 38, 39, 47}, 1e-13}}) {
    const Problem problem(test::shared_dataset(c.model, c.model == "cube.off" ? 1 : 2), test::contact_settings(0.0), 7);
    Eigen::MatrixXd wrenches;
    problem.wrenches().gather(c.set, wrenches);
    CheckOptions options = quick_options();
    options.ipopt.tolerance = c.tolerance;
    const check::ClosureLp closure =
        check::solve_closure_lp(wrenches / wrenches.colwise().norm().maxCoeff(), options.ipopt);
    EXPECT_TRUE(closure.retried) << c.model;
    EXPECT_NE(closure.status, LpStatus::failed) << c.model;
    const CheckResult result = check::check_q1(wrenches, check::kernel_claim(wrenches), options);
    EXPECT_NE(result.closure_status, LpStatus::failed) << c.model;
    EXPECT_TRUE(result.agrees) << c.model << ": " << describe(result);
    EXPECT_FALSE(result.lp_force_closure) << c.model;
  }
}

// A flat H around the origin: s > 0 (the origin is in its relative interior), but W spans only 2
// of the 3 dimensions, so the LP estimate is 0 with no ray and agrees with "not force closure".
TEST(LpCheck, FlatHullAroundTheOriginIsNotForceClosure) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.0), 4);
  Eigen::MatrixXd wrenches;
  problem.wrenches().gather({0, 1, 2, 3}, wrenches);
  const CheckResult result = check::check_q1(wrenches, check::kernel_claim(wrenches), quick_options());
  EXPECT_FALSE(result.claim.force_closure);
  EXPECT_EQ(result.span_dimension, 2);
  EXPECT_TRUE(result.rays.empty());
  EXPECT_GT(result.closure_s, 0.1);
  EXPECT_LT(result.lp_q1, 1e-12);
  EXPECT_FALSE(result.lp_force_closure);
  EXPECT_TRUE(result.agrees) << describe(result);
  // ... and a claim of a positive Q1 for it is caught.
  const CheckResult wrong = check::check_q1(wrenches, check::given_claim(wrenches, 0.01), quick_options());
  EXPECT_FALSE(wrong.agrees) << describe(wrong);
}

// The vertices of [-1, 1]^6 turned by a random rotation, then squashed along one of the turned
// axes by `thickness`: for thickness 0, W spans 5 dimensions (every point twice) and the uniform
// weights 1/64 balance, so s = 1/64 (no s can exceed 1/n); for thickness 1e-8, W spans all 6 and
// Q1 = 1e-8 (the box's half-width), found by the rays.
namespace {
Eigen::MatrixXd squashed_hypercube(double thickness, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd random(6, 6);
  for (Eigen::Index i = 0; i < random.size(); ++i) random(i) = 2 * rng.uniform() - 1;
  const Eigen::MatrixXd rotation = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
  Eigen::MatrixXd cube = test::hypercube_vertices(6);
  cube.row(5) *= thickness;
  return rotation * cube;
}
}  // namespace

TEST(LpCheck, FlatHullIsFoundByItsRankAndNeedsNoRay) {
  const Eigen::MatrixXd flat = squashed_hypercube(0.0, 11);
  const CheckResult result = check::check_q1(flat, check::kernel_claim(flat), quick_options());
  EXPECT_EQ(result.span_dimension, 5);
  EXPECT_TRUE(result.rays.empty());
  EXPECT_EQ(result.closure_status, LpStatus::optimal);
  EXPECT_NEAR(result.closure_s, 1.0 / 64, 1e-12);
  EXPECT_EQ(result.lp_q1, 0.0);
  EXPECT_FALSE(result.lp_force_closure);
  EXPECT_TRUE(result.agrees) << describe(result);
  const CheckResult wrong = check::check_q1(flat, check::given_claim(flat, 0.01), quick_options());
  EXPECT_FALSE(wrong.agrees);
  EXPECT_NE(wrong.verdict.find("span only 5 of 6 dimensions"), std::string::npos) << wrong.verdict;

  // Thin but not flat: all six dimensions, and the rays measure the width.
  const Eigen::MatrixXd thin = squashed_hypercube(1e-8, 11);
  const CheckResult measured = check::check_q1(thin, check::kernel_claim(thin), quick_options());
  EXPECT_EQ(measured.span_dimension, 6);
  EXPECT_FALSE(measured.rays.empty());
  EXPECT_NEAR(measured.lp_q1, 1e-8, measured.tolerance);
  EXPECT_TRUE(measured.lp_force_closure);
  EXPECT_TRUE(measured.agrees) << describe(measured);
}

TEST(LpCheck, FewerWrenchesThanTheDimensionPlusOneNeedNoLp) {
  const Eigen::MatrixXd six = Eigen::MatrixXd::Identity(6, 6) - Eigen::MatrixXd::Constant(6, 6, 1.0 / 6);
  const CheckResult result = check::check_q1(six, check::kernel_claim(six), quick_options());
  EXPECT_EQ(result.closure_status, LpStatus::skipped);
  EXPECT_EQ(result.lp_count, 0);
  EXPECT_TRUE(result.agrees) << describe(result);
  EXPECT_FALSE(check::check_q1(six, check::given_claim(six, 0.1), quick_options()).agrees);
  EXPECT_TRUE(check::check_q1(Eigen::MatrixXd(6, 0), check::Claim{}, quick_options()).agrees);
}

// ---------------------------------------------------------- agreement with the kernel

// Random sets on the reference objects, until both force-closure and other sets have been
// checked: every verdict agrees, and on force-closure sets the LP estimate and r(u*) match the
// kernel's Q1 far inside the tolerance (1e-11 here against the stated 1e-7).
void expect_agreement_on(const std::vector<std::string>& names, double mu, int points, int wanted, std::uint64_t seed) {
  Rng rng(seed);
  for (const auto& name : names) {
    const auto model = test::shared_dataset(name, name == "square.xy" || name == "cube.off" ? 2 : 0);
    const Problem problem(model, test::contact_settings(mu, 6), points);
    int closures = 0, others = 0;
    for (int trial = 0; trial < 400 && (closures < wanted || others < wanted); ++trial) {
      std::vector<int> set = test::random_subset(rng, model->element_count(), points);
      std::sort(set.begin(), set.end());
      Eigen::MatrixXd wrenches;
      problem.wrenches().gather(set, wrenches);
      const check::Claim claim = check::kernel_claim(wrenches);
      if ((claim.force_closure ? closures : others) >= wanted) continue;
      (claim.force_closure ? closures : others) += 1;
      const CheckResult result = check::check_q1(wrenches, claim, quick_options());
      EXPECT_TRUE(result.agrees) << name << ": " << describe(result);
      if (claim.force_closure) {
        EXPECT_NEAR(result.lp_q1, claim.q1, 1e-11 * claim.q1) << name;
        EXPECT_NEAR(result.critical_distance, claim.q1, 1e-11 * claim.q1) << name;
        EXPECT_TRUE(result.lp_force_closure) << name;
        EXPECT_LT(result.largest_gap, 1e-10) << name;
      } else {
        EXPECT_LE(result.closure_s, result.closure_threshold) << name;
        EXPECT_EQ(result.lp_q1, 0.0) << name;
      }
    }
    EXPECT_EQ(closures, wanted) << name << ": too few force-closure sets found";
    EXPECT_EQ(others, wanted) << name << ": too few other sets found";
  }
}

TEST(LpCheckAgreement, PlanarModels) {
  expect_agreement_on({"square.xy", "lshape.xy", "ellipse-2x1-400.xy"}, 0.3, 4, 3, 11);
}

TEST(LpCheckAgreement, Meshes) {
  expect_agreement_on({"cube.off", "tetrahedron-256.off", "pawn-312.off"}, 0.5, 6, 2, 13);
}

TEST(LpCheckAgreement, RandomWrenchSets) {
  Rng rng(17);
  int closures = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const int d = trial % 2 ? 6 : 3;
    const int n = d + 2 + static_cast<int>(rng.below(3 * d));
    Eigen::MatrixXd wrenches(d, n);
    for (Eigen::Index i = 0; i < wrenches.size(); ++i) wrenches.data()[i] = 2 * rng.uniform() - 1;
    // Shift half of them so that the origin is near or outside the hull's boundary.
    if (trial % 4 >= 2) wrenches.colwise() += Eigen::VectorXd::Constant(d, 0.3 + 0.4 * rng.uniform());
    const check::Claim claim = check::kernel_claim(wrenches);
    const CheckResult result = check::check_q1(wrenches, claim, quick_options());
    EXPECT_TRUE(result.agrees) << "trial " << trial << ": " << describe(result);
    if (claim.force_closure) {
      ++closures;
      EXPECT_NEAR(result.lp_q1, claim.q1, 1e-11 * claim.q1) << "trial " << trial;
    }
  }
  EXPECT_GE(closures, 4);
  EXPECT_LE(closures, 12);
}

// ---------------------------------------------------------------- catching wrong values

TEST(LpCheck, CatchesAQ1OnePercentOffEitherWay) {
  const Problem flat(test::shared_dataset("square.xy"), test::contact_settings(0.5), 4);
  const Problem solid(test::shared_dataset("cube.off"), test::contact_settings(0.5, 4), 6);
  const std::vector<std::pair<const Problem*, std::vector<int>>> sets = {{&flat, {0, 1, 2, 3}},
                                                                         {&solid, {0, 2, 4, 6, 8, 10}}};
  for (const auto& [problem, set] : sets) {
    Eigen::MatrixXd wrenches;
    problem->wrenches().gather(set, wrenches);
    const check::Claim kernel = check::kernel_claim(wrenches);
    ASSERT_TRUE(kernel.force_closure);
    const CheckResult right = check::check_q1(wrenches, check::given_claim(wrenches, kernel.q1), quick_options());
    EXPECT_TRUE(right.agrees) << describe(right);
    const CheckResult high = check::check_q1(wrenches, check::given_claim(wrenches, 1.01 * kernel.q1), quick_options());
    EXPECT_FALSE(high.agrees);
    EXPECT_NEAR(high.disagreement, -0.01 * kernel.q1, 1e-9 * kernel.q1);
    EXPECT_NE(high.verdict.find("too large"), std::string::npos) << high.verdict;
    const CheckResult low = check::check_q1(wrenches, check::given_claim(wrenches, 0.99 * kernel.q1), quick_options());
    EXPECT_FALSE(low.agrees);
    EXPECT_NEAR(low.disagreement, 0.01 * kernel.q1, 1e-9 * kernel.q1);
    EXPECT_NE(low.verdict.find("too small"), std::string::npos) << low.verdict;
    // A claim of "not force closure" for a force-closure set.
    const CheckResult none = check::check_q1(wrenches, check::given_claim(wrenches, 0.0), quick_options());
    EXPECT_FALSE(none.agrees);
    EXPECT_NE(none.verdict.find("not force closure"), std::string::npos) << none.verdict;
  }
}

// Without the kernel's critical directions, a claim too small is still caught by the LP alone
// when the random starts and their descent reach the nearest facet; a claim too large is caught
// as soon as any ray leaves H before it.
TEST(LpCheck, TooLargeIsCaughtWithoutTheKernelsDirections) {
  const Eigen::MatrixXd cube = test::hypercube_vertices(6);
  check::Claim claim;
  claim.q1 = 1.01;
  claim.force_closure = true;
  claim.source = "given";
  const CheckResult result = check::check_q1(cube, claim, quick_options());
  EXPECT_FALSE(result.agrees);
  EXPECT_NEAR(result.lp_q1, 1.0, 1e-12);  // the axis rays hit the faces at 1
}

TEST(LpCheck, NegativeOrNonFiniteGivenQ1IsRefused) {
  const Eigen::MatrixXd cube = test::hypercube_vertices(3);
  EXPECT_THROW(check::given_claim(cube, -0.1), std::invalid_argument);
  EXPECT_THROW(check::given_claim(cube, std::nan("")), std::invalid_argument);
  EXPECT_THROW(check::given_claim(cube, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// ------------------------------------------------------------------ options and behaviour

TEST(LpCheck, BadOptionsNameTheValue) {
  const Eigen::MatrixXd cube = test::hypercube_vertices(3);
  const check::Claim claim = check::kernel_claim(cube);
  const auto message = [&](const CheckOptions& options) {
    try {
      check::check_q1(cube, claim, options);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("(nothing thrown)");
  };
  CheckOptions options;
  options.random_directions = -1;
  EXPECT_TRUE(test::contains(message(options), "random directions")) << message(options);
  options = {};
  options.relative_tolerance = -1e-7;
  EXPECT_TRUE(test::contains(message(options), "relative tolerance")) << message(options);
  options = {};
  options.ipopt.tolerance = 0.0;
  EXPECT_TRUE(test::contains(message(options), "Ipopt tolerance")) << message(options);
  options = {};
  options.ipopt.max_iterations = 0;
  EXPECT_TRUE(test::contains(message(options), "iteration limit")) << message(options);
  EXPECT_THROW(check::shoot_ray(cube, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(check::shoot_ray(cube, Eigen::VectorXd::Ones(6)), std::invalid_argument);
}

TEST(LpCheck, SameSeedSameResultOtherSeedOtherRays) {
  Rng rng(23);
  Eigen::MatrixXd wrenches(6, 30);
  for (Eigen::Index i = 0; i < wrenches.size(); ++i) wrenches.data()[i] = 2 * rng.uniform() - 1;
  const check::Claim claim = check::kernel_claim(wrenches);
  CheckOptions options = quick_options();
  const CheckResult first = check::check_q1(wrenches, claim, options);
  const CheckResult again = check::check_q1(wrenches, claim, options);
  ASSERT_EQ(first.rays.size(), again.rays.size());
  for (std::size_t k = 0; k < first.rays.size(); ++k) {
    EXPECT_EQ(first.rays[k].direction, again.rays[k].direction);
    EXPECT_EQ(first.rays[k].distance, again.rays[k].distance);
  }
  EXPECT_EQ(first.lp_q1, again.lp_q1);
  options.seed = 2;
  const CheckResult other = check::check_q1(wrenches, claim, options);
  const auto first_random = [](const CheckResult& result) {
    for (const auto& ray : result.rays) {
      if (ray.source == check::RaySource::random) return ray.direction;
    }
    return Eigen::VectorXd();
  };
  EXPECT_NE(first_random(first), first_random(other));
  EXPECT_TRUE(other.agrees);
}

// MUMPS is not thread-safe; the check serialises Ipopt, so concurrent checks give exactly the
// serial results.
TEST(LpCheck, ConcurrentChecksGiveTheSerialResults) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.5, 4), 7);
  const std::vector<std::vector<int>> sets = {{0, 45, 90, 135, 180, 225, 300}, {5, 50, 95, 140, 185, 230, 305}};
  std::vector<Eigen::MatrixXd> wrenches(sets.size());
  std::vector<double> serial;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    problem.wrenches().gather(sets[i], wrenches[i]);
    serial.push_back(check::check_q1(wrenches[i], check::kernel_claim(wrenches[i]), quick_options()).lp_q1);
  }
  std::vector<double> parallel(sets.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    threads.emplace_back([&, i] {
      parallel[i] = check::check_q1(wrenches[i], check::kernel_claim(wrenches[i]), quick_options()).lp_q1;
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(parallel, serial);
}

// Ipopt prints nothing, and an ipopt.opt in the working folder (which Ipopt reads by default)
// changes nothing.
TEST(LpCheck, SilentAndDeafToIpoptOptionsFiles) {
  const Eigen::MatrixXd cube = test::hypercube_vertices(3);
  const auto before = std::filesystem::current_path();
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/ipopt.opt", "print_level 12\nmax_iter 1\ntol 0.5\n");
  std::filesystem::current_path(dir);
  testing::internal::CaptureStdout();
  const CheckResult result = check::check_q1(cube, check::kernel_claim(cube), quick_options());
  std::fflush(stdout);
  const std::string printed = testing::internal::GetCapturedStdout();
  std::filesystem::current_path(before);
  EXPECT_EQ(printed, "");
  EXPECT_TRUE(result.agrees) << describe(result);
  EXPECT_NEAR(result.lp_q1, 1.0, 1e-12);
}
