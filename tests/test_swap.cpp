#include "test_support.h"

#include <exhaustive/exhaustive.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <swap/swap.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>

using namespace holdfast;

namespace {


SwapOptions options_with(Sampling sampling, std::vector<std::string> starts) {
  SwapOptions options;
  options.sampling = sampling;
  options.starts = std::move(starts);
  return options;
}

RunSettings seeded(std::uint64_t seed) {
  RunSettings run;
  run.seed = seed;
  return run;
}

}  // namespace

// Midpoint contacts of the square have no torque, so the normal-wrench directions are the
// normals: an incoming left side (normal +x) is orthogonal to the bottom (+y) and top (-y)
// sides and opposite the right side (-x): bottom and top tie, the lower id (0) is replaced.
TEST(Swap, MemberToReplaceByHandWithTie) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.3), 3);
  const std::vector<int> set = {2, 1, 0};
  EXPECT_EQ(set[SwapSolver::member_to_replace(problem, set, 3)], 0);
  const std::vector<int> others = {1, 2, 3};
  EXPECT_EQ(others[SwapSolver::member_to_replace(problem, others, 0)], 1);
}

TEST(Swap, MemberToReplaceHasTheLargestCosine) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1), 5);
  const Eigen::MatrixXd& directions = problem.wrenches().normal_wrench_directions();
  const std::vector<int> set = {10, 60, 140, 220, 300};
  for (int incoming : {0, 33, 99, 180, 250, 311}) {
    const int chosen = set[SwapSolver::member_to_replace(problem, set, incoming)];
    for (int member : set) {
      EXPECT_GE(directions.col(chosen).dot(directions.col(incoming)),
                directions.col(member).dot(directions.col(incoming)) - 1e-12);
    }
    // Independent of the order the set is listed in.
    std::vector<int> reversed(set.rbegin(), set.rend());
    EXPECT_EQ(reversed[SwapSolver::member_to_replace(problem, reversed, incoming)], chosen);
  }
}

TEST(Swap, VisitsEveryCandidateByDefault) {
  const Problem problem(test::shared_dataset("rectangle-3x1.xy", 2), test::contact_settings(0.2), 4);
  const Result result = SwapSolver(options_with(Sampling::deterministic, {"closest"})).solve(problem, Termination{});
  EXPECT_EQ(result.status, Status::exhausted);
  EXPECT_EQ(result.visits, 32);
  // One evaluation for the initial set, one per later visit that no bound rules out.
  EXPECT_EQ(result.evaluations + result.pruned, 1 + 32 - 4);
  EXPECT_GT(result.pruned, 0);
  EXPECT_TRUE(std::is_sorted(result.elements.begin(), result.elements.end()));
  EXPECT_EQ(result.quality.q1, problem.report(result.elements).q1);
}

TEST(Swap, EveryStoppingCondition) {
  const Problem problem(test::shared_dataset("ellipse-2x1-400.xy"), test::contact_settings(0.1), 4);
  SwapSolver solver(options_with(Sampling::deterministic, {"closest"}));

  Termination visits;
  visits.max_visits = 37;
  Result r = solver.solve(problem, visits);
  EXPECT_EQ(r.status, Status::visit_limit);
  EXPECT_EQ(r.visits, 37);

  Termination stall;
  stall.max_stall = 5;
  SwapOptions plain = options_with(Sampling::deterministic, {"closest"});
  plain.prune = false;  // every visit evaluated: visits and evaluations count alike
  r = SwapSolver(plain).solve(problem, stall);
  EXPECT_EQ(r.status, Status::stalled);
  ASSERT_FALSE(r.runs.empty());
  // The last improvement happened 5 evaluations before the end.
  EXPECT_EQ(r.runs[0].trace.back().evaluations + 5, r.evaluations);
  // Pruned, the walk stalls at the same visit: a pruned visit is a visit without improvement.
  EXPECT_EQ(solver.solve(problem, stall).visits, r.visits);

  Termination target;
  const double full = solver.solve(problem, Termination{}).quality.q1;
  target.target_quality = 0.5 * full;
  r = solver.solve(problem, target);
  EXPECT_EQ(r.status, Status::target_reached);
  EXPECT_GE(r.quality.q1, 0.5 * full);
  EXPECT_LT(r.visits, 400);

  Termination evaluations;
  evaluations.max_evaluations = 9;
  r = solver.solve(problem, evaluations);
  EXPECT_EQ(r.status, Status::evaluation_limit);
  EXPECT_EQ(r.evaluations, 9);

  Termination time;
  time.time_limit = 1e-9;
  r = solver.solve(problem, time);
  EXPECT_EQ(r.status, Status::time_limit);

  std::atomic<bool> cancel{true};
  Termination cancelled;
  cancelled.cancel = &cancel;
  EXPECT_EQ(solver.solve(problem, cancelled).status, Status::cancelled);
}

