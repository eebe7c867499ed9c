// The L-infinity force norm (SPEC section 3, Force norm) against independent computations: the
// Minkowski sum's points enumerated here and hulled by qhull here, its support function summed
// here, and the LP check's linf ray LP; on every bundled model, degenerate sets included.
#include "test_support.h"

#include <check/lp_check.h>
#include <holdfast/linf_quality.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>
#include <holdfast/support_bound.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

using namespace holdfast;

namespace {

// Every sum of one point per contact from {0, its edges}, by recursion (not the kernel's odometer).
void add_sums(const Eigen::MatrixXd& w, int k, int contact, const Eigen::VectorXd& partial, std::vector<Eigen::VectorXd>& out) {
  if (contact * k == w.cols()) {
    out.push_back(partial);
    return;
  }
  add_sums(w, k, contact + 1, partial, out);
  for (int j = 0; j < k; ++j) add_sums(w, k, contact + 1, partial + w.col(contact * k + j), out);
}

struct SumHull {
  double min_facet_distance = 0.0;  // signed, > 0 when the origin is strictly inside
  double volume = 0.0;
};

// qhull on the enumerated sums, with qhull's own defaults ('Qt' triangulated output); a flat sum
// (qhull refuses it) has no interior: Q1 and the volume are 0.
SumHull sum_hull(const Eigen::MatrixXd& w, int k) {
  std::vector<Eigen::VectorXd> sums;
  add_sums(w, k, 0, Eigen::VectorXd::Zero(w.rows()), sums);
  Eigen::MatrixXd points(w.rows(), static_cast<Eigen::Index>(sums.size()));
  for (std::size_t i = 0; i < sums.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = sums[i];
  orgQhull::Qhull qhull;
  std::ostringstream quiet;
  qhull.setErrorStream(&quiet);
  qhull.setOutputStream(&quiet);
  SumHull hull;
  try {
    qhull.runQhull("", static_cast<int>(points.rows()), static_cast<int>(points.cols()), points.data(), "Qt");
  } catch (const orgQhull::QhullError&) {
    return hull;
  }
  hull.min_facet_distance = std::numeric_limits<double>::infinity();
  for (const auto& facet : qhull.facetList()) {
    hull.min_facet_distance = std::min(hull.min_facet_distance, -facet.hyperplane().offset());
  }
  hull.volume = qhull.volume();
  return hull;
}

// h(u) = sum over contacts of max(0, max_j u.w_cj), written out.
double sum_support(const Eigen::MatrixXd& w, int k, const Eigen::VectorXd& u) {
  double h = 0.0;
  for (Eigen::Index c = 0; c < w.cols(); c += k) {
    double best = 0.0;
    for (int j = 0; j < k; ++j) best = std::max(best, u.dot(w.col(c + j)));
    h += best;
  }
  return h;
}

Eigen::MatrixXd gathered(const Problem& problem, std::vector<int> set) {
  std::sort(set.begin(), set.end());
  Eigen::MatrixXd w;
  problem.wrenches().gather(set, w);
  return w;
}

ContactSettings linf_settings(double mu, int cone_edges = 8) {
  ContactSettings settings = test::contact_settings(mu, cone_edges);
  settings.force_norm = ForceNorm::linf;
  return settings;
}

struct Model3 {
  std::string name;
  double mu;
  int cone_edges;
  int max_points;
};

// Every bundled model; the 3D ones with cones small enough for the enumerated 6D hull (at most
// 343 sums: the fast kernel's larger sets meet the LP below).
const std::vector<Model3>& models() {
  static const std::vector<Model3> all = {
      {"square.xy", 0.5, 8, 6},          {"triangle.xy", 0.2, 8, 5},       {"lshape.xy", 0.3, 8, 6},
      {"rectangle-3x1.xy", 0.0, 8, 6},   {"rectangle-3x1-256.xy", 0.4, 8, 6}, {"ellipse-2x1-400.xy", 0.1, 8, 6},
      {"cube.off", 0.3, 4, 3},           {"tetrahedron.off", 0.5, 6, 3},   {"octahedron.off", 0.0, 8, 7},
      {"dodecahedron-60.off", 0.2, 4, 3}, {"dodecahedron-960.off", 0.3, 3, 4}, {"pawn-312.off", 0.4, 6, 3},
      {"pawn-1248.off", 0.2, 3, 4},      {"tetrahedron-256.off", 0.25, 5, 3},
  };
  return all;
}

void expect_relative(double actual, double expected, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::abs(expected) + 1e-12) << what;
}

}  // namespace

