// The fast kernel (inner polytope, inner_polytope.h) against the full-hull reference, on random
// and degenerate wrench sets: together at least 100,000 sets, each compared to 1e-9 relative
// (1e-12 of the wrench scale near zero), as SPEC section 3 asks of every implementation. A
// fixed sample of them (every k-th set of each kind) goes through the LP check too (src/check,
// Ipopt), which shares nothing with either kernel but the wrenches.
#include "test_support.h"

#include <check/lp_check.h>
#include <holdfast/inner_polytope.h>
#include <holdfast/min_norm_point.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/random.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace holdfast;

namespace {

// Counts the sets compared and checks one: signed Q1 and force closure agree, and with the
// volume asked for, Q2 is the hull's (the fast kernel takes it from a hull).
//
// Every `lp_every`-th set of each kind (in the order compared) is also checked by linear
// programming, so that rare kinds are checked in proportion: the LP estimate of Q1 must lie
// within the check's own tolerance, max(1e-7 Q1, 1e-10 scale) (CheckOptions), of both kernels'
// Q1, the check must agree with the hull's claim, and its force-closure verdict must be the
// hull's except for a force-closure set whose Q1 is within that tolerance of 0.
struct Comparison {
  explicit Comparison(long long lp_every) : lp_every(lp_every) { lp_options.random_directions = 16; }

  long long lp_every;
  check::CheckOptions lp_options;  // fewer random rays than the command line's 64; the descent still runs
  long long sets = 0, closure = 0;
  long long lp_sets = 0, lp_closure = 0, lp_closure_lp_failed = 0, lp_q1_comparisons = 0, lp_verdicts = 0;
  long long lp_flat = 0, lp_iterations = 0;
  double lp_seconds = 0.0;
  std::map<std::string, long long> sets_by_kind, lp_sets_by_kind;

  // Returns the hull's quality, for checks of the caller's own.
  Quality compare(const Eigen::MatrixXd& w, const std::string& what, bool with_volume, const std::string& kind) {
    ++sets;
    const QualityParts parts = with_volume ? QualityParts::all : QualityParts::ball_only;
    const Quality hull = compute_quality(w, parts, Kernel::hull);
    const Quality fast = compute_quality(w, parts, Kernel::fast);
    closure += hull.force_closure;
    const double scale = test::largest_norm(w);
    const double tolerance = 1e-9 * std::max(std::abs(hull.signed_q1), std::abs(fast.signed_q1)) + 1e-12 * scale;
    EXPECT_NEAR(fast.signed_q1, hull.signed_q1, tolerance) << what;
    EXPECT_NEAR(fast.q1, hull.q1, tolerance) << what;
    // Force closure is decided at 1e-12 of the scale: only sets that close to it may differ.
    if (std::abs(hull.signed_q1) > 1e-11 * scale) {
      EXPECT_EQ(fast.force_closure, hull.force_closure) << what;
    }
    if (with_volume) {
      EXPECT_EQ(fast.q2, hull.q2) << what;
      EXPECT_NEAR(fast.q3, hull.q3, 1e-9 * std::max(hull.q3, 1e-300)) << what;
    }
    const long long of_its_kind = ++sets_by_kind[kind];
    if (lp_every > 0 && of_its_kind % lp_every == 0) check_by_lp(w, hull, fast, what, kind);
    return hull;
  }

  void check_by_lp(const Eigen::MatrixXd& w, const Quality& hull, const Quality& fast, const std::string& what,
                   const std::string& kind) {
    ++lp_sets;
    ++lp_sets_by_kind[kind];
    const check::CheckResult lp = check::check_q1(w, check::kernel_claim(w, Kernel::hull), lp_options);
    lp_closure += lp.lp_force_closure;
    lp_seconds += lp.seconds;
    lp_closure_lp_failed += lp.closure_status == check::LpStatus::failed;
    lp_flat += lp.flat();
    lp_iterations += lp.ipopt_iterations;
    const std::string said = what + ": " + lp.verdict;
    EXPECT_TRUE(lp.agrees) << said;
    EXPECT_NEAR(lp.lp_q1, hull.q1, lp.tolerance) << said;
    EXPECT_NEAR(lp.lp_q1, fast.q1, lp.tolerance) << said;
    lp_q1_comparisons += 2;
    if (!(hull.force_closure && hull.q1 <= lp.tolerance)) {
      EXPECT_EQ(lp.lp_force_closure, hull.force_closure) << said;
      ++lp_verdicts;
    }
  }

