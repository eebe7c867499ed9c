// polish (solvers/polish/polish.h): the refinement of discrete results, its settings and limits,
// and --polish on the command line.
#include "limit_checks.h"
#include "test_support.h"

#include <exhaustive/exhaustive.h>
#include <holdfast/problem.h>
#include <holdfast/random.h>
#include <polish/polish.h>
#include <registry.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace holdfast;
using nlohmann::json;

namespace {

std::shared_ptr<const Model> square() { return test::shared_dataset("square.xy"); }

// The result of a discrete solver that chose `elements`: their centres, reported.
Result discrete_start(const Problem& problem, std::vector<int> elements) {
  std::sort(elements.begin(), elements.end());
  Result start;
  start.solver = "given";
  start.elements = elements;
  start.quality = problem.report(elements);
  return start;
}

PolishOptions budget(std::int64_t evaluations) {
  PolishOptions options;
  options.evaluations = evaluations;
  return options;
}

// Whether `contact` lies on its host element with that element's inward normal, checked
// without the walker's code: the point's projection onto the segment's line (2D) or the
// triangle's plane (3D) is the point itself and falls inside the element.
void expect_on_surface(const Model& model, const Contact& contact) {
  ASSERT_GE(contact.element, 0);
  ASSERT_LT(contact.element, model.element_count());
  EXPECT_EQ(contact.normal, model.inward_normal(contact.element));
  const auto ids = model.element_vertices(contact.element);
  const auto& v = model.vertices();
  const double size = std::sqrt(model.element_size(contact.element));
  const double tolerance = 1e-12 * std::max(1.0, size);
  if (model.dimension() == 2) {
    const Eigen::Vector3d a = v[ids[0]], b = v[ids[1]];
    const double t = (contact.point - a).dot(b - a) / (b - a).squaredNorm();
    EXPECT_GE(t, -1e-12);
    EXPECT_LE(t, 1.0 + 1e-12);
    EXPECT_LE((a + t * (b - a) - contact.point).norm(), tolerance);
    return;
  }
  const Eigen::Vector3d a = v[ids[0]], b = v[ids[1]], c = v[ids[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  EXPECT_LE(std::abs((contact.point - a).dot(n.normalized())), tolerance);
  // Inside: the point is on the inner side of each edge.
  for (const auto& [p, q] : {std::pair(a, b), std::pair(b, c), std::pair(c, a)}) {
    EXPECT_GE((q - p).cross(contact.point - p).dot(n), -1e-12 * n.squaredNorm());
  }
}

bool moved_off_its_centre(const Model& model, const Contact& contact) {
  return (contact.point - model.centre(contact.element)).norm() > 1e-9;
}

}  // namespace

// ------------------------------------------------------------------------------ settings

TEST(PolishSettings, BadValuesAreRefusedNamingTheSetting) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"polish-algorithm", "newton"}, {"polish-step", "0"},         {"polish-step", "-1"},
      {"polish-reach", "0"},          {"polish-evaluations", "0"},  {"polish-evaluations", "1.5"},
      {"polish-seconds", "-1"},       {"polish-tolerance", "2"},    {"polish-tolerance", "nan"},
      {"polish-rounds", "0"},         {"init", "x"},                {"init", "1,,2"},
      {"init", "3,3"},                {"init", ""},                 {"init", "-1,2"},
      {"init", "1.5"},                {"init", "2,swap"}};
  for (const auto& [name, value] : bad) {
    SCOPED_TRACE(name + " '" + value + "'");
    try {
      make_solver("polish", {{name, value}});
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_TRUE(test::contains(error.what(), "--" + name + ": '" + value + "'")) << error.what();
    }
  }
  PolishOptions in_code;
  in_code.rounds = 0;
  EXPECT_THROW(in_code.validate(), std::invalid_argument);
  EXPECT_EQ((PolishOptions{"3,17,42"}).init_elements(), (std::vector<int>{3, 17, 42}));
}