TEST(LinfQuality, SquareGivesTheMinkowskiSumsBall) {
  // The done-when set: l1 gives 0.25, the Minkowski sum 0.95346... (SPEC section 3).
  ContactSettings settings = linf_settings(0.5);
  settings.lambda = 1.0;
  const Problem linf(test::shared_dataset("square.xy"), settings, 4);
  settings.force_norm = ForceNorm::l1;
  const Problem l1(test::shared_dataset("square.xy"), settings, 4);
  const Quality a = linf.report({0, 1, 2, 3}), b = l1.report({0, 1, 2, 3});
  EXPECT_TRUE(a.force_closure);
  EXPECT_NEAR(b.q1, 0.25, 1e-12);
  EXPECT_NEAR(a.q1, 0.95346, 1e-5);
  const SumHull hull = sum_hull(gathered(linf, {0, 1, 2, 3}), 2);
  expect_relative(a.q1, hull.min_facet_distance, "square");
  expect_relative(a.q2, hull.volume, "square volume");
  EXPECT_TRUE(a.volume_computed);
}

TEST(LinfQuality, AgreesWithTheEnumeratedHullOnEveryModel) {
  int closures = 0, open = 0;
  for (const auto& entry : models()) {
    const auto model = test::shared_dataset(entry.name);
    const Problem problem(model, linf_settings(entry.mu, entry.cone_edges), 1);
    ContactSettings l1_settings = linf_settings(entry.mu, entry.cone_edges);
    l1_settings.force_norm = ForceNorm::l1;
    const Problem l1(model, l1_settings, 1);
    const int k = problem.wrenches().edges_per_contact();
    Rng rng(41);
    for (int m = 1; m <= entry.max_points; ++m) {
      for (int trial = 0; trial < 3; ++trial) {
        const std::vector<int> set = test::random_subset(rng, model->element_count(), m);
        const std::string what = entry.name + " m=" + std::to_string(m) + " trial " + std::to_string(trial);
        const Eigen::MatrixXd w = gathered(problem, set);
        Directions directions;
        const Quality fast = compute_linf_quality(w, k, QualityParts::ball_only, Kernel::fast, &directions);
        const Quality hull = compute_linf_quality(w, k, QualityParts::all, Kernel::hull);
        const Quality reference_l1 = l1.report(set);
        EXPECT_EQ(fast.force_closure, reference_l1.force_closure) << what;
        EXPECT_EQ(hull.force_closure, reference_l1.force_closure) << what;
        EXPECT_GE(fast.q1, reference_l1.q1 * (1 - 1e-12)) << what;  // the L1 set lies inside the sum
        const SumHull reference = sum_hull(w, k);
        expect_relative(hull.q2, reference.volume, what + " volume");
        const double q1 = reference_l1.force_closure ? reference.min_facet_distance : 0.0;
        expect_relative(fast.q1, q1, what);
        expect_relative(hull.q1, q1, what + " (hull kernel)");
        if (fast.force_closure) {
          ++closures;
          ASSERT_FALSE(directions.empty()) << what;
          // The nearest facet's normal supports the sum at Q1.
          expect_relative(sum_support(w, k, directions.front()), fast.q1, what + " h(u*)");
          EXPECT_EQ(fast.signed_q1, fast.q1) << what;
        } else {
          ++open;
          EXPECT_EQ(fast.q1, 0.0) << what;
          EXPECT_EQ(fast.signed_q1, reference_l1.signed_q1) << what;  // ranked by the L1 signed Q1
        }
      }
    }
  }
  EXPECT_GT(closures, 40);
  EXPECT_GT(open, 20);
}