  // Every one of `kinds` reached the LP check at least `at_least` times.
  void expect_lp_checked(const std::vector<std::string>& kinds, long long at_least) const {
    for (const auto& kind : kinds) {
      const auto found = lp_sets_by_kind.find(kind);
      EXPECT_GE(found == lp_sets_by_kind.end() ? 0 : found->second, at_least) << kind;
    }
  }

  // The counts, for the test log.
  void print(const std::string& part) const {
    std::printf("%s: %lld sets through hull and fast, compared (%lld force closure)\n", part.c_str(), sets, closure);
    std::printf("  %lld of them through the LP check too (every %lld-th of each kind, %lld force closure by it), "
                "%.1f s, %lld Ipopt iterations: %lld LP Q1 compared with the kernels', %lld verdicts compared; %lld "
                "found flat by their rank (no ray shot); the force-closure LP failed on %lld, where the rays alone "
                "measured H\n",
                lp_sets, lp_every, lp_closure, lp_seconds, lp_iterations, lp_q1_comparisons, lp_verdicts, lp_flat,
                lp_closure_lp_failed);
    for (const auto& [kind, count] : sets_by_kind) {
      const auto checked = lp_sets_by_kind.find(kind);
      std::printf("  %s: %lld, %lld through the LP check\n", kind.c_str(), count,
                  checked == lp_sets_by_kind.end() ? 0LL : checked->second);
    }
  }
};

struct Source {
  std::string name;
  std::shared_ptr<const Model> model;
};

std::vector<Source> sources(bool three_d) {
  std::vector<Source> all;
  const std::vector<std::pair<std::string, int>> planar = {
      {"square.xy", 1}, {"triangle.xy", 2}, {"lshape.xy", 2}, {"rectangle-3x1.xy", 2}, {"ellipse-2x1-400.xy", 0}};
  const std::vector<std::pair<std::string, int>> solid = {
      {"tetrahedron.off", 2}, {"octahedron.off", 1}, {"cube.off", 1}, {"dodecahedron-60.off", 0}, {"pawn-312.off", 0}};
  for (const auto& [name, refinement] : three_d ? solid : planar) {
    all.push_back({name, test::shared_dataset(name, refinement)});
  }
  return all;
}

ContactSettings random_settings(Rng& rng, bool three_d) {
  static const double mus[] = {0.0, 0.01, 0.1, 0.25, 0.5, 1.0, 2.0};
  ContactSettings settings;
  settings.mu = mus[rng.below(7)];
  settings.cone_edges = three_d ? 3 + static_cast<int>(rng.below(3)) : 8;  // 3 to 5: the hull stays cheap
  settings.cone_norm = rng.below(2) ? ConeNorm::unit_edge : ConeNorm::unit_normal;
  return settings;
}

// Contact sets of the datasets, m from 1 to `max_points`, random friction and cones.
void compare_contact_sets(bool three_d, int count, int max_points, std::uint64_t seed, Comparison& comparison) {
  Rng rng(seed);
  const auto models = sources(three_d);
  const int per_table = 50;
  for (int done = 0; done < count;) {
    const Source& source = models[rng.below(models.size())];
    const ContactSettings settings = random_settings(rng, three_d);
    const Problem problem(source.model, settings, 1);
    const int n = source.model->element_count();
    for (int i = 0; i < per_table && done < count; ++i, ++done) {
      const int m = 1 + static_cast<int>(rng.below(std::min(max_points, n)));
      Eigen::MatrixXd w;
      problem.wrenches().gather(test::random_subset(rng, n, m), w);
      const std::string kind =
          std::string(three_d ? "solid" : "planar") + (settings.mu == 0.0 ? ", frictionless" : ", with friction");
      comparison.compare(w, source.name + " mu " + std::to_string(settings.mu) + " m " + std::to_string(m), i % 25 == 0,
                         kind);
    }
  }
}

// Wrenches of a contact set made degenerate in one of the ways real inputs are.
Eigen::MatrixXd degenerate(const Eigen::MatrixXd& w, int kind, Rng& rng, int edges_per_contact, std::string& what) {
  const Eigen::Index d = w.rows();
  Eigen::MatrixXd out = w;
  switch (kind) {
    case 0: {  // one contact repeated: every contact's columns replaced by the first's
      what = "one contact repeated";
      for (Eigen::Index c = 0; c < w.cols(); ++c) out.col(c) = w.col(c % edges_per_contact);
      break;
    }
    case 1: {  // a contact doubled, next to the others
      what = "a contact doubled";
      out.resize(d, w.cols() + edges_per_contact);
      out << w, w.leftCols(edges_per_contact);
      break;
    }
    case 2: {  // flat: projected onto a random hyperplane through the origin
      what = "flat through the origin";
      Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(d, [&] { return rng.uniform() - 0.5; }).normalized();
      out = w - u * (u.transpose() * w);
      break;
    }
    case 3: {  // flat, off the origin
      what = "flat off the origin";
      Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(d, [&] { return rng.uniform() - 0.5; }).normalized();
      out = (w - u * (u.transpose() * w)).colwise() + 0.3 * u;
      break;
    }
    case 4: {  // the origin on the boundary: moved onto the hull's nearest facet plane
      what = "origin on a facet";
      Directions normals;
      const Quality q = compute_quality(w, QualityParts::ball_only, Kernel::hull, &normals);
      if (!q.force_closure) {
        what = "not force closure, left as it is";
        return out;
      }
      out = w.colwise() - q.q1 * normals.front();
      break;
    }
    case 5: {  // near-duplicates, 1e-13 apart
      what = "near-duplicate wrenches";
      out.resize(d, 2 * w.cols());
      Eigen::MatrixXd jitter = Eigen::MatrixXd::NullaryExpr(d, w.cols(), [&] { return rng.uniform() - 0.5; });
      out << w, w + 1e-13 * test::largest_norm(w) * jitter;
      break;
    }
    case 6: {  // tiny and huge: scale must not matter
      const double factor = rng.below(2) ? 1e-6 : 1e6;
      what = "scaled by " + std::to_string(factor);
      out = factor * w;
      break;
    }
    default: {  // a lower-dimensional subspace: two directions removed
      what = "in a subspace of codimension 2";
      for (int r = 0; r < 2; ++r) {
        Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(d, [&] { return rng.uniform() - 0.5; }).normalized();
        out = out - u * (u.transpose() * out);
      }
      break;
    }
  }
  return out;
}

void compare_degenerate_sets(bool three_d, int count, std::uint64_t seed, Comparison& comparison) {
  Rng rng(seed);
  const auto models = sources(three_d);
  for (int done = 0; done < count;) {
    const Source& source = models[rng.below(models.size())];
    const ContactSettings settings = random_settings(rng, three_d);
    const Problem problem(source.model, settings, 1);
    const int n = source.model->element_count();
    for (int i = 0; i < 20 && done < count; ++i, ++done) {
      const int m = 2 + static_cast<int>(rng.below(std::min(three_d ? 5 : 7, n - 1)));
      Eigen::MatrixXd w;
      problem.wrenches().gather(test::random_subset(rng, n, m), w);
      std::string what;
      const Eigen::MatrixXd bad = degenerate(w, static_cast<int>(rng.below(8)), rng, problem.wrenches().edges_per_contact(), what);
      const std::string label =
          source.name + ": " + what + ", m " + std::to_string(m) + " mu " + std::to_string(settings.mu);
      comparison.compare(bad, label, false, what);
    }
  }
}

// The elements of a model by the line or plane they lie in (inward normal and offset): the sides
// of a polygon, the faces of a polyhedron; groups of one element left out.
std::vector<std::vector<int>> coplanar_groups(const Model& model) {
  const auto key = [](double x) { return std::llround(x * 1e9); };
  std::map<std::array<long long, 4>, std::vector<int>> by_plane;
  for (int e = 0; e < model.element_count(); ++e) {
    const Eigen::Vector3d n = model.inward_normal(e);
    by_plane[{key(n.x()), key(n.y()), key(n.z()), key(n.dot(model.centre(e)))}].push_back(e);
  }
  std::vector<std::vector<int>> groups;
  for (auto& [plane, members] : by_plane) {
    if (members.size() >= 2) groups.push_back(std::move(members));
  }
  return groups;
}

// Contact sets on one side of a polygon (collinear contacts) or one face of a polyhedron
// (coplanar ones), alone or with one contact elsewhere: never force closure alone, and often
// not with one more.
void compare_coplanar_contact_sets(bool three_d, int count, std::uint64_t seed, Comparison& comparison) {
  Rng rng(seed);
  std::vector<Source> models;
  std::vector<std::vector<std::vector<int>>> groups;
  for (const Source& source : sources(three_d)) {
    auto found = coplanar_groups(*source.model);
    if (found.empty()) continue;  // the ellipse, say: no two segments on one line
    models.push_back(source);
    groups.push_back(std::move(found));
  }
  const std::string alone = three_d ? "coplanar contacts" : "collinear contacts";
  for (int done = 0; done < count;) {
    const std::size_t which = rng.below(models.size());
    const Source& source = models[which];
    const ContactSettings settings = random_settings(rng, three_d);
    const Problem problem(source.model, settings, 1);
    for (int i = 0; i < 20 && done < count; ++i, ++done) {
      const std::vector<int>& group = groups[which][rng.below(groups[which].size())];
      const int on_it = 2 + static_cast<int>(rng.below(std::min<std::size_t>(group.size(), 6) - 1));
      std::vector<int> set = group;
      rng.shuffle(set);
      set.resize(on_it);
      const bool one_elsewhere = rng.below(2) == 1;
      if (one_elsewhere) {
        int other = 0;
        do {
          other = static_cast<int>(rng.below(source.model->element_count()));
        } while (std::find(group.begin(), group.end(), other) != group.end());
        set.push_back(other);
      }
      Eigen::MatrixXd w;
      problem.wrenches().gather(set, w);
      const std::string kind = one_elsewhere ? alone + " and one elsewhere" : alone;
      const std::string label =
          source.name + ": " + kind + ", m " + std::to_string(set.size()) + " mu " + std::to_string(settings.mu);
      const Quality hull = comparison.compare(w, label, false, kind);
      // Every contact pushes into the same half-space: a pull out of it is resisted by none.
      if (!one_elsewhere) {
        EXPECT_FALSE(hull.force_closure) << label;
      }
    }
  }
}

// Points not from contacts: Gaussian-like clouds about a random centre, in 3 and 6 dimensions.
void compare_point_clouds(int count, std::uint64_t seed, Comparison& comparison) {
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    const int d = i % 2 ? 6 : 3;
    const int n = d + 1 + static_cast<int>(rng.below(d == 3 ? 30 : 14));
    Eigen::MatrixXd w = Eigen::MatrixXd::NullaryExpr(d, n, [&] { return rng.uniform() + rng.uniform() - 1.0; });
    const Eigen::VectorXd centre = Eigen::VectorXd::NullaryExpr(d, [&] { return 0.6 * (rng.uniform() - 0.5); });
    w.colwise() += centre;
    comparison.compare(w, "cloud of " + std::to_string(n) + " points in " + std::to_string(d) + "D", false,
                       "point cloud in " + std::to_string(d) + "D");
  }
}

