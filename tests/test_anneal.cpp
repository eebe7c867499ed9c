#include "limit_checks.h"
#include "test_support.h"

#include <anneal/anneal.h>
#include <anneal/schedule.h>
#include <exhaustive/exhaustive.h>
#include <holdfast/problem.h>
#include <registry.h>
#include <holdfast/element_ids.h>
#include <swap/swap.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace holdfast;

namespace {

RunSettings seeded(std::uint64_t seed) {
  RunSettings run;
  run.seed = seed;
  run.threads = 1;
  return run;
}

// What `make` threw as std::invalid_argument; empty (and a test failure) when it threw nothing.
template <typename Make>
std::string refusal(Make make) {
  try {
    make();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "nothing was refused";
  return {};
}

}  // namespace

// ----------------------------------------------------------------------------- the schedules

TEST(AnnealSchedule, BothCoolingsRunFromOneToTheFinalRatio) {
  for (Cooling cooling : {Cooling::geometric, Cooling::ingber}) {
    EXPECT_DOUBLE_EQ(temperature_fraction(cooling, 0.0, 1e-3, 4), 1.0);
    EXPECT_NEAR(temperature_fraction(cooling, 1.0, 1e-3, 4), 1e-3, 1e-15);
    double last = 2.0;
    for (double g = 0.0; g <= 1.0; g += 0.01) {
      const double t = temperature_fraction(cooling, g, 1e-3, 4);
      EXPECT_LT(t, last);
      last = t;
    }
  }
  // Ingber's schedule falls faster at first than the geometric one with the same end points.
  EXPECT_LT(temperature_fraction(Cooling::ingber, 0.1, 1e-3, 4), temperature_fraction(Cooling::geometric, 0.1, 1e-3, 4));
  // D = 1 is the geometric schedule.
  EXPECT_DOUBLE_EQ(temperature_fraction(Cooling::ingber, 0.3, 1e-3, 1),
                   temperature_fraction(Cooling::geometric, 0.3, 1e-3, 1));
}

TEST(AnnealSchedule, IngberStepsShrinkWithTheTemperature) {
  // tau ((1 + 1/tau)^u - 1), from 0 at u = 0 to 1 as u goes to 1, at every temperature.
  for (double tau : {1.0, 0.1, 1e-4}) {
    EXPECT_EQ(ingber_step(tau, 0.0), 0.0);
    EXPECT_NEAR(ingber_step(tau, 1.0), 1.0, 1e-12);
    EXPECT_NEAR(ingber_step(tau, 0.5), tau * (std::pow(1.0 + 1.0 / tau, 0.5) - 1.0), 1e-12);
  }
  // The median step falls with the temperature.
  EXPECT_GT(ingber_step(1.0, 0.5), ingber_step(0.1, 0.5));
  EXPECT_GT(ingber_step(0.1, 0.5), ingber_step(1e-4, 0.5));
}

// ------------------------------------------------------------------------------ the settings

TEST(AnnealSettings, BadValuesAreRefusedNamingTheSetting) {
  const auto& declared = AnnealOptions::declaration();
  const auto refused = [&](const std::string& name, const std::string& value) {
    const std::string message = refusal([&] { make_solver("anneal", {{name, value}}); });
    EXPECT_TRUE(test::contains(message, "--" + name)) << message;
  };
  refused("cooling", "linear");
  refused("final-ratio", "0");
  refused("final-ratio", "2");
  refused("initial-acceptance", "1");
  refused("initial-temperature", "-1");
  refused("global-moves", "1.5");
  refused("reheats", "-1");
  refused("move-candidates", "0");
  refused("evaluations-per-candidate", "0");
  refused("ingber-dimensions", "x");
  refused("init", "closest");
  refused("init", "1,,2");
  refused("init", "3,-1");
  EXPECT_THROW(declared.parse({{"max-subsets", "5"}}, "--solver anneal"), std::invalid_argument);
  // A given temperature leaves nothing to estimate it from samples.
  EXPECT_THROW(declared.parse({{"initial-temperature", "0.1"}, {"initial-acceptance", "0.3"}}, "--solver anneal"),
               std::invalid_argument);
  EXPECT_NO_THROW(declared.parse({{"init", "swap"}, {"cooling", "ingber"}}, "--solver anneal"));
  EXPECT_EQ(declared.parse({{"init", "4, 9,2"}}, "--solver anneal").init, "4, 9,2");
}

TEST(AnnealSettings, AnInitialSetMustBeMDistinctCandidates) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 3, Measure::q1,
                        {0, 1, 2, 3, 4, 5, 6, 7, 8});
  const auto refused = [&](const std::string& init) {
    AnnealOptions options;
    options.init = init;
    return refusal([&] { AnnealSolver(options, seeded(1)).solve(problem, Termination{}); });
  };
  EXPECT_EQ(refused("1,2"), "--init lists 2 elements, but --points is 3");
  EXPECT_EQ(refused("1,2,12"), "--init: element 12 is out of range (the model has 12 elements, ids 0 to 11)");
  EXPECT_EQ(refused("1,2,10"), "--init: element 10 is not among the --candidates");
  EXPECT_EQ(refused("1,2,1"), "--init: element 1 is listed twice");
  // The same rules for the swap's walks.
  SwapOptions swap;
  swap.init = "1,2,10";
  EXPECT_EQ(refusal([&] { SwapSolver(swap, seeded(1)).solve(problem, Termination{}); }),
            "--init: element 10 is not among the --candidates");
  swap.init = "swap";
  EXPECT_TRUE(test::contains(refusal([&] { swap.validate(); }), "--init swap is for --solver anneal only"));
}

