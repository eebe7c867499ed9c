#include "test_support.h"

#include <exhaustive/exhaustive.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

using namespace holdfast;

namespace {

// The wrenches of a subset, straight from the problem's table.
Eigen::MatrixXd subset_wrenches(const Problem& problem, const std::vector<int>& subset) {
  const WrenchTable& table = problem.wrenches();
  const Eigen::Index k = table.edges_per_contact();
  Eigen::MatrixXd w(table.wrench_dimension(), k * static_cast<Eigen::Index>(subset.size()));
  for (std::size_t i = 0; i < subset.size(); ++i) w.middleCols(k * i, k) = table.wrenches().middleCols(k * subset[i], k);
  return w;
}

// True when a direction u with u . w < 0 for every wrench w is found: the open half-space then
// holds every wrench, so the origin is not in the hull (Q1 = 0). u is minus a point of the hull
// walked towards the origin by Gilbert's algorithm (the point of the segment from x to the
// wrench of smallest x . w nearest to the origin). Only a verified u counts; when none is
// found, the enumeration decides. A cheap proof that spares it most subsets.
bool separated(const Eigen::MatrixXd& w) {
  Eigen::VectorXd x = w.col(0);
  for (int iteration = 0; iteration < 200; ++iteration) {
    Eigen::Index lowest = 0;
    const double support = (x.transpose() * w).minCoeff(&lowest);
    if (support > 0.0) return true;
    const Eigen::VectorXd step = w.col(lowest) - x;
    const double length2 = step.squaredNorm();
    if (!(length2 > 0.0)) return false;
    const double t = std::clamp(-x.dot(step) / length2, 0.0, 1.0);
    if (t == 0.0) return false;  // no progress: the origin is (nearly) in the hull
    x += t * step;
  }
  return false;
}

// The best m-subset by the brute-force oracles of test_support, which share nothing with the
// kernel but the wrench table. Subsets go in lexicographic order and a later one must win by
// more than 1e-12 relative, as in the solver. Force-closure sets rank by their enumerated Q1;
// when there is none, sets rank by minus their distance to the hull (signed Q1), or all equal
// under the paper's ranking. (Distances are computed only then: they cost far more.)
std::pair<std::vector<int>, Score> brute_force_best(const Problem& problem) {
  std::vector<int> candidates = problem.candidates();
  std::sort(candidates.begin(), candidates.end());
  const int n = static_cast<int>(candidates.size()), m = problem.points();
  std::vector<std::vector<int>> subsets;
  std::vector<int> positions(m);
  std::function<void(int, int)> recurse = [&](int position, int from) {
    if (position == m) {
      std::vector<int> subset(m);
      for (int i = 0; i < m; ++i) subset[i] = candidates[positions[i]];
      subsets.push_back(std::move(subset));
      return;
    }
    for (int i = from; i <= n - (m - position); ++i) {
      positions[position] = i;
      recurse(position + 1, i + 1);
    }
  };
  recurse(0, 0);

  auto best_by = [&](const std::function<Score(const std::vector<int>&)>& score_of) {
    std::pair<std::vector<int>, Score> best{subsets.front(), score_of(subsets.front())};
    for (std::size_t i = 1; i < subsets.size(); ++i) {
      const Score score = score_of(subsets[i]);
      if (is_better(score, best.second)) best = {subsets[i], score};
    }
    return best;
  };
  const auto closure = best_by([&](const std::vector<int>& subset) {
    const Eigen::MatrixXd w = subset_wrenches(problem, subset);
    if (separated(w)) return Score{false, 0.0};
    const double q1 = test::brute_force_q1(w);
    return Score{q1 > 0.0, q1};
  });
  if (closure.second.resists || problem.ranking() == NonClosureRanking::zero) return closure;
  return best_by([&](const std::vector<int>& subset) {
    return Score{false, -test::brute_force_distance(subset_wrenches(problem, subset))};
  });
}

RunSettings threads(int count) {
  RunSettings run;
  run.threads = count;
  return run;
}

}  // namespace