// The target, like the visit and stall limits, applies to each start's walk: every start stops
// once it reaches it (so the result does not depend on which start finishes first).
TEST(Swap, TargetReachedStopsEachStart) {
  const Problem problem(test::shared_dataset("lshape.xy", 2), test::contact_settings(0.3), 4);
  Termination target;
  target.target_quality = 1e-6;
  const Result r = SwapSolver().solve(problem, target);
  EXPECT_EQ(r.status, Status::target_reached);
  ASSERT_EQ(r.runs.size(), 3u);
  for (const auto& run : r.runs) {
    EXPECT_EQ(run.status, Status::target_reached);
    EXPECT_GE(run.quality.q1, 1e-6);
    EXPECT_LT(run.visits, 24);
  }
}

TEST(Swap, KeepsTheBestOfTheThreeStarts) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.2), 5);
  Termination limits;
  limits.max_visits = 40;
  const Result r = SwapSolver().solve(problem, limits);
  ASSERT_EQ(r.runs.size(), 3u);
  // Pinned: each start's element and result, and the best of them.
  struct Pinned {
    int start_element;
    std::vector<int> elements;
    double q1;
  };
  const std::vector<Pinned> pinned = {{85, {11, 14, 42, 55, 121}, 0.090316263319906415},
                                      {300, {1, 41, 102, 116, 144}, 0.052157334208659596},
                                      {55, {43, 55, 133, 145, 303}, 0.0645636694225728}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.runs[i].start_element, pinned[i].start_element) << r.runs[i].start;
    EXPECT_EQ(r.runs[i].elements, pinned[i].elements) << r.runs[i].start;
    EXPECT_NEAR(r.runs[i].quality.q1, pinned[i].q1, 1e-9 * pinned[i].q1) << r.runs[i].start;
  }
  EXPECT_EQ(r.start, "closest");
  EXPECT_EQ(r.elements, pinned[0].elements);
  EXPECT_EQ(r.runs[0].start, "closest");
  EXPECT_EQ(r.runs[1].start, "furthest");
  EXPECT_EQ(r.runs[2].start, "random");
  for (const auto& run : r.runs) {
    EXPECT_GE(r.quality.q1, run.quality.q1);
    EXPECT_EQ(run.visits, 40);
  }
  EXPECT_EQ(r.visits, 120);
  EXPECT_EQ(r.evaluations, r.runs[0].evaluations + r.runs[1].evaluations + r.runs[2].evaluations);
  // The overall trace only ever improves.
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    EXPECT_TRUE(is_better({r.trace[i].force_closure, r.trace[i].value},
                          {r.trace[i - 1].force_closure, r.trace[i - 1].value}));
  }
}