TEST(PolishSettings, InitElementsMustFitTheProblem) {
  const Problem problem(test::shared_dataset("square.xy", 1), test::contact_settings(0.3), 3, Measure::q1,
                        {0, 2, 4, 6});
  const auto message = [&](const std::string& init) {
    try {
      make_solver("polish", {{"init", init}})->solve(problem, Termination{});
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_TRUE(test::contains(message("0,2"), "--init: 2 element ids given for 3 points")) << message("0,2");
  EXPECT_TRUE(test::contains(message("0,2,8"), "--init: element 8 is out of range")) << message("0,2,8");
  EXPECT_TRUE(test::contains(message("0,2,5"), "--init: element 5 is not a candidate")) << message("0,2,5");
  EXPECT_EQ(make_solver("polish", {{"init", "6,0,2"}})->solve(problem, Termination{}).runs.at(0).elements,
            (std::vector<int>{0, 2, 6}));
}

TEST(PolishSettings, PolishResultRefusesWhatItCannotPolish) {
  auto model = square();
  const Problem problem(model, test::contact_settings(0.3), 3);
  Result empty;
  EXPECT_THROW(polish_result(problem, empty, {}), std::invalid_argument);
  Result from_file = discrete_start(problem, {0, 1, 2});
  from_file.contacts = {{model->centre(0), model->inward_normal(0), -1}};
  EXPECT_THROW(polish_result(problem, from_file, {}), std::invalid_argument);
  Termination walk;
  walk.max_visits = 10;
  try {
    polish_result(problem, discrete_start(problem, {0, 1, 2}), {}, walk);
    ADD_FAILURE() << "accepted --max-visited";
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(test::contains(error.what(), "--max-visited does not apply to --solver polish")) << error.what();
  }
}

TEST(PolishSettings, TakePolishSettingsLeavesTheSolversOwn) {
  ParamMap given = {{"polish-step", "0.5"}, {"polish-algorithm", "bobyqa"}, {"sampling", "random"}, {"init", "swap"}};
  const PolishOptions options = take_polish_settings(given);
  EXPECT_EQ(options.step, 0.5);
  EXPECT_EQ(options.algorithm, PolishAlgorithm::bobyqa);
  EXPECT_EQ(given, (ParamMap{{"sampling", "random"}, {"init", "swap"}}));
  ParamMap bad = {{"polish-rounds", "zero"}};
  EXPECT_THROW(take_polish_settings(bad), std::invalid_argument);
}

// -------------------------------------------------------------------------- the polishing

// Why the centres are not optimal here: on the unit square without friction a contact's only
// wrench is its normal force, and at a side's midpoint that force points at the centroid, so
// the four centres have no torque at all: their wrenches are flat, Q1 = 0. Moved to the corners
// in a pinwheel (each side's contact at the end that turns the square the same way as the
// opposite side's), the torques are +-lambda/2 and Q1 = 2a / sqrt(16 a^2 + 4) with a = lambda/2
// = 1/sqrt(2): 1/sqrt(6) (the facet distance of the tetrahedron (0, 1, a), (-1, 0, -a),
// (0, -1, a), (1, 0, -a)). Polishing the 4 segments must get close to it, and beat the best
// set of the square refined 3 times (32 segments, exhaustive), whose contacts are points of the
// coarse square too.
TEST(Polish, RaisesTheQualityWhereTheCentresAreNotOptimal2D) {
  const Problem coarse(square(), test::contact_settings(0.0), 4);
  const Result start = discrete_start(coarse, {0, 1, 2, 3});
  ASSERT_EQ(start.quality.q1, 0.0);
  const Result polished = polish_result(coarse, start, {});
  EXPECT_TRUE(polished.quality.force_closure);
  EXPECT_NEAR(polished.quality.q1, 1.0 / std::sqrt(6.0), 1e-3 / std::sqrt(6.0));
  EXPECT_GT(polish_gain(coarse, start, polished), 0.4);

  const Problem fine(test::shared_dataset("square.xy", 3), test::contact_settings(0.0), 4);
  const Result best_fine = ExhaustiveSolver().solve(fine, Termination{});
  EXPECT_GT(best_fine.quality.q1, 0.3);
  EXPECT_GT(polished.quality.q1, best_fine.quality.q1);
  for (const auto& contact : polished.contacts) expect_on_surface(coarse.model(), contact);
}

// The same reason in 3D: the regular octahedron's face centroids lie on the rays from its
// centre along the face normals, so without friction no set of centres has any torque (Q1 = 0),
// while contacts moved off them hold the octahedron.
TEST(Polish, RaisesTheQualityWhereTheCentresAreNotOptimal3D) {
  const Problem problem(test::shared_dataset("octahedron.off"), test::contact_settings(0.0), 8);
  const Result start = discrete_start(problem, {0, 1, 2, 3, 4, 5, 6, 7});
  ASSERT_EQ(start.quality.q1, 0.0);
  const Result polished = polish_result(problem, start, budget(600));
  EXPECT_TRUE(polished.quality.force_closure);
  EXPECT_GT(polished.quality.q1, 0.05);
  for (const auto& contact : polished.contacts) {
    expect_on_surface(problem.model(), contact);
    EXPECT_TRUE(moved_off_its_centre(problem.model(), contact));
  }
}

TEST(Polish, NeverLowersTheQualityFromManyStarts) {
  struct Case {
    std::string model;
    int refine, points;
    double mu;
  };
  const std::vector<Case> cases = {{"lshape.xy", 1, 3, 0.2},       {"ellipse-2x1-400.xy", 0, 2, 0.1},
                                   {"triangle.xy", 2, 4, 0.3},     {"octahedron.off", 1, 4, 0.3},
                                   {"pawn-312.off", 0, 5, 0.1}};
  int raised = 0, starts = 0;
  for (const Case& c : cases) {
    auto model = test::shared_dataset(c.model, c.refine);
    const Problem problem(model, test::contact_settings(c.mu, 4), c.points);
    Rng rng(11);
    for (int trial = 0; trial < (model->dimension() == 2 ? 12 : 5); ++trial) {
      std::vector<int> set;
      while (static_cast<int>(set.size()) < c.points) {
        const int e = static_cast<int>(rng.below(model->element_count()));
        if (std::find(set.begin(), set.end(), e) == set.end()) set.push_back(e);
      }
      const Result start = discrete_start(problem, set);
      const Result polished = polish_result(problem, start, budget(model->dimension() == 2 ? 300 : 120));
      SCOPED_TRACE(c.model + " start " + std::to_string(trial));
      EXPECT_FALSE(is_better(problem.score(start.quality), problem.score(polished.quality)));
      EXPECT_GE(polish_gain(problem, start, polished), 0.0);
      EXPECT_EQ(polished.quality.q1, problem.report_contacts(polished.contacts).q1);
      ASSERT_EQ(polished.contacts.size(), set.size());
      for (std::size_t i = 0; i < polished.contacts.size(); ++i) {
        expect_on_surface(*model, polished.contacts[i]);
        EXPECT_EQ(polished.elements[i], polished.contacts[i].element);
      }
      EXPECT_TRUE(std::is_sorted(polished.elements.begin(), polished.elements.end()));
      raised += is_better(problem.score(polished.quality), problem.score(start.quality));
      ++starts;
    }
  }
  // Random sets are far from optimal: nearly all of them improve.
  EXPECT_GE(raised, starts * 3 / 4);
}

// Contacts cross into other elements: on the 400-segment ellipse and on the pawn the polished
// contacts end on elements the start did not hold.
TEST(Polish, ContactsCrossIntoOtherElements) {
  for (const std::string name : {"ellipse-2x1-400.xy", "pawn-312.off"}) {
    auto model = test::shared_dataset(name);
    const int points = model->dimension() == 2 ? 3 : 6;
    const Problem problem(model, test::contact_settings(0.1), points);
    Termination short_walks;
    short_walks.max_visits = 30;
    const Result start = make_solver("swap", {{"starts", "closest"}})->solve(problem, short_walks);
    const Result polished = polish_result(problem, start, budget(600));
    int crossed = 0;
    for (const auto& contact : polished.contacts) {
      expect_on_surface(*model, contact);
      crossed += std::find(start.elements.begin(), start.elements.end(), contact.element) == start.elements.end();
    }
    EXPECT_GT(crossed, 0) << name;
    EXPECT_GT(polish_gain(problem, start, polished), 0.0) << name;
  }
}

TEST(Polish, TheTraceClimbsFromTheStartToTheResult) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 4);
  const Result start = discrete_start(problem, {0, 3, 7, 11});
  const Result polished = polish_result(problem, start, {});
  ASSERT_GE(polished.trace.size(), 2u);
  EXPECT_EQ(polished.trace.front().evaluations, 0);
  EXPECT_EQ(polished.trace.front().value, problem.score(start.quality).value);
  for (std::size_t i = 1; i < polished.trace.size(); ++i) {
    EXPECT_GT(polished.trace[i].value, polished.trace[i - 1].value);
    EXPECT_GT(polished.trace[i].evaluations, polished.trace[i - 1].evaluations);
  }
  EXPECT_EQ(polished.trace.back().value, problem.score(polished.quality).value);
  EXPECT_LE(polished.trace.back().evaluations, polished.evaluations);
}