// A part of random contact sets on the planar or solid models: `count` sets (an LP check every
// `lp_every`), more than `closures` of them force closure, and at least `frictionless_checks`
// and `friction_checks` LP checks of each friction kind.
void expect_contact_sets_agree(bool three_d, int count, int max_points, std::uint64_t seed, long long lp_every,
                               long long closures, int frictionless_checks, int friction_checks) {
  Comparison comparison(lp_every);
  compare_contact_sets(three_d, count, max_points, seed, comparison);
  EXPECT_EQ(comparison.sets, count);
  EXPECT_GT(comparison.closure, closures);
  const std::string kind = three_d ? "solid" : "planar";
  comparison.expect_lp_checked({kind + ", frictionless"}, frictionless_checks);
  comparison.expect_lp_checked({kind + ", with friction"}, friction_checks);
  comparison.print(kind + " contact sets");
}

// A part made by `compare` of `planar` planar sets (seeds.first) then `solid` solid ones (seeds.second):
// every kind in `kinds` reaches the LP check (every `lp_every`-th set) at least `at_least` times.
void expect_planar_and_solid_agree(void (*compare)(bool, int, std::uint64_t, Comparison&), long long lp_every,
                                   int planar, int solid, std::pair<std::uint64_t, std::uint64_t> seeds,
                                   const std::vector<std::string>& kinds, long long at_least, const std::string& part) {
  Comparison comparison(lp_every);
  compare(false, planar, seeds.first, comparison);
  compare(true, solid, seeds.second, comparison);
  EXPECT_EQ(comparison.sets, planar + solid);
  comparison.expect_lp_checked(kinds, at_least);
  comparison.print(part);
}

}  // namespace