// The swap's result on each small reference object is pinned (elements exactly, Q1 to 1e-9
// relative), and never above the exhaustive optimum: equal to it on four of the six.
TEST(Swap, NeverBeatsTheExhaustiveOptimum) {
  struct Case {
    std::string name;
    int refinement;
    double mu;
    int edges, points;
    std::vector<int> elements;
    double q1;
    std::string start;
    bool optimal;
  };
  for (const Case& c : {Case{"triangle.xy", 1, 0.3, 8, 3, {0, 2, 3}, 0.062221776292957831, "closest", false},
                        Case{"lshape.xy", 1, 0.2, 8, 4, {1, 2, 9, 10}, 0.4364736061934707, "random", true},
                        Case{"rectangle-3x1.xy", 1, 0.1, 8, 3, {1, 7, 14}, 0.068752387277115856, "closest", false},
                        Case{"ellipse-2x1-400.xy", 0, 0.1, 8, 2, {0, 200}, 0.062221426958655193, "furthest", true},
                        Case{"tetrahedron.off", 1, 0.2, 3, 4, {0, 6, 9, 13}, 0.065196901237953284, "furthest", true},
                        Case{"cube.off", 0, 0.3, 4, 4, {4, 7, 8, 11}, 0.080178372573727313, "closest", true}}) {
    const Problem problem(test::shared_dataset(c.name, c.refinement), test::contact_settings(c.mu, c.edges), c.points);
    ExhaustiveOptions options;
    options.max_subsets = 100'000;
    const Result optimum = ExhaustiveSolver(options).solve(problem, Termination{});
    const Result heuristic = SwapSolver().solve(problem, Termination{});
    EXPECT_EQ(heuristic.elements, c.elements) << c.name;
    EXPECT_NEAR(heuristic.quality.q1, c.q1, 1e-9 * c.q1) << c.name;
    EXPECT_EQ(heuristic.start, c.start) << c.name;
    EXPECT_LE(heuristic.quality.q1, optimum.quality.q1 * (1 + 1e-12)) << c.name;
    if (c.optimal) {
      EXPECT_EQ(heuristic.elements, optimum.elements) << c.name;
    } else {
      EXPECT_LT(heuristic.quality.q1, optimum.quality.q1 * (1 - 1e-6)) << c.name;
    }
  }
}

// The README's main job, holdfast search MODEL --points 7 --mu 0.1 --max-visited 300 (the three
// starts, 300 visits each), on the three solid reference objects whose results it quotes (0.121,
// 0.133, 0.091): the elements, each start and Q1 to the 10 digits printed. Computed once with the
// command itself (--json); README's "Measured" quotes the pawn's in full.
TEST(Swap, ReadmeMainJobOnTheReferenceObjects) {
  struct Case {
    std::string name;
    std::vector<int> elements;
    double q1;
    std::string start;
    Status status;
    long long visits;         // 300 per walk, or every element of the 256 for each walk
    std::vector<int> starts;  // closest, furthest, random (seed 1)
    std::vector<double> q1s;  // of each start's walk
  };
  for (const Case& c :
       {Case{"pawn-1248.off", {18, 78, 89, 141, 504, 670, 1030}, 0.09096008232462442, "random", Status::visit_limit,
             900, {341, 1202, 367}, {0.07326241659270025, 0.07187791211937962, 0.09096008232462442}},
        Case{"tetrahedron-256.off", {48, 64, 85, 106, 129, 169, 210}, 0.12073493251172604, "closest", Status::exhausted,
             768, {63, 0, 239}, {0.12073493251172604, 0.04295664029960759, 0.05098123495764951}},
        Case{"dodecahedron-960.off", {155, 318, 466, 508, 574, 654, 773}, 0.1327044820075844, "random",
             Status::visit_limit, 900, {0, 5, 175}, {0.13056218295177677, 0.1166715432528607, 0.1327044820075844}}}) {
    const Problem problem(test::shared_dataset(c.name), test::contact_settings(0.1), 7);
    Termination limits;
    limits.max_visits = 300;
    const Result r = SwapSolver().solve(problem, limits);
    EXPECT_EQ(r.elements, c.elements) << c.name;
    EXPECT_NEAR(r.quality.q1, c.q1, 5e-11) << c.name;
    EXPECT_TRUE(r.quality.force_closure) << c.name;
    EXPECT_EQ(r.status, c.status) << c.name;
    EXPECT_EQ(r.visits, c.visits) << c.name;
    EXPECT_EQ(r.start, c.start) << c.name;
    ASSERT_EQ(r.runs.size(), 3u) << c.name;
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(r.runs[i].start_element, c.starts[i]) << c.name << " " << r.runs[i].start;
      EXPECT_NEAR(r.runs[i].quality.q1, c.q1s[i], 5e-11) << c.name << " " << r.runs[i].start;
    }
  }
}