TEST(LinfQuality, DegenerateSetsAgreeWithTheHull) {
  // Contacts on one face of the cube, repeated elements' neighbours, frictionless contacts: flat
  // or nearly flat wrench sets, and sums with many coplanar points.
  // (Nearly flat sums, mu down to 1e-9: NearlyFlatSumsScaleWithMuAndMeetTheLp.)
  const auto cube = test::shared_dataset("cube.off");
  for (double mu : {0.0, 0.2}) {
    const Problem problem(cube, linf_settings(mu, 4), 1);
    const int k = problem.wrenches().edges_per_contact();
    for (const std::vector<int>& set : std::vector<std::vector<int>>{{0, 1}, {0, 1, 2, 3}, {0, 2, 4, 6, 8, 10},
                                                                      {0, 1, 4, 5, 8, 9}, {0, 3, 5, 6, 9, 10}}) {
      if (static_cast<long long>(std::pow(k + 1, set.size())) > kMaxSumPoints) continue;
      const Eigen::MatrixXd w = gathered(problem, set);
      const Quality fast = compute_linf_quality(w, k, QualityParts::all, Kernel::fast);
      const Quality hull = compute_linf_quality(w, k, QualityParts::all, Kernel::hull);
      const std::string what = "mu " + std::to_string(mu) + " set of " + std::to_string(set.size());
      expect_relative(fast.q1, hull.q1, what);
      if (fast.force_closure) expect_relative(fast.q1, sum_hull(w, k).min_facet_distance, what);
    }
  }
}