// The five parts below add up to 108,000 sets; each prints its counts, those of the LP check
// among them, so that the totals can be read in the test log.
TEST(InnerPolytope, AgreesWithTheHullOnPlanarContactSets) {
  expect_contact_sets_agree(false, 60000, 11, 1, 500, 5000, 15, 100);
}

TEST(InnerPolytope, AgreesWithTheHullOnSolidContactSets) {
  expect_contact_sets_agree(true, 10000, 6, 2, 100, 1000, 10, 80);
}

// Every kind of degeneracy reaches the LP check.
TEST(InnerPolytope, AgreesWithTheHullOnDegenerateSets) {
  expect_planar_and_solid_agree(compare_degenerate_sets, 160, 15000, 5000, {3, 4},
                                {"one contact repeated", "a contact doubled", "flat through the origin",
                                 "flat off the origin", "origin on a facet", "near-duplicate wrenches",
                                 "scaled by 0.000001", "scaled by 1000000.000000", "in a subspace of codimension 2"},
                                5, "degenerate sets");
}

TEST(InnerPolytope, AgreesWithTheHullOnCollinearAndCoplanarContacts) {
  expect_planar_and_solid_agree(compare_coplanar_contact_sets, 25, 2000, 1000, {5, 6},
                                {"collinear contacts", "collinear contacts and one elsewhere", "coplanar contacts",
                                 "coplanar contacts and one elsewhere"},
                                15, "collinear and coplanar contact sets");
}