// Every 3-subset of the square's sides is a rotation of {0, 1, 2}: whatever the swap does, it
// ends at the optimum.
TEST(Swap, EqualsTheOptimumWhereEverySetIsEquivalent) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.5), 3);
  const Result optimum = ExhaustiveSolver().solve(problem, Termination{});
  for (const auto& start : {"closest", "furthest", "random", "2"}) {
    const Result heuristic = SwapSolver(options_with(Sampling::deterministic, {start})).solve(problem, Termination{});
    EXPECT_NEAR(heuristic.quality.q1, optimum.quality.q1, 1e-12);
  }
  // And with all candidates chosen there is a single set.
  const Problem all(test::shared_dataset("lshape.xy"), test::contact_settings(0.3), 6);
  EXPECT_EQ(SwapSolver().solve(all, Termination{}).quality.q1, ExhaustiveSolver().solve(all, Termination{}).quality.q1);
}

TEST(Swap, SameSeedSameResult) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1), 5);
  Termination limits;
  limits.max_visits = 60;
  for (Sampling sampling : {Sampling::deterministic, Sampling::random}) {
    const Result a = SwapSolver(options_with(sampling, {"random", "closest"}), seeded(42)).solve(problem, limits);
    const Result b = SwapSolver(options_with(sampling, {"random", "closest"}), seeded(42)).solve(problem, limits);
    test::expect_same_result(a, b, to_string(sampling));
    EXPECT_EQ(a.runs[0].start_element, b.runs[0].start_element);
    EXPECT_EQ(a.seed, 42u);
  }
  // Another seed moves the random start.
  std::set<int> starts;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    starts.insert(
        SwapSolver(options_with(Sampling::random, {"random"}), seeded(seed)).solve(problem, limits).start_element);
  }
  EXPECT_GT(starts.size(), 1u);
}

TEST(Swap, ManualSamplingFollowsTheCandidateList) {
  const std::vector<int> candidates = {9, 3, 27, 14, 30, 1};
  const Problem problem(test::shared_dataset("rectangle-3x1.xy", 2), test::contact_settings(0.3), 3, Measure::q1, candidates);
  Termination initial_only;
  initial_only.max_visits = 3;
  const Result r = SwapSolver(options_with(Sampling::manual, {})).solve(problem, initial_only);
  EXPECT_EQ(r.elements, (std::vector<int>{3, 9, 27}));
  EXPECT_EQ(r.start, "manual");
  const Result all = SwapSolver(options_with(Sampling::manual, {})).solve(problem, Termination{});
  EXPECT_EQ(all.visits, 6);
  for (int e : all.elements) EXPECT_NE(std::find(candidates.begin(), candidates.end(), e), candidates.end());
}

TEST(Swap, PaperRankingOnlyClimbsThroughForceClosure) {
  // Frictionless 2D needs 4 points; with 3 no set is force closure, so under the paper's ranking
  // no swap is ever kept, while signed Q1 still climbs towards closure.
  const Problem paper(test::shared_dataset("lshape.xy", 2), test::contact_settings(0.0), 3, Measure::q1, {}, NonClosureRanking::zero);
  const Problem signed_rank(test::shared_dataset("lshape.xy", 2), test::contact_settings(0.0), 3);
  const SwapOptions options = options_with(Sampling::deterministic, {"closest"});
  const Result flat = SwapSolver(options).solve(paper, Termination{});
  const Result climbing = SwapSolver(options).solve(signed_rank, Termination{});
  EXPECT_EQ(flat.runs[0].trace.size(), 1u);
  EXPECT_GT(climbing.runs[0].trace.size(), 1u);
  EXPECT_GE(climbing.quality.signed_q1, flat.quality.signed_q1);
}