TEST(LinfQuality, NearlyFlatSumsScaleWithMuAndMeetTheLp) {
  // Contacts whose normal wrenches span fewer dimensions than the space, held by friction only:
  // the sum is about mu as thick across them as along them, and Q1 is c mu (+ O(mu^3): 1.3e-6
  // relative at mu 1e-3 on the rectangle). c comes from mu 1e-3, where the sum is round enough for
  // qhull on the enumerated sums (here, unwhitened); below, the kernel's inner polytope meets the
  // sum's slivers: the fast kernel iterates on the whitened sum, and where its last points stand
  // too close to add, it and the hull kernel hull the sums in W's whitened basis (qhull's joggle:
  // 1e-7 relative, README "Force norm"). Checked against the closed form c mu, the sum's support
  // along the reported normal, and the linf ray LP, whose dual bound Ipopt finds to about 1e-13 of
  // the wrench scale (1.4e-4 of Q1 at mu 1e-9 on the cube).
  struct Case {
    std::string model;
    std::vector<int> set;
    int cone_edges;
  };
  const std::vector<Case> cases = {
      {"cube.off", {0, 1, 2, 3}, 4},          // two opposite faces: thin across fx, fy, tz
      {"rectangle-3x1.xy", {0, 2, 4, 6}, 8},  // both long sides: thin across fx
      {"rectangle-3x1.xy", {0, 1, 4, 6}, 8},
  };
  for (const Case& entry : cases) {
    const auto model = test::shared_dataset(entry.model);
    auto wrenches_at = [&](double mu) {
      const Problem problem(model, linf_settings(mu, entry.cone_edges), static_cast<int>(entry.set.size()));
      return gathered(problem, entry.set);
    };
    const int k = Problem(model, linf_settings(1e-3, entry.cone_edges), 4).wrenches().edges_per_contact();
    const Eigen::MatrixXd round = wrenches_at(1e-3);
    const double c = sum_hull(round, k).min_facet_distance / 1e-3;
    ASSERT_GT(c, 0.0) << entry.model;
    expect_relative(compute_linf_quality(round, k, QualityParts::ball_only).q1, c * 1e-3, entry.model + " mu 1e-3");
    for (double mu : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9}) {
      const std::string what = entry.model + " mu " + std::to_string(mu);
      const Eigen::MatrixXd w = wrenches_at(mu);
      Directions directions;
      const Quality fast = compute_linf_quality(w, k, QualityParts::all, Kernel::fast, &directions);
      const Quality hull = compute_linf_quality(w, k, QualityParts::all, Kernel::hull);
      ASSERT_TRUE(fast.force_closure) << what;
      EXPECT_NEAR(fast.q1, c * mu, 2e-6 * c * mu) << what;
      EXPECT_NEAR(hull.q1, fast.q1, 1e-7 * fast.q1) << what;
      ASSERT_FALSE(directions.empty()) << what;
      // The reported normal supports the sum at Q1 (h computed here, not by the kernel).
      EXPECT_NEAR(sum_support(w, k, directions.front()), fast.q1, 1e-7 * fast.q1) << what;
      // Down to mu 1e-6 the fast kernel's iteration on the whitened sum decides (or the hull
      // does, within the same bound): to 1e-9. Below, the wrenches' own rounding, relative
      // 1e-16 against a thickness of mu, bounds any method to about 1e-16 / mu.
      if (mu >= 1e-6) {
        EXPECT_NEAR(sum_support(w, k, directions.front()), fast.q1, 1e-9 * fast.q1) << what;
      }
      // The LP's ray along it stops at Q1; along random directions, no nearer.
      const check::Ray critical = check::shoot_ray(w, directions.front(), {}, k);
      const double scale = std::sqrt(w.colwise().squaredNorm().maxCoeff());
      EXPECT_GE(critical.distance, fast.q1 * (1 - 1e-9)) << what;  // the dual bound is an upper bound
      EXPECT_NEAR(critical.distance, fast.q1, 1e-6 * fast.q1 + 1e-12 * scale) << what;
      Rng rng(3);
      for (int r = 0; r < 3; ++r) {
        Eigen::VectorXd u(w.rows());
        for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = rng.uniform() - 0.5;
        EXPECT_GE(check::shoot_ray(w, u, {}, k).distance, fast.q1 * (1 - 1e-6)) << what;
      }
    }
  }
}

TEST(LinfQuality, NearlyFlatCubeSumIsLinearInMuToTenDigits) {
  // The cube's two opposite faces (elements 0-3, 4 cone edges): Q1 / mu is the same from mu 1e-4
  // to 1e-6 to 1e-10 (its O(mu^2) term is below 4e-13 there). The fast kernel's iteration on the
  // whitened sum gives that; qhull's joggled hull of the sums missed it by 1e-9 at mu 1e-4.
  const auto cube = test::shared_dataset("cube.off");
  auto q1_over_mu = [&](double mu) {
    const Problem problem(cube, linf_settings(mu, 4), 4);
    const Eigen::MatrixXd w = gathered(problem, {0, 1, 2, 3});
    return compute_linf_quality(w, problem.wrenches().edges_per_contact(), QualityParts::ball_only).q1 / mu;
  };
  const double middle = q1_over_mu(1e-5);
  ASSERT_GT(middle, 0.0);
  for (double mu : {1e-4, 1e-6}) EXPECT_NEAR(q1_over_mu(mu), middle, 1e-10 * middle) << "mu " << mu;
}