TEST(InnerPolytope, AgreesWithTheHullOnPointClouds) {
  Comparison comparison(150);
  compare_point_clouds(15000, 5, comparison);
  EXPECT_EQ(comparison.sets, 15000);
  EXPECT_GT(comparison.closure, 1000);
  EXPECT_EQ(comparison.lp_sets, 100);
  comparison.expect_lp_checked({"point cloud in 3D", "point cloud in 6D"}, 50);
  comparison.print("point clouds");
}

// The iteration itself: it settles on a supporting facet, uses only part of W, and its first
// direction is that facet's normal, along which the support value is Q1.
TEST(InnerPolytope, StopsOnASupportingFacetUsingPartOfTheWrenches) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.5, 8), 8);
  Rng rng(9);
  int checked = 0;
  while (checked < 20) {
    Eigen::MatrixXd w;
    problem.wrenches().gather(test::random_subset(rng, problem.model().element_count(), 8), w);
    const Quality hull = compute_quality(w, QualityParts::ball_only, Kernel::hull);
    if (!hull.force_closure) continue;
    ++checked;
    Directions directions;
    const InnerBall ball = inner_ball(w, {}, test::largest_norm(w), &directions);
    ASSERT_EQ(ball.outcome, InnerBall::Outcome::supported);
    EXPECT_NEAR(ball.distance, hull.q1, 1e-12);
    EXPECT_LT(ball.vertices, w.cols());
    EXPECT_GT(ball.iterations, 0);
    ASSERT_FALSE(directions.empty());
    EXPECT_NEAR((w.transpose() * directions.front()).maxCoeff(), hull.q1, 1e-12);
  }
}

TEST(InnerPolytope, FlatSetsAreLeftToTheHull) {
  Eigen::MatrixXd flat(3, 4);
  flat << 1, -1, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0;
  EXPECT_EQ(inner_ball(flat, {}, 1.0).outcome, InnerBall::Outcome::undecided);
  const Quality q = compute_quality(flat, QualityParts::ball_only, Kernel::fast);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.signed_q1, 0.0);
}

TEST(Quality, KernelNamesRoundTrip) {
  for (Kernel kernel : {Kernel::fast, Kernel::hull}) EXPECT_EQ(kernel_from_string(to_string(kernel)), kernel);
  EXPECT_THROW(kernel_from_string("qhull"), std::invalid_argument);
}