TEST(Swap, MeasureQ2MaximisesTheVolume) {
  const Problem q2(test::shared_dataset("rectangle-3x1.xy", 1), test::contact_settings(0.2), 4, Measure::q2);
  const Result r = SwapSolver().solve(q2, Termination{});
  ASSERT_TRUE(r.quality.force_closure);
  const Result best = ExhaustiveSolver().solve(q2, Termination{});
  EXPECT_LE(r.quality.q2, best.quality.q2 * (1 + 1e-12));
  // Exhaustive under Q2 finds at least the volume of the Q1 optimum.
  const Problem q1(test::shared_dataset("rectangle-3x1.xy", 1), test::contact_settings(0.2), 4);
  EXPECT_GE(best.quality.q2, ExhaustiveSolver().solve(q1, Termination{}).quality.q2 * (1 - 1e-12));
}

TEST(Swap, BadSettingsAreRefused) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.3), 3);
  Termination too_few;
  too_few.max_visits = 2;
  EXPECT_THROW(SwapSolver().solve(problem, too_few), std::invalid_argument);
  EXPECT_THROW(SwapSolver(options_with(Sampling::deterministic, {"middle"})), std::invalid_argument);
  const Problem restricted(test::shared_dataset("square.xy"), test::contact_settings(0.3), 2, Measure::q1, {0, 1});
  EXPECT_THROW(SwapSolver(options_with(Sampling::deterministic, {"3"})).solve(restricted, Termination{}),
               std::invalid_argument);
  const auto& declared = SwapOptions::declaration();
  EXPECT_THROW(declared.parse({{"distance", "manhattan"}}, "--solver swap"), std::invalid_argument);
  EXPECT_THROW(declared.parse({{"max-subsets", "5"}}, "--solver swap"), std::invalid_argument);
  EXPECT_THROW(declared.parse({{"seed", "99"}}, "--solver swap"), std::invalid_argument);  // a run setting
  const SwapOptions parsed = declared.parse({{"starts", "furthest, 12"}}, "--solver swap");
  EXPECT_EQ(parsed.starts, (std::vector<std::string>{"furthest", "12"}));
}

// The rules that belong to swap are swap's: checked against the Problem at solve time, or by its
// settings declaration, not by the command line.
TEST(Swap, ManualSamplingNeedsACandidateList) {
  const Problem everything(test::shared_dataset("square.xy"), test::contact_settings(0.3), 2);
  try {
    SwapSolver(options_with(Sampling::manual, {})).solve(everything, Termination{});
    FAIL() << "manual sampling ran without a candidate list";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "--sampling manual visits the --candidates list in its order: give --candidates");
  }
}

TEST(Swap, SettingsThatDoNotApplyToTheSamplingAreRefused) {
  const auto& declared = SwapOptions::declaration();
  try {
    declared.parse({{"sampling", "manual"}, {"starts", "closest"}}, "--solver swap");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "--starts does not apply to --sampling manual, which visits the --candidates list in order");
  }
  for (const char* sampling : {"random", "manual"}) {
    for (const char* setting : {"distance", "neighborhood"}) {
      EXPECT_THROW(declared.parse({{"sampling", sampling}, {setting, "standard"}}, "--solver swap"),
                   std::invalid_argument)
          << sampling << " " << setting;
    }
  }
  EXPECT_NO_THROW(declared.parse({{"sampling", "random"}, {"starts", "random,3"}}, "--solver swap"));
  // And the settings in effect leave them out.
  std::vector<std::string> names;
  for (const auto& value : declared.values(options_with(Sampling::manual, {}))) names.push_back(value.name);
  EXPECT_EQ(names, (std::vector<std::string>{"sampling", "prune", "init"}));
  names.clear();
  for (const auto& value : declared.values(options_with(Sampling::random, {"random"}))) names.push_back(value.name);
  EXPECT_EQ(names, (std::vector<std::string>{"sampling", "starts", "prune", "init"}));
}