TEST(LinfQuality, NearlyFlatSetsOfManySumsAreEvaluatedOrRefusedByName) {
  // The cube refined once, three triangles on each of two opposite faces, 4 cone edges: 5^6 sums,
  // too many for the hull. At mu 5e-5 the iteration on the whitened sum evaluates it, Q1 / mu as
  // at 1e-4 to its O(mu^2) term; below, each is evaluated so or refused by name (where it stops
  // depends on the wrenches' last bits: the command line's copy of this set is evaluated at 1e-5,
  // this one refused from 3e-5); never another error.
  const auto cube = test::shared_dataset("cube.off", 1);
  std::vector<int> set, top;  // the first three facing up, then the first three facing down
  for (int e = 0; e < cube->element_count(); ++e) {
    const double z = cube->inward_normal(e).z();
    if (z > 0.9 && set.size() < 3) set.push_back(e);
    if (z < -0.9 && top.size() < 3) top.push_back(e);
  }
  set.insert(set.end(), top.begin(), top.end());
  ASSERT_EQ(set.size(), 6u);
  auto q1_at = [&](double mu) {
    const Problem problem(cube, linf_settings(mu, 4), 6);
    return compute_linf_quality(gathered(problem, set), problem.wrenches().edges_per_contact(),
                                QualityParts::ball_only);
  };
  const Quality reference = q1_at(1e-4);
  ASSERT_TRUE(reference.force_closure);
  EXPECT_NEAR(q1_at(5e-5).q1 / 5e-5, reference.q1 / 1e-4, 1e-8 * reference.q1 / 1e-4);
  for (double mu : {1e-5, 1e-6, 1e-7}) {
    try {
      const Quality quality = q1_at(mu);
      EXPECT_NEAR(quality.q1 / mu, reference.q1 / 1e-4, 1e-8 * reference.q1 / 1e-4) << "mu " << mu;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("nearly flat"), std::string::npos) << error.what();
    }
  }
}

TEST(LinfCli, SearchGoesOnPastSetsBeyondTheKernel) {
  // The refined cube's two opposite faces, 4 cone edges, 6 points: every set is nearly flat, and
  // at mu 1e-6 and 1e-7 some are beyond the kernel (the test above). The search ranks those below
  // the sets it can evaluate, says how many it met, and finishes (it stopped with the refusal
  // before) with a set whose Q1 is linear in mu, as the nearly flat cube's is.
  std::vector<double> q1_over_mu;
  long long met = 0;
  for (const std::string mu : {"1e-6", "1e-7"}) {
    const test::CliRun run = test::run_cli({"search", test::dataset("cube.off"), "--refine", "1", "--points", "6",
                                            "--mu", mu, "--cone-edges", "4", "--force-norm", "linf", "--region",
                                            "normal:0,0,1:1", "--region", "normal:0,0,-1:1", "--json", "--quiet"});
    ASSERT_EQ(run.status, 0) << mu << ": " << run.err;
    const auto json = nlohmann::json::parse(run.out);
    ASSERT_TRUE(json["force_closure"].get<bool>()) << mu;
    q1_over_mu.push_back(json["q1"].get<double>() / std::stod(mu));
    if (json.contains("unevaluable_sets")) {
      met += json["unevaluable_sets"].get<long long>();
      EXPECT_GT(json["unevaluable_sets"].get<long long>(), 0) << mu;
      EXPECT_TRUE(test::contains(json["message"].get<std::string>(), "beyond the linf kernel")) << json["message"];
    }
  }
  EXPECT_NEAR(q1_over_mu[0], q1_over_mu[1], 1e-6 * q1_over_mu[0]);
  EXPECT_GT(met, 0) << "no set beyond the kernel was met: the test no longer tests the search going past one";
  // At mu 1e-9 a walk ends on such a set: it reports no set (null measures, a message saying
  // why), and the search reports the best of the other walks (it stopped with the refusal before).
  const test::CliRun tiny = test::run_cli({"search", test::dataset("cube.off"), "--refine", "1", "--points", "6",
                                           "--mu", "1e-9", "--cone-edges", "4", "--force-norm", "linf", "--region",
                                           "normal:0,0,1:1", "--region", "normal:0,0,-1:1", "--json", "--quiet"});
  ASSERT_EQ(tiny.status, 0) << tiny.err;
  const auto searched = nlohmann::json::parse(tiny.out);
  EXPECT_TRUE(searched["force_closure"].get<bool>());
  int unknown = 0;
  for (const auto& run : searched["runs"]) {
    if (!run["q1"].is_null()) continue;
    ++unknown;
    EXPECT_TRUE(run["elements"].empty()) << run.dump();
    EXPECT_TRUE(test::contains(run["message"].get<std::string>(), "beyond the linf kernel")) << run.dump();
  }
  EXPECT_GT(unknown, 0) << "no walk ended on a set beyond the kernel: the test no longer tests that case";
}