TEST(AnnealSettings, LimitsItDoesNotHonourAreRefusedByName) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.3), 3);
  Termination visits;
  visits.max_visits = 10;
  EXPECT_TRUE(test::contains(refusal([&] { AnnealSolver().solve(problem, visits); }), "max-visited"));
  Termination stall;
  stall.max_stall = 10;
  EXPECT_TRUE(test::contains(refusal([&] { AnnealSolver().solve(problem, stall); }), "max-stall"));
}

// ---------------------------------------------------------------------------------- the search

TEST(Anneal, TheSameSeedGivesTheIdenticalResult) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  Termination limits;
  limits.max_evaluations = 300;
  const auto solve = [&](std::uint64_t seed, const std::string& cooling) {
    return make_solver("anneal", {{"cooling", cooling}}, seeded(seed))->solve(problem, limits);
  };
  for (const std::string cooling : {"geometric", "ingber"}) {
    const Result a = solve(11, cooling), b = solve(11, cooling);
    test::expect_same_result(a, b, cooling);
    EXPECT_EQ(a.pruned, b.pruned);
    EXPECT_EQ(a.visits, b.visits);
    EXPECT_EQ(a.seed, 11u);
    EXPECT_LE(a.evaluations, 300);
    // The moves are drawn from the seed: other seeds walk other chains.
    std::set<std::vector<long long>> chains;
    for (std::uint64_t seed : {1, 2}) {
      const Result other = solve(seed, cooling);
      std::vector<long long> chain = {other.visits, other.pruned};
      for (const auto& point : other.trace) chain.push_back(point.evaluations);
      chains.insert(chain);
    }
    EXPECT_GT(chains.size(), 1u) << cooling;
  }
}

// Annealing at its default budget (evaluations-per-candidate x the candidates) reaches the
// exhaustive optimum on small models, for every seed tried.
TEST(Anneal, ReachesTheExhaustiveOptimumOnSmallModelsAtItsDefaultBudget) {
  struct Case {
    std::string name;
    int refinement;
    double mu;
    int edges, points;
  };
  for (const Case& c : {Case{"triangle.xy", 2, 0.3, 8, 3}, Case{"lshape.xy", 2, 0.2, 8, 4},
                        Case{"rectangle-3x1.xy", 1, 0.1, 8, 4}, Case{"tetrahedron.off", 1, 0.3, 4, 4},
                        Case{"octahedron.off", 1, 0.3, 4, 4}, Case{"cube.off", 0, 0.5, 4, 4}}) {
    const Problem problem(test::shared_dataset(c.name, c.refinement), test::contact_settings(c.mu, c.edges), c.points);
    const Result optimum = ExhaustiveSolver().solve(problem, Termination{});
    ASSERT_GT(optimum.quality.q1, 0.0) << c.name;
    const long long budget = AnnealSolver().default_budget(problem);
    for (std::uint64_t seed : {1, 2}) {
      const Result annealed = AnnealSolver({}, seeded(seed)).solve(problem, Termination{});
      EXPECT_NEAR(annealed.quality.q1, optimum.quality.q1, 1e-12 * optimum.quality.q1) << c.name << " seed " << seed;
      EXPECT_LE(annealed.evaluations, budget) << c.name;
    }
  }
}