TEST(Polish, EveryAlgorithmRunsAndNeverLowersTheQuality) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  const Result start = discrete_start(problem, {3, 70, 140, 210, 280});
  for (const auto& name : polish_algorithm_names().names()) {
    PolishOptions options = budget(150);
    options.algorithm = polish_algorithm_names().from_string(name);
    const Result polished = polish_result(problem, start, options);
    EXPECT_GE(polish_gain(problem, start, polished), 0.0) << name;
    EXPECT_LE(polished.evaluations, 150) << name;
  }
}

// ------------------------------------------------------------- limits and reproducibility

TEST(PolishSolver, TheSameSeedGivesTheIdenticalResult) {
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.1, 4), 5);
  auto solve = [&](std::uint64_t seed) {
    RunSettings run;
    run.seed = seed;
    Termination limits;
    limits.max_evaluations = 500;
    return make_solver("polish", {{"polish-evaluations", "300"}}, run)->solve(problem, limits);
  };
  const Result first = solve(7), second = solve(7);
  ASSERT_EQ(first.contacts.size(), second.contacts.size());
  for (std::size_t i = 0; i < first.contacts.size(); ++i) {
    EXPECT_EQ(first.contacts[i].point, second.contacts[i].point);
    EXPECT_EQ(first.contacts[i].element, second.contacts[i].element);
  }
  test::expect_same_result(first, second);
  EXPECT_EQ(first.seed, 7u);
  EXPECT_EQ(first.start, "swap");
  ASSERT_EQ(first.runs.size(), 1u);
  EXPECT_EQ(first.runs[0].solver, "swap");
  EXPECT_GE(polish_gain(problem, first.runs[0], first), 0.0);
}