namespace {

// Everything a result says about the search, apart from timings.
void expect_same_search(const Result& a, const Result& b, const std::string& what, bool same_counts) {
  EXPECT_EQ(a.elements, b.elements) << what;
  EXPECT_EQ(a.quality.q1, b.quality.q1) << what;
  EXPECT_EQ(a.quality.q2, b.quality.q2) << what;
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.visits, b.visits) << what;
  EXPECT_EQ(a.start, b.start) << what;
  ASSERT_EQ(a.runs.size(), b.runs.size()) << what;
  for (std::size_t r = 0; r < a.runs.size(); ++r) {
    EXPECT_EQ(a.runs[r].elements, b.runs[r].elements) << what << " start " << r;
    EXPECT_EQ(a.runs[r].visits, b.runs[r].visits) << what << " start " << r;
    ASSERT_EQ(a.runs[r].trace.size(), b.runs[r].trace.size()) << what << " start " << r;
    for (std::size_t i = 0; i < a.runs[r].trace.size(); ++i) {
      EXPECT_EQ(a.runs[r].trace[i].value, b.runs[r].trace[i].value) << what;
    }
  }
  if (same_counts) {
    EXPECT_EQ(a.evaluations, b.evaluations) << what;
    EXPECT_EQ(a.pruned, b.pruned) << what;
    EXPECT_EQ(a.bound_evaluations, b.bound_evaluations) << what;
    test::expect_same_trace(a.trace, b.trace, what);
  }
}

struct SearchCase {
  std::string model;
  int refinement, points;
  double mu;
  long long visits;  // 0 = every element
};

const std::vector<SearchCase> kReferenceCases = {
    {"rectangle-3x1-256.xy", 0, 5, 0.01, 0}, {"rectangle-3x1-256.xy", 0, 5, 0.05, 0},
    {"ellipse-2x1-400.xy", 0, 4, 0.15, 0},   {"ellipse-2x1-400.xy", 0, 9, 0.25, 0},
    {"tetrahedron-256.off", 0, 4, 0.1, 0},   {"tetrahedron-256.off", 0, 8, 0.2, 120},
    {"dodecahedron-960.off", 0, 7, 0.1, 80}, {"pawn-1248.off", 0, 7, 0.1, 60},
    {"pawn-312.off", 0, 6, 0.0, 60},         {"lshape.xy", 2, 4, 0.0, 0},
};

}  // namespace

// Pruning never changes what the walk does: the same sets, visits and traces as the plain
// search, with fewer evaluations.
TEST(Swap, PruningChoosesWhatThePlainSearchChooses) {
  long long pruned = 0, evaluated = 0;
  for (const SearchCase& c : kReferenceCases) {
    const Problem problem(test::shared_dataset(c.model, c.refinement), test::contact_settings(c.mu), c.points);
    Termination limits;
    if (c.visits) limits.max_visits = c.visits;
    SwapOptions plain, pruning;
    plain.prune = false;
    const Result a = SwapSolver(plain).solve(problem, limits);
    const Result b = SwapSolver(pruning).solve(problem, limits);
    const std::string what = c.model + " m " + std::to_string(c.points) + " mu " + std::to_string(c.mu);
    expect_same_search(a, b, what, false);
    EXPECT_EQ(a.pruned, 0) << what;
    EXPECT_EQ(b.evaluations + b.pruned, a.evaluations) << what;
    pruned += b.pruned;
    evaluated += a.evaluations;
  }
  // On these cases the bounds rule out a good share of the trial sets.
  EXPECT_GT(pruned, evaluated / 5);
}