TEST(Anneal, ClimbsFromASetThatIsNotForceClosure) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 4);
  AnnealOptions options;
  options.init = "0,1,2,3";  // four consecutive segments
  ASSERT_FALSE(problem.score(problem.report({0, 1, 2, 3})).resists);
  const Result result = AnnealSolver(options, seeded(5)).solve(problem, Termination{});
  EXPECT_GT(result.quality.q1, 0.0);
  ASSERT_FALSE(result.trace.empty());
  EXPECT_FALSE(result.trace.front().force_closure);  // the trace begins at the given set
  EXPECT_EQ(result.trace.front().evaluations, 1);
  EXPECT_TRUE(result.trace.back().force_closure);
  for (std::size_t i = 1; i < result.trace.size(); ++i) {
    EXPECT_GT(result.trace[i].evaluations, result.trace[i - 1].evaluations);
    if (result.trace[i].force_closure == result.trace[i - 1].force_closure) {
      EXPECT_GT(result.trace[i].value, result.trace[i - 1].value);
    }
  }
  EXPECT_EQ(result.start, "init");
}

TEST(Anneal, FromTheSwapNeverEndsBelowIt) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 6);
  Termination limits;
  limits.max_evaluations = 1200;
  AnnealOptions options;
  options.init = "swap";
  const Result annealed = AnnealSolver(options, seeded(2)).solve(problem, limits);
  Termination half;
  half.max_evaluations = 600;
  const Result swapped = SwapSolver({}, seeded(2)).solve(problem, half);
  EXPECT_GE(annealed.quality.q1, swapped.quality.q1);
  EXPECT_LE(annealed.evaluations, 1200);
  EXPECT_GT(annealed.evaluations, swapped.evaluations);  // the swap's evaluations count in the budget
  EXPECT_EQ(annealed.start, "swap");
}

TEST(Anneal, HonoursTheEvaluationTargetTimeAndCancelLimits) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  Termination evaluations;
  evaluations.max_evaluations = 300;
  const Result cut = AnnealSolver({}, seeded(1)).solve(problem, evaluations);
  EXPECT_LE(cut.evaluations, 300);
  EXPECT_GT(cut.evaluations, 150);

  Termination more;
  more.max_evaluations = 600;
  const Result full = AnnealSolver({}, seeded(1)).solve(problem, more);
  Termination target = more;
  target.target_quality = 0.5 * full.quality.q1;
  const auto run = [&](const Termination& limits) { return AnnealSolver({}, seeded(1)).solve(problem, limits); };
  test::expect_stops_at_target(run, target, full);

  EXPECT_EQ(test::expect_cancelled(run).elements.size(), 5u);

  Termination time;
  time.time_limit = 1e-9;
  EXPECT_EQ(AnnealSolver({}, seeded(1)).solve(problem, time).status, Status::time_limit);
}