TEST(Exhaustive, Binomial) {
  EXPECT_EQ(binomial(5, 2), 10u);
  EXPECT_EQ(binomial(60, 7), 386206920u);
  EXPECT_EQ(binomial(3, 5), 0u);
  EXPECT_EQ(binomial(67, 33), 14226520737620288370ull);
  EXPECT_EQ(binomial(200, 100), UINT64_MAX);
}

TEST(Exhaustive, FindsTheBruteForceOptimum) {
  struct Case {
    std::string name;
    int refinement;
    double mu;
    int edges, points;
    std::vector<int> candidates;
  };
  // The oracle enumerates C(4k, 6) hyperplanes for a force-closure set of 4 contacts with k cone
  // edges in 3D: 924 for k = 3, 8008 for k = 4 (25 s over the cube's 495 sets).
  const std::vector<int> some_sides = {0, 2, 5, 7, 9, 10, 12, 14, 15};
  for (const Case& c : {Case{"triangle.xy", 1, 0.3, 8, 3, {}}, Case{"lshape.xy", 0, 0.2, 8, 4, {}},
                        Case{"rectangle-3x1.xy", 0, 0.1, 8, 3, {}}, Case{"rectangle-3x1.xy", 1, 0.0, 8, 4, {}},
                        Case{"tetrahedron.off", 1, 0.0, 8, 7, {}},
                        Case{"rectangle-3x1.xy", 1, 0.3, 8, 3, some_sides}, Case{"cube.off", 0, 0.3, 3, 4, {}},
                        Case{"tetrahedron.off", 1, 0.2, 3, 4, {}}}) {
    const Problem problem(test::shared_dataset(c.name, c.refinement), test::contact_settings(c.mu, c.edges), c.points, Measure::q1,
                          c.candidates);
    const auto [expected_set, expected] = brute_force_best(problem);
    ASSERT_TRUE(expected.resists) << c.name << ": the case should have force-closure sets";
    const long long subsets = static_cast<long long>(binomial(problem.candidates().size(), c.points));
    for (bool prune : {false, true}) {
      ExhaustiveOptions options;
      options.prune = prune;
      const Result result = ExhaustiveSolver(options, threads(2)).solve(problem, Termination{});
      EXPECT_EQ(result.status, Status::proved_optimal);
      if (prune) {
        // Every subset is either evaluated or ruled out (the incumbent's search adds a few).
        EXPECT_LE(result.pruned, subsets) << c.name;
        EXPECT_GE(result.evaluations + result.pruned, subsets) << c.name;
      } else {
        EXPECT_EQ(result.evaluations, subsets) << c.name;
        EXPECT_EQ(result.pruned, 0) << c.name;
      }
      EXPECT_TRUE(result.quality.force_closure) << c.name;
      EXPECT_NEAR(result.quality.q1, expected.value, 1e-9 * expected.value) << c.name;
      EXPECT_EQ(result.elements, expected_set) << c.name << (prune ? " pruned" : " plain");
    }
  }
}