TEST(PolishSolver, HonoursTheEvaluationTimeTargetAndCancelLimits) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 4);
  PolishSolver solver(PolishOptions{"0,3,7,11"});
  const Result free_run = solver.solve(problem, Termination{});
  const double start_q1 = free_run.runs.at(0).quality.q1;
  ASSERT_GT(free_run.quality.q1, 1.1 * start_q1);

  Termination evaluations;
  evaluations.max_evaluations = 40;
  const Result cut = solver.solve(problem, evaluations);
  EXPECT_EQ(cut.status, Status::evaluation_limit);
  EXPECT_EQ(cut.evaluations, 40);

  Termination target;
  target.target_quality = 1.1 * start_q1;
  const auto run = [&](const Termination& limits) { return solver.solve(problem, limits); };
  test::expect_stops_at_target(run, target, free_run);

  const Result stopped = test::expect_cancelled(run);
  EXPECT_EQ(stopped.quality.q1, start_q1);
  EXPECT_EQ(stopped.elements, (std::vector<int>{0, 3, 7, 11}));

  Termination time;
  time.time_limit = 1e-9;
  EXPECT_EQ(solver.solve(problem, time).status, Status::time_limit);

  EXPECT_EQ(make_solver("polish", {{"init", "0,3,7,11"}, {"polish-evaluations", "25"}})
                ->solve(problem, Termination{})
                .evaluations,
            25);
  Termination stall;
  stall.max_stall = 3;
  EXPECT_THROW(find_solver("polish").require_honoured(stall), std::invalid_argument);
}