// The starts run in parallel, but nothing in the result depends on how many threads ran them.
TEST(Swap, ResultIndependentOfTheThreadCount) {
  for (const SearchCase& c : {kReferenceCases[3], kReferenceCases[7]}) {
    const Problem problem(test::shared_dataset(c.model, c.refinement), test::contact_settings(c.mu), c.points);
    Termination limits;
    if (c.visits) limits.max_visits = c.visits;
    limits.max_evaluations = 100;  // shared between the starts: an equal part each
    RunSettings one, two;
    one.threads = 1;
    two.threads = 2;
    const Result a = SwapSolver({}, one).solve(problem, limits);
    const Result b = SwapSolver({}, two).solve(problem, limits);
    expect_same_search(a, b, c.model, true);
    EXPECT_LE(a.evaluations, 100);
  }
}

// A time limit is shared by the starts: each gets its part, so none is skipped for lack of time
// that an earlier one used up.
TEST(Swap, TimeLimitIsSharedByTheStarts) {
  // The hull kernel keeps every walk far from done within its share.
  const Problem problem(test::shared_dataset("pawn-1248.off"), test::contact_settings(0.1), 8, Measure::q1, {},
                        NonClosureRanking::signed_q1, Kernel::hull);
  // Each start's share is sized from the time of one evaluation, so that it has time for a few
  // visits on a busy machine and on a sanitizer build (ten times slower) alike.
  std::vector<int> some(problem.points());
  for (int i = 0; i < problem.points(); ++i) some[i] = 150 * i;
  const auto began = std::chrono::steady_clock::now();
  problem.evaluate(some);
  const double one_evaluation = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  Termination limits;
  limits.time_limit = 3 * std::max(0.5, 2.0 * (problem.points() + 1) * one_evaluation);
  RunSettings one;
  one.threads = 1;
  const Result r = SwapSolver({}, one).solve(problem, limits);
  ASSERT_EQ(r.runs.size(), 3u);
  for (const auto& run : r.runs) {
    EXPECT_NE(run.status, Status::skipped);
    EXPECT_GT(run.visits, problem.points());
  }
  EXPECT_EQ(r.status, Status::time_limit);
}

// The visited elements are what each walk took from its sampling sequence: its m initial
// elements and every later visit, so a capped single walk lists exactly its visit count, and the
// result the union over the starts.
TEST(Swap, RecordsTheElementsItsWalksVisited) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.2), 6);
  Termination capped;
  capped.max_visits = 25;
  const Result one = SwapSolver(options_with(Sampling::deterministic, {"closest"})).solve(problem, capped);
  ASSERT_EQ(one.visits, 25);
  EXPECT_EQ(one.visited_elements.size(), 25u);
  EXPECT_TRUE(std::is_sorted(one.visited_elements.begin(), one.visited_elements.end()));
  EXPECT_EQ(std::adjacent_find(one.visited_elements.begin(), one.visited_elements.end()), one.visited_elements.end());
  for (int element : one.elements) {
    EXPECT_TRUE(std::binary_search(one.visited_elements.begin(), one.visited_elements.end(), element)) << element;
  }
  EXPECT_TRUE(std::binary_search(one.visited_elements.begin(), one.visited_elements.end(), one.start_element));

  const Result three =
      SwapSolver(options_with(Sampling::deterministic, {"closest", "furthest", "random"})).solve(problem, capped);
  ASSERT_EQ(three.runs.size(), 3u);
  std::vector<int> expected;
  for (const auto& run : three.runs) {
    EXPECT_EQ(run.visited_elements.size(), 25u);
    expected.insert(expected.end(), run.visited_elements.begin(), run.visited_elements.end());
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(three.visited_elements, expected);
  EXPECT_GT(three.visited_elements.size(), 25u);  // the walks start far apart
}