TEST(LinfCli, EvaluateSetsNamesTheSetBeyondTheKernelAndWritesNoPartialTable) {
  // The second set (two opposite faces of the refined cube at mu 1e-7) is beyond the kernel: the
  // refusal names the sets file and its line, and no row is written, not even the first set's.
  const std::string sets = test::temp_dir() + "/flat-sets.txt";
  test::write_text(sets, "1 2 4 5 9 14\n# the cube's two faces\n8 9 10 0 1 2\n");
  const test::CliRun run = test::run_cli({"evaluate", test::dataset("cube.off"), "--refine", "1", "--sets", sets, "--mu",
                                          "1e-7", "--force-norm", "linf", "--cone-edges", "4"});
  EXPECT_EQ(run.status, 2) << run.out << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(test::contains(run.err, sets + ":3: --force-norm linf")) << run.err;
}

TEST(LinfQuality, LinfRayLpMeetsTheKernel) {
  // The LP check's ray LP with sum_j a_cj <= 1 per contact: r(u) >= Q1 along every direction,
  // r(u*) = Q1 along the kernel's nearest facet normal; and the whole check agrees.
  const auto model = test::shared_dataset("pawn-312.off");
  const Problem problem(model, linf_settings(0.4), 4);
  const int k = problem.wrenches().edges_per_contact();
  Rng rng(5);
  int checked = 0;
  for (int trial = 0; trial < 12 && checked < 3; ++trial) {
    const Eigen::MatrixXd w = gathered(problem, test::random_subset(rng, model->element_count(), 4));
    Directions directions;
    const Quality q = compute_linf_quality(w, k, QualityParts::ball_only, Kernel::fast, &directions);
    if (!q.force_closure) continue;
    ++checked;
    const check::Ray critical = check::shoot_ray(w, directions.front(), {}, k);
    EXPECT_NEAR(critical.distance, q.q1, 1e-7 * q.q1);
    for (int r = 0; r < 4; ++r) {
      Eigen::VectorXd u(6);
      for (int i = 0; i < 6; ++i) u[i] = rng.uniform() - 0.5;
      const check::Ray ray = check::shoot_ray(w, u, {}, k);
      EXPECT_GE(ray.distance, q.q1 * (1 - 1e-7));
      EXPECT_NEAR(ray.primal_distance, ray.distance, 1e-7 * ray.distance);  // the LP converged
    }
    check::CheckOptions options;
    options.random_directions = 8;
    options.linf_edges_per_contact = k;
    check::Claim claim;
    claim.q1 = q.q1;
    claim.force_closure = true;
    claim.critical_directions = directions;
    const check::CheckResult result = check::check_q1(w, claim, options);
    EXPECT_TRUE(result.agrees) << result.verdict;
    claim.q1 *= 1.001;
    EXPECT_FALSE(check::check_q1(w, claim, options).agrees);
  }
  EXPECT_EQ(checked, 3);
}