// The default budget is evaluations-per-candidate x the candidates up to kDefaultBudgetCap: the
// small models of the reports keep 50 per candidate, a scan of thousands of elements the cap.
TEST(Anneal, TheDefaultBudgetIsPerCandidateUpToItsCap) {
  const Problem small(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  ASSERT_EQ(small.candidates().size(), 312u);
  EXPECT_EQ(AnnealSolver().default_budget(small), 50 * 312);
  const Problem large(test::shared_dataset("pawn-1248.off", 1), test::contact_settings(0.1, 4), 5);
  ASSERT_EQ(large.candidates().size(), 4992u);  // 50 x 4992 = 249,600 is past the cap
  EXPECT_EQ(AnnealSolver().default_budget(large), AnnealSolver::kDefaultBudgetCap);
  AnnealOptions fewer;
  fewer.evaluations_per_candidate = 2;  // 9,984: below the cap, which then does not bind
  EXPECT_EQ(AnnealSolver(fewer).default_budget(large), 2 * 4992);
  // The cap binds exactly past kDefaultBudgetCap / evaluations-per-candidate candidates.
  AnnealOptions more;
  more.evaluations_per_candidate = AnnealSolver::kDefaultBudgetCap / 4992 + 1;
  EXPECT_EQ(AnnealSolver(more).default_budget(large), AnnealSolver::kDefaultBudgetCap);
  more.evaluations_per_candidate -= 1;
  EXPECT_EQ(AnnealSolver(more).default_budget(large), more.evaluations_per_candidate * 4992);
}

// Whichever budget ends the run (the default one, --max-evaluations or --time-limit), the
// schedule follows it to the end: the last progress report is at 100 % and the final temperature.
TEST(Anneal, TheScheduleCoolsFullyByWhicheverBudgetIsSet) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  AnnealOptions options;
  options.initial_temperature = 0.01;  // so that the final one is known: 0.01 x final-ratio
  options.frozen_moves = 0;            // one cycle, no reheats
  const auto last_report = [&](const Termination& termination, Status expected, const Problem& on) {
    AnnealSolver solver(options, seeded(3));
    Progress last;
    int reports = 0;
    solver.set_progress([&](const Progress& progress) {
      last = progress;
      ++reports;
    });
    const Result result = solver.solve(on, termination);
    EXPECT_EQ(result.status, expected);
    EXPECT_GT(reports, 1);
    return std::make_pair(result, last);
  };
  const auto final_temperature = [](const Progress& progress) {
    const auto at = progress.detail.find("T ");
    return at == std::string::npos ? -1.0 : std::stod(progress.detail.substr(at + 2));
  };
  const double cold = options.initial_temperature * options.final_ratio;

  // The default budget, on a model small enough for it to be quick.
  const Problem lshape(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 4);
  const auto [by_default, default_end] = last_report(Termination{}, Status::exhausted, lshape);
  EXPECT_DOUBLE_EQ(default_end.done, 100.0);
  EXPECT_NEAR(final_temperature(default_end), cold, 1e-3 * cold);
  EXPECT_LE(by_default.evaluations, AnnealSolver().default_budget(lshape));

  Termination evaluations;
  evaluations.max_evaluations = 400;
  const auto [by_evaluations, evaluations_end] = last_report(evaluations, Status::evaluation_limit, problem);
  EXPECT_DOUBLE_EQ(evaluations_end.done, 100.0);
  EXPECT_NEAR(final_temperature(evaluations_end), cold, 1e-3 * cold);
  EXPECT_LE(by_evaluations.evaluations, 400);

  // The time alone: an evaluation budget far out of reach, so that only the clock cools it.
  Termination time;
  time.time_limit = 0.3;
  time.max_evaluations = 1000000000;
  const auto [by_time, time_end] = last_report(time, Status::time_limit, problem);
  EXPECT_DOUBLE_EQ(time_end.done, 100.0);
  EXPECT_NEAR(final_temperature(time_end), cold, 1e-3 * cold);
  EXPECT_LT(by_time.evaluations, 1000000);

  // Cancelled a tenth of the way: the schedule is still hot, and the result is the best so far.
  std::atomic<bool> cancelled{false};
  Termination cancel;
  cancel.cancel = &cancelled;
  cancel.max_evaluations = 400;
  AnnealSolver solver(options, seeded(3));
  Progress last;
  solver.set_progress([&](const Progress& progress) {
    last = progress;
    if (progress.done > 10.0) cancelled = true;
  });
  const Result stopped = solver.solve(problem, cancel);
  EXPECT_EQ(stopped.status, Status::cancelled);
  EXPECT_LT(last.done, 100.0);
  EXPECT_GT(final_temperature(last), cold);
  EXPECT_EQ(stopped.elements.size(), 5u);
  EXPECT_DOUBLE_EQ(stopped.quality.q1, problem.report(stopped.elements).q1);
  EXPECT_FALSE(stopped.trace.empty());
  EXPECT_DOUBLE_EQ(stopped.trace.back().value, problem.score(problem.report(stopped.elements)).value);
}