// The square refined twice, contacts on the first half of each side (segments 4k and 4k + 1),
// mu = 0.1: every cone edge has a negative torque (first quarter: r x n = -3/8, r x t = -1/2,
// so lambda (-3/8 -+ 0.05); second quarter lambda (-1/8 -+ 0.05)), so no set is force closure.
// The best set is the one nearest to closure (signed Q1), or the lexicographically first (the
// paper's ranking); both by the plain enumeration and by branch and bound.
TEST(Exhaustive, NoSubsetIsForceClosure) {
  const std::vector<int> first_halves = {0, 1, 4, 5, 8, 9, 12, 13};
  for (const auto ranking : {NonClosureRanking::signed_q1, NonClosureRanking::zero}) {
    const Problem problem(test::shared_dataset("square.xy", 2), test::contact_settings(0.1), 3, Measure::q1,
                          first_halves, ranking);
    const auto [expected_set, expected] = brute_force_best(problem);
    ASSERT_FALSE(expected.resists);
    if (ranking == NonClosureRanking::zero) {
      EXPECT_EQ(expected_set, (std::vector<int>{0, 1, 4}));
    } else {
      EXPECT_LT(expected.value, -1e-3);
      EXPECT_NE(expected_set, (std::vector<int>{0, 1, 4}));  // the ranking decides, not the order
    }
    for (bool prune : {false, true}) {
      const std::string what = to_string(ranking) + (prune ? ", pruned" : ", plain");
      ExhaustiveOptions options;
      options.prune = prune;
      const Result result = ExhaustiveSolver(options, threads(2)).solve(problem, Termination{});
      EXPECT_EQ(result.status, Status::proved_optimal) << what;
      EXPECT_FALSE(result.quality.force_closure) << what;
      EXPECT_EQ(result.quality.q1, 0.0) << what;
      EXPECT_EQ(result.elements, expected_set) << what;
      if (!prune) {
        EXPECT_EQ(result.evaluations, 56) << what;  // C(8, 3)
      }
      if (ranking == NonClosureRanking::signed_q1) {
        EXPECT_NEAR(result.quality.signed_q1, expected.value, 1e-9 * std::abs(expected.value)) << what;
      }
    }
  }
}

TEST(Exhaustive, ThreadCountDoesNotChangeTheResult) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.15), 4);
  const Result one = ExhaustiveSolver({}, threads(1)).solve(problem, Termination{});
  for (const int count : {2, 3}) {
    const Result more = ExhaustiveSolver({}, threads(count)).solve(problem, Termination{});
    const std::string what = "1 against " + std::to_string(count) + " threads";
    test::expect_same_result(one, more, what);
    EXPECT_EQ(one.pruned, more.pruned) << what;
    EXPECT_EQ(one.bound_evaluations, more.bound_evaluations) << what;
  }
}

// Branch and bound returns the plain enumeration's optimum, ties included, on the reference
// objects, whose symmetries make many sets tie.
TEST(Exhaustive, PruningKeepsThePlainOptimumAndItsTies) {
  struct Case {
    std::string name;
    int refinement, points;
    double mu;
    std::vector<int> candidates;
  };
  std::vector<int> every_fourth, first_half;
  for (int e = 0; e < 256; e += 4) every_fourth.push_back(e);
  for (int e = 0; e < 30; ++e) first_half.push_back(e);
  for (const Case& c : {Case{"dodecahedron-60.off", 0, 4, 0.2, first_half}, Case{"tetrahedron.off", 2, 4, 0.1, {}},
                        Case{"square.xy", 2, 3, 0.3, {}}, Case{"rectangle-3x1-256.xy", 0, 3, 0.05, every_fourth},
                        Case{"tetrahedron.off", 1, 7, 0.0, {}}, Case{"cube.off", 1, 4, 0.5, {}}}) {
    const Problem problem(test::shared_dataset(c.name, c.refinement), test::contact_settings(c.mu, 4), c.points,
                          Measure::q1, c.candidates);
    ExhaustiveOptions plain;
    plain.prune = false;
    const Result a = ExhaustiveSolver(plain).solve(problem, Termination{});
    const Result b = ExhaustiveSolver().solve(problem, Termination{});
    EXPECT_EQ(a.elements, b.elements) << c.name;
    EXPECT_EQ(a.quality.q1, b.quality.q1) << c.name;
    EXPECT_GT(b.pruned, 0) << c.name;
    EXPECT_LT(b.evaluations, a.evaluations) << c.name;
  }
}

// The square's four 3-subsets are rotations of each other: all tie, and the lexicographically
// smallest set wins.
TEST(Exhaustive, TiesGoToTheLexicographicallySmallestSet) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.5), 3);
  const Result result = ExhaustiveSolver({}, threads(2)).solve(problem, Termination{});
  EXPECT_EQ(result.elements, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(result.quality.force_closure);
  const Quality rotated = problem.report({1, 2, 3});
  EXPECT_NEAR(rotated.q1, result.quality.q1, 1e-12);
}