// ------------------------------------------------------------------------ the command line

TEST(PolishCli, SearchPolishPrintsBothResults2D) {
  const test::CliRun run = test::run_cli(
      {"search", test::dataset("square.xy"), "--points", "4", "--mu", "0", "--polish", "--quiet", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const json result = json::parse(run.out);
  EXPECT_EQ(result.at("solver"), "swap");
  EXPECT_EQ(result.at("q1"), 0.0);
  const json& polished = result.at("polished");
  EXPECT_EQ(polished.at("solver"), "polish");
  EXPECT_NEAR(polished.at("q1").get<double>(), 1.0 / std::sqrt(6.0), 1e-3);
  EXPECT_GT(polished.at("gain").get<double>(), 0.4);
  EXPECT_TRUE(polished.at("gain_relative").is_null());  // the start scores 0
  EXPECT_EQ(polished.at("contacts").size(), 4u);
  EXPECT_EQ(polished.at("settings").at("polish_algorithm"), "sbplx");
  EXPECT_FALSE(polished.at("settings").contains("init"));
  EXPECT_GT(polished.at("evaluations").get<long long>(), 0);

  const test::CliRun text =
      test::run_cli({"search", test::dataset("square.xy"), "--points", "4", "--mu", "0", "--polish", "--quiet"});
  EXPECT_TRUE(test::contains(text.out, "polished       polish (sbplx): signed Q1 0 -> Q1 0.408")) << text.out;
}

TEST(PolishCli, SearchPolishIn3DWritesThePolishedContacts) {
  const std::string out = test::temp_dir() + "/polished.csv";
  const test::CliRun run = test::run_cli({"search", test::dataset("octahedron.off"), "--points", "8", "--mu", "0",
                                          "--solver", "exhaustive", "--polish", "--polish-evaluations", "300",
                                          "--contacts-out", out, "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const json result = json::parse(run.out);
  EXPECT_EQ(result.at("q1"), 0.0);
  EXPECT_GT(result.at("polished").at("q1").get<double>(), 0.0);
  EXPECT_EQ(result.at("polished").at("settings").at("polish_evaluations"), 300);
  EXPECT_LE(result.at("polished").at("evaluations").get<long long>(), 300);
  const auto written = read_contacts(out, 3);
  ASSERT_EQ(written.size(), 8u);
  EXPECT_NEAR(written[0].point.x(), result["polished"]["contacts"][0]["point"][0].get<double>(), 1e-15);
}

TEST(PolishCli, BadPolishUsageIsOneLineAndExitTwo) {
  const std::string model = test::dataset("square.xy");
  const auto refused = [&](const std::vector<std::string>& more, const std::string& part) {
    std::vector<std::string> args = {"search", model, "--points", "3"};
    args.insert(args.end(), more.begin(), more.end());
    test::expect_usage_error(args, {part});
  };
  refused({"--polish", "--polish-step", "0"}, "--polish-step: '0'");
  refused({"--polish", "--solver", "polish"}, "--polish: --solver polish");
  refused({"--polish-step", "0.5"}, "--polish-step does not apply to --solver swap");
  refused({"--solver", "polish", "--max-visited", "5"}, "--max-visited does not apply to --solver polish");
  refused({"--solver", "polish", "--init", "0,1"}, "--init: 2 element ids given for 3 points");
}