TEST(LinfQuality, InvariantToScaleTranslationAndPlanarRotation) {
  for (const std::string name : {"lshape.xy", "ellipse-2x1-400.xy"}) {
    const auto model = test::shared_dataset(name);
    const Model moved = test::transformed(*model, test::rotation(0.7, Eigen::Vector3d::UnitZ()),
                                          Eigen::Vector3d(3.0, -2.0, 0.0), 2.5);
    const Problem a(model, linf_settings(0.3), 4);
    const Problem b(std::make_shared<const Model>(moved), linf_settings(0.3), 4);
    Rng rng(3);
    int closures = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<int> set = test::random_subset(rng, model->element_count(), 4);
      const Quality qa = a.report(set), qb = b.report(set);
      EXPECT_EQ(qa.force_closure, qb.force_closure);
      expect_relative(qb.q1, qa.q1, name);
      expect_relative(qb.q2, qa.q2, name + " volume");
      closures += qa.force_closure ? 1 : 0;
    }
    EXPECT_GT(closures, 0) << name;
  }
  // 3D: translation and scale (the cone approximation turns with a rotation, SPEC section 2).
  const auto pawn = test::shared_dataset("pawn-312.off");
  const Model moved = test::transformed(*pawn, Eigen::Matrix3d::Identity(), Eigen::Vector3d(1.0, 2.0, -3.0), 0.1);
  const Problem a(pawn, linf_settings(0.4), 5), b(std::make_shared<const Model>(moved), linf_settings(0.4), 5);
  Rng rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<int> set = test::random_subset(rng, pawn->element_count(), 5);
    expect_relative(b.evaluate(set).q1, a.evaluate(set).q1, "pawn");
  }
}

TEST(LinfQuality, LargeSetsLeaveTheVolumeOutAndTheHullKernelRefuses) {
  const auto pawn = test::shared_dataset("pawn-312.off");
  const Problem problem(pawn, linf_settings(0.4), 6);
  const std::vector<int> set = {0, 40, 80, 120, 160, 200};
  const Quality q = problem.report(set);
  EXPECT_FALSE(q.volume_computed);
  const Eigen::MatrixXd w = gathered(problem, set);
  try {
    compute_linf_quality(w, 8, QualityParts::ball_only, Kernel::hull);
    ADD_FAILURE() << "the hull kernel took 9^6 sums";
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(test::contains(error.what(), "--kernel hull")) << error.what();
    EXPECT_TRUE(test::contains(error.what(), std::to_string(kMaxSumPoints))) << error.what();
  }
  EXPECT_THROW(Problem(pawn, linf_settings(0.4), 6, Measure::q2), std::invalid_argument);
}

TEST(LinfQuality, BoundsUpperBoundTheSumsQ1) {
  // support_bound under linf is the sum's exact support value along each stored direction.
  const auto model = test::shared_dataset("dodecahedron-60.off");
  const Problem problem(model, linf_settings(0.3), 5);
  const int k = problem.wrenches().edges_per_contact();
  SupportBounds bounds(problem.wrenches());
  Rng rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<int> set = test::random_subset(rng, model->element_count(), 5);
    Directions directions;
    const Quality q = problem.evaluate(set, &directions);
    if (directions.empty()) continue;
    bounds.set_directions(directions);
    Eigen::MatrixXd supports;
    bounds.contact_supports(set, supports);
    std::vector<int> other = set;
    const int incoming = (set[0] + 7) % model->element_count();
    if (std::find(set.begin(), set.end(), incoming) != set.end()) continue;
    other[2] = incoming;
    Eigen::VectorXd added;
    bounds.contact_supports(incoming, added);
    const double bound = support_bound(supports, 2, &added, ForceNorm::linf);
    const Quality swapped = problem.evaluate(other);
    EXPECT_LE(swapped.q1, bound + 1e-12 * problem.wrenches().scale());
    double exact = std::numeric_limits<double>::infinity();
    for (const auto& u : directions) exact = std::min(exact, sum_support(gathered(problem, other), k, u));
    EXPECT_NEAR(bound, exact, 1e-12 * problem.wrenches().scale());
    if (q.force_closure) {
      EXPECT_NEAR(support_bound(supports, -1, nullptr, ForceNorm::linf), q.q1, 1e-9 * q.q1);
    }
  }
}