TEST(Anneal, MaximisesTheVolumeForMeasureQ2) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 4, Measure::q2);
  const Result optimum = ExhaustiveSolver().solve(problem, Termination{});
  const Result annealed = AnnealSolver({}, seeded(1)).solve(problem, Termination{});
  EXPECT_NEAR(annealed.quality.q2, optimum.quality.q2, 1e-12 * optimum.quality.q2);
}

// ---------------------------------------------------------------------- swap from a given set

TEST(SwapInit, EveryWalkBeginsWithTheGivenSet) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  SwapOptions options;
  options.init = "3,40,41,200,310";
  Termination limits;
  limits.max_visits = 40;
  const Result result = SwapSolver(options, seeded(1)).solve(problem, limits);
  const double given = problem.score(problem.report({3, 40, 41, 200, 310})).value;
  ASSERT_EQ(result.runs.size(), 3u);
  for (const Result& walk : result.runs) {
    ASSERT_FALSE(walk.trace.empty());
    EXPECT_EQ(walk.trace.front().value, given);  // its first evaluation
    EXPECT_GE(problem.score(walk.quality).value, given);
  }
  // Without --init the walks begin elsewhere and choose otherwise.
  const Result plain = SwapSolver({}, seeded(1)).solve(problem, limits);
  EXPECT_NE(plain.runs[0].trace.front().value, given);
}

// --------------------------------------------------------------------------- the command line

TEST(AnnealCli, BadValuesAreOneLineAndExitTwo) {
  const std::string model = test::dataset("square.xy");
  const std::vector<std::string> anneal = {"search", model, "--points", "3", "--solver", "anneal"};
  const auto with = [&](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  test::expect_usage_error(with(anneal, {"--cooling", "linear"}), {"--cooling"});
  test::expect_usage_error(with(anneal, {"--final-ratio", "0"}), {"--final-ratio"});
  test::expect_usage_error(with(anneal, {"--global-moves", "2"}), {"--global-moves"});
  test::expect_usage_error(with(anneal, {"--init", "0,1"}), {"--init lists 2 elements, but --points is 3"});
  test::expect_usage_error(with(anneal, {"--init", "0,1,9"}), {"--init: element 9 is out of range"});
  test::expect_usage_error(with(anneal, {"--init", "zero"}), {"--init: 'zero' is not valid"});
  test::expect_usage_error(with(anneal, {"--max-visited", "5"}), {"--max-visited does not apply to --solver anneal"});
  test::expect_usage_error(with(anneal, {"--sampling", "random"}), {"--sampling does not apply to --solver anneal"});
  const std::vector<std::string> swap = {"search", model, "--points", "3"};
  test::expect_usage_error(with(swap, {"--init", "swap"}), {"--init swap is for --solver anneal only"});
  test::expect_usage_error(with(swap, {"--init", "0,0,1"}), {"--init: element 0 is listed twice"});
  test::expect_usage_error(with(swap, {"--cooling", "ingber"}), {"--cooling does not apply to --solver swap"});
}

TEST(AnnealCli, PrintsItsSettingsSeedAndStart) {
  const test::CliRun run = test::run_cli({"search", test::dataset("lshape.xy"), "--refine", "1", "--points", "4",
                                          "--solver", "anneal", "--init", "0,3,6,9", "--seed", "4", "--cooling",
                                          "ingber", "--quiet", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result.at("solver"), "anneal");
  EXPECT_EQ(result.at("solver_settings").at("cooling"), "ingber");
  EXPECT_EQ(result.at("solver_settings").at("init"), "0,3,6,9");
  EXPECT_EQ(result.at("seed"), 4);
  EXPECT_EQ(result.at("start"), "init");
  EXPECT_EQ(result.at("elements").size(), 4u);
}