TEST(Exhaustive, CandidatesRestrictTheSearch) {
  const Problem problem(test::shared_dataset("rectangle-3x1.xy", 1), test::contact_settings(0.2), 3, Measure::q1, {15, 2, 9, 4, 11});
  ExhaustiveOptions plain;
  plain.prune = false;
  const Result result = ExhaustiveSolver(plain).solve(problem, Termination{});
  EXPECT_EQ(result.evaluations, 10);
  for (int e : result.elements) EXPECT_TRUE(e == 15 || e == 2 || e == 9 || e == 4 || e == 11);
}

TEST(Exhaustive, RefusesTooManySubsetsWithAClearMessage) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1), 7);
  try {
    ExhaustiveSolver().solve(problem, Termination{});
    FAIL() << "C(312, 7) subsets accepted";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(std::to_string(binomial(312, 7))), std::string::npos) << message;
    EXPECT_NE(message.find("--candidates"), std::string::npos) << message;
    EXPECT_NE(message.find("--refine"), std::string::npos) << message;
  }
  ExhaustiveOptions raised;
  raised.max_subsets = 10;
  const Problem small(test::shared_dataset("lshape.xy"), test::contact_settings(0.1), 3);  // C(6, 3) = 20
  EXPECT_THROW(ExhaustiveSolver(raised).solve(small, Termination{}), std::invalid_argument);
  raised.max_subsets = 20;
  EXPECT_NO_THROW(ExhaustiveSolver(raised).solve(small, Termination{}));
}

TEST(Exhaustive, BudgetLimitsStopEarlyWithTheirStatus) {
  const Problem problem(test::shared_dataset("ellipse-2x1-400.xy"), test::contact_settings(0.1), 3);
  ExhaustiveOptions options;
  options.max_subsets = 20'000'000;
  Termination evaluations;
  evaluations.max_evaluations = 300;
  const Result stopped = ExhaustiveSolver(options).solve(problem, evaluations);
  EXPECT_EQ(stopped.status, Status::evaluation_limit);
  EXPECT_LT(stopped.evaluations, 300 + 2 * 64 + 2);
  EXPECT_EQ(static_cast<int>(stopped.elements.size()), 3);
  Termination time;
  time.time_limit = 0.05;
  EXPECT_EQ(ExhaustiveSolver(options).solve(problem, time).status, Status::time_limit);
}

TEST(Exhaustive, OptionsFromParams) {
  const auto& declared = ExhaustiveOptions::declaration();
  const ExhaustiveOptions options = declared.parse({{"max-subsets", "123"}}, "--solver exhaustive");
  EXPECT_EQ(options.max_subsets, 123u);
  EXPECT_THROW(declared.parse({{"max-subsets", "0"}}, "--solver exhaustive"), std::invalid_argument);
  EXPECT_THROW(declared.parse({{"threads", "1"}}, "--solver exhaustive"), std::invalid_argument);  // a run setting
  EXPECT_THROW(declared.parse({{"sampling", "random"}}, "--solver exhaustive"), std::invalid_argument);
  EXPECT_THROW(RunSettings::declaration().parse({{"threads", "-2"}}, "a run"), std::invalid_argument);
}

TEST(Exhaustive, RefusesTheLimitsOfAWalk) {
  const Problem problem(test::shared_dataset("lshape.xy"), test::contact_settings(0.1), 3);
  Termination target;
  target.target_quality = 0.01;
  try {
    ExhaustiveSolver().solve(problem, target);
    FAIL() << "--target accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "--target does not apply to --solver exhaustive (it honours --time-limit and --max-evaluations)");
  }
  Termination visits;
  visits.max_visits = 10;
  EXPECT_THROW(ExhaustiveSolver().solve(problem, visits), std::invalid_argument);
  Termination stall;
  stall.max_stall = 10;
  EXPECT_THROW(ExhaustiveSolver().solve(problem, stall), std::invalid_argument);
}