TEST(LinfCli, EvaluateCheckAndTheHullRefusal) {
  const std::string square = test::dataset("square.xy");
  const test::CliRun run = test::run_cli({"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5", "--lambda", "1",
                                          "--force-norm", "linf", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_NEAR(json["q1"].get<double>(), 0.95346, 1e-5);
  EXPECT_EQ(json["force_norm"], "linf");
  const test::CliRun text = test::run_cli({"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5", "--lambda", "1",
                                           "--force-norm", "linf"});
  EXPECT_TRUE(test::contains(text.out, "0.9534625")) << text.out;
  const test::CliRun checked = test::run_cli({"check", square, "--elements", "0,1,2,3", "--mu", "0.5", "--lambda", "1",
                                              "--force-norm", "linf"});
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
  const test::CliRun verified = test::run_cli({"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5", "--lambda",
                                               "1", "--force-norm", "linf", "--verify"});
  EXPECT_EQ(verified.status, 0) << verified.out << verified.err;
  EXPECT_TRUE(test::contains(test::run_cli({"evaluate", "--help"}).out, "--force-norm"));
  EXPECT_TRUE(test::contains(test::run_cli({"solvers", "--json"}).out, "force-norm"));
  test::expect_usage_error({"evaluate", square, "--elements", "0,1", "--force-norm", "l2"}, {"--force-norm", "l2"});
  test::expect_usage_error({"evaluate", test::dataset("pawn-312.off"), "--elements", "0,40,80,120,160,200",
                            "--force-norm", "linf", "--kernel", "hull"},
                           {"--kernel hull", std::to_string(kMaxSumPoints)});
}

TEST(LinfCli, EverySolverSearchesUnderLinf) {
  // lshape, m = 3: the exhaustive search finds the largest linf Q1 of every subset (enumerated
  // here through the evaluator); each other solver finds a force-closure set no better than it.
  const auto model = test::shared_dataset("lshape.xy");
  const Problem problem(model, linf_settings(0.3), 3);
  const int n = model->element_count();
  double best = 0.0;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) best = std::max(best, problem.report({a, b, c}).q1);
    }
  }
  ASSERT_GT(best, 0.0);
  for (const std::string solver : {"exhaustive", "swap", "anneal", "polish"}) {
    const test::CliRun run = test::run_cli({"search", test::dataset("lshape.xy"), "--points", "3", "--mu", "0.3",
                                            "--force-norm", "linf", "--solver", solver, "--json"});
    ASSERT_EQ(run.status, 0) << solver << ": " << run.err;
    const auto json = nlohmann::json::parse(run.out);
    const double q1 = json["q1"].get<double>();
    EXPECT_EQ(json["force_norm"], "linf") << solver;
    if (solver == "exhaustive") {
      EXPECT_NEAR(q1, best, 1e-12 * best) << solver;
    } else if (solver != "polish") {  // polish moves contacts off the element centres
      EXPECT_GT(q1, 0.0) << solver;
      EXPECT_LE(q1, best * (1 + 1e-12)) << solver;
    }
  }
}

TEST(LinfSearch, SwapPrunedEqualsPlain) {
  // The exact linf bound only rules out sets that cannot beat the current one: pruned and plain
  // swaps choose the same set.
  for (const std::string name : {"ellipse-2x1-400.xy", "dodecahedron-60.off"}) {
    const std::string path = test::dataset(name);
    const std::vector<std::string> common = {"search", path, "--points", "5", "--mu", "0.3", "--force-norm", "linf",
                                             "--solver", "swap", "--json"};
    std::vector<std::string> plain = common;
    plain.push_back("--no-prune");
    const test::CliRun a = test::run_cli(common), b = test::run_cli(plain);
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
    EXPECT_EQ(ja["elements"], jb["elements"]) << name;
    EXPECT_EQ(ja["q1"], jb["q1"]) << name;
    EXPECT_GT(ja["pruned"].get<long long>(), 0) << name;
  }
}
