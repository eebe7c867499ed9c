// The front ends' library (src/api/): every command's JSON equals what the command line's
// --json prints for the same settings, requests are parsed by the declarations (one message for
// a bad setting whichever front end sends it), and batches equal one evaluation at a time.
#include "test_support.h"

#include <api/requests.h>
#include <api/search.h>
#include <holdfast/case_settings.h>
#include <holdfast/model_io.h>
#include <holdfast/termination.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace holdfast {
namespace {

using test::dataset;
using test::run_cli;

// Every bundled model, 2D and 3D.
std::vector<std::string> bundled_models() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(HOLDFAST_DATASETS_DIR)) {
    const std::string extension = entry.path().extension().string();
    if (extension == ".xy" || extension == ".off") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

nlohmann::json cli_json(const std::vector<std::string>& args) {
  const test::CliRun run = run_cli(args);
  EXPECT_EQ(run.status, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

// Timings differ from run to run: every "seconds", wherever it is, is set to 0.
void drop_timings(nlohmann::json& json) {
  if (json.is_object()) {
    for (auto& [key, value] : json.items()) {
      if (key == "seconds") {
        value = 0;
      } else {
        drop_timings(value);
      }
    }
  } else if (json.is_array()) {
    for (auto& value : json) drop_timings(value);
  }
}

std::vector<int> spread_elements(const Model& model, int count) {
  std::vector<int> ids;
  count = std::min(count, model.element_count());
  for (int i = 0; i < count; ++i) ids.push_back(i * model.element_count() / count);
  return ids;
}

std::string joined(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ",") + std::to_string(id);
  return text;
}

TEST(Api, EvaluateEqualsTheCommandLineOnEveryBundledModel) {
  for (const auto& path : bundled_models()) {
    const api::ModelSource source = api::load_model_source(path);
    const std::vector<int> ids = spread_elements(*source.model, source.model->dimension() == 2 ? 4 : 7);
    const nlohmann::json ours = api::evaluate(source, ids, {{"mu", "0.3"}, {"lambda", "2"}});
    const nlohmann::json cli = cli_json({"evaluate", path, "--elements", joined(ids), "--mu", "0.3", "--lambda", "2", "--json"});
    EXPECT_EQ(ours, cli) << path;
  }
}

TEST(Api, CheckEqualsTheCommandLine) {
  const std::string square = dataset("square.xy");
  nlohmann::json ours = api::check(api::load_model_source(square), {0, 1, 2, 3}, {{"mu", "0.5"}});
  nlohmann::json cli = cli_json({"check", square, "--elements", "0,1,2,3", "--mu", "0.5", "--json"});
  drop_timings(ours);
  drop_timings(cli);
  EXPECT_EQ(ours, cli);
  EXPECT_TRUE(ours["agrees"].get<bool>());
}

TEST(Api, SearchEqualsTheCommandLineForEverySolver) {
  const std::string pawn = dataset("pawn-312.off");
  const std::vector<std::vector<std::string>> cases = {
      {"swap", "--max-visited", "60"},
      {"exhaustive", "--candidates", "0,40,80,120,160,200,240,280"},
      {"anneal", "--max-evaluations", "300", "--seed", "5"},
      {"polish", "--max-evaluations", "200"},
  };
  for (const auto& solver_case : cases) {
    std::vector<std::string> args = {"search", pawn, "--points", "6", "--mu", "0.2", "--solver", solver_case[0],
                                      solver_case[1], solver_case[2], "--json", "--quiet"};
    api::Request request = {{"points", "6"}, {"mu", "0.2"}, {"solver", solver_case[0]},
                            {solver_case[1].substr(2), solver_case[2]}};
    if (solver_case.size() > 3) {
      args.insert(args.end(), solver_case.begin() + 3, solver_case.end());
      request[solver_case[3].substr(2)] = solver_case[4];
    }
    nlohmann::json ours = api::search(api::load_model_source(pawn), request);
    nlohmann::json cli = cli_json(args);
    drop_timings(ours);
    drop_timings(cli);
    EXPECT_EQ(ours, cli) << solver_case[0];
  }
}

TEST(Api, SolversListsTheCaseAndLimitDeclarationsBesideTheSolvers) {
  const nlohmann::json listed = api::solvers();
  EXPECT_EQ(listed, cli_json({"solvers", "--json"}));
  std::vector<std::string> case_names, limit_names_listed;
  for (const auto& setting : listed["case_settings"]) case_names.push_back(setting["name"]);
  for (const auto& setting : listed["limit_settings"]) limit_names_listed.push_back(setting["name"]);
  EXPECT_EQ(case_names, (std::vector<std::string>{"mu", "cone-edges", "cone-norm", "lambda", "torque-origin", "kernel",
                                                  "force-norm", "quality", "task", "gravity", "allow-open", "flip-normals", "points", "measure", "rank-nonclosure",
                                                  "candidates", "region", "exclude-region"}));
  for (const Limit limit : {Limit::target, Limit::max_visits, Limit::max_stall, Limit::max_evaluations, Limit::time_limit}) {
    EXPECT_NE(std::find(limit_names_listed.begin(), limit_names_listed.end(), limit_names().to_string(limit)),
              limit_names_listed.end());
  }
  // The defaults listed are those of the typed values.
  EXPECT_EQ(listed["case_settings"][0]["default"].get<double>(), ContactSettings{}.mu);
  EXPECT_EQ(listed["case_settings"][3]["default"].get<std::string>(), "auto");
}

// One message for one mistake, whichever front end made it.
TEST(Api, BadRequestsAreRefusedWithTheCommandLinesMessage) {
  const std::string square = dataset("square.xy");
  const api::ModelSource source = api::load_model_source(square);
  const auto message = [](const std::function<void()>& call) {
    try {
      call();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const auto cli_line = [](const std::vector<std::string>& args) {
    const test::CliRun run = run_cli(args);
    EXPECT_EQ(run.status, 2);
    const std::string prefix = "holdfast: ";
    std::string line = run.err.substr(0, run.err.find('\n'));
    if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
    const auto see = line.find(" (see 'holdfast");
    return see == std::string::npos ? line : line.substr(0, see);
  };
  EXPECT_EQ(message([&] { api::evaluate(source, {0, 1}, {{"mu", "-1"}}); }),
            cli_line({"evaluate", square, "--elements", "0,1", "--mu", "-1"}));
  EXPECT_EQ(message([&] { api::evaluate(source, {0, 1}, {{"cone-edges", "5"}}); }),
            cli_line({"evaluate", square, "--elements", "0,1", "--cone-edges", "5"}));
  EXPECT_EQ(message([&] { api::evaluate(source, {0, 7}, {}); }), cli_line({"evaluate", square, "--elements", "0,7"}));
  EXPECT_EQ(message([&] { api::search(source, {{"points", "2"}, {"max-visited", "0"}}); }),
            cli_line({"search", square, "--points", "2", "--max-visited", "0"}));
  EXPECT_EQ(message([&] { api::search(source, {{"points", "2"}, {"solver", "exhaustive"}, {"max-stall", "3"}}); }),
            cli_line({"search", square, "--points", "2", "--solver", "exhaustive", "--max-stall", "3"}));
  EXPECT_EQ(message([&] { api::search(source, {{"points", "2"}, {"solver", "nope"}}); }),
            cli_line({"search", square, "--points", "2", "--solver", "nope"}));
  EXPECT_NE(message([&] { api::search(source, {{"points", "2"}, {"no-such-setting", "1"}}); }).find("--no-such-setting"),
            std::string::npos);
  EXPECT_NE(message([&] { api::evaluate(source, {0, 1}, {{"points", "2"}}); }).find("--points does not apply to evaluate"),
            std::string::npos);
}

TEST(Api, ModelsFromArraysEqualTheFilesTheyCameFrom) {
  for (const auto& path : bundled_models()) {
    const Model file = load_model(path);
    const Model built = file.dimension() == 2
                            ? Model::polygon([&] {
                                std::vector<Eigen::Vector2d> points;
                                for (const auto& v : file.vertices()) points.emplace_back(v.x(), v.y());
                                return points;
                              }())
                            : Model::mesh(file.vertices(), file.triangles());
    const api::ModelSource source = api::model_source(built, path);
    const std::vector<int> ids = spread_elements(file, file.dimension() == 2 ? 4 : 7);
    EXPECT_EQ(api::evaluate(source, ids, {}), api::evaluate(api::load_model_source(path), ids, {})) << path;
  }
}

TEST(Api, EvaluateManyEqualsOneAtATimeOnAnyNumberOfThreads) {
  const api::ModelSource source = api::load_model_source(dataset("pawn-312.off"));
  const api::EvaluationCase evaluation = api::evaluation_case(source, {{"mu", "0.2"}});
  Rng rng(7);
  std::vector<std::vector<int>> sets;
  for (int i = 0; i < 40; ++i) sets.push_back(test::random_subset(rng, source.model->element_count(), 6));
  const auto one = api::evaluate_many(evaluation, sets, QualityParts::ball_only, 1);
  const auto two = api::evaluate_many(evaluation, sets, QualityParts::ball_only, 2);
  ASSERT_EQ(one.size(), sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(one[i].q1, two[i].q1);
    EXPECT_EQ(one[i].signed_q1, two[i].signed_q1);
    std::vector<int> sorted = sets[i];
    std::sort(sorted.begin(), sorted.end());
    const nlohmann::json single = api::evaluate(source, sets[i], {{"mu", "0.2"}});
    EXPECT_EQ(one[i].q1, single["q1"].get<double>()) << i;
    EXPECT_EQ(one[i].force_closure, single["force_closure"].get<bool>()) << i;
  }
  EXPECT_THROW(api::evaluate_many(evaluation, {{0, 99999}}, QualityParts::ball_only), std::invalid_argument);
  // Ids from a library caller may be negative, which no text parser gives: refused, never indexed.
  EXPECT_THROW(api::evaluate_many(evaluation, {{0, -1}}, QualityParts::ball_only), std::invalid_argument);
  EXPECT_THROW(api::evaluate(source, {-3, 1, 2}, {}), std::invalid_argument);
}

TEST(Api, SearchReportsTypedProgressAndStopsWhenCancelled) {
  const api::ModelSource source = api::load_model_source(dataset("pawn-1248.off"));
  std::atomic<bool> cancel{false};
  std::vector<Progress> events;
  api::RunCallbacks callbacks;
  callbacks.cancel = &cancel;
  callbacks.progress = [&](const Progress& progress) {
    events.push_back(progress);
    if (progress.evaluations > 50) cancel = true;
  };
  const api::SearchRun run =
      api::run_search(source, api::parse_search_request({{"points", "7"}, {"solver", "anneal"}}), callbacks);
  EXPECT_TRUE(run.cancelled);
  EXPECT_EQ(run.result.status, Status::cancelled);
  EXPECT_EQ(run.result.elements.size(), 7u);  // the best so far is kept
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().solver, "anneal");
  EXPECT_EQ(events.front().total, 100.0);
  EXPECT_LE(events.back().done, events.back().total);
  EXPECT_FALSE(progress_line(events.back()).empty());
}

TEST(CaseSettings, TakesItsOwnSettingsAndLeavesTheRest) {
  ParamMap given = {{"mu", "0.5"}, {"lambda", "auto"}, {"torque-origin", "1,2"}, {"points", "4"},
                    {"candidates", "3,1,2"}, {"seed", "3"}, {"max-visited", "10"}};
  const CaseSettings settings = CaseSettings::take(given, /*search=*/true);
  EXPECT_EQ(settings.mu, 0.5);
  EXPECT_FALSE(settings.lambda);
  EXPECT_EQ(*settings.torque_origin, (std::vector<double>{1, 2}));
  EXPECT_EQ(settings.points, 4);
  EXPECT_EQ(*settings.candidates, (std::vector<int>{3, 1, 2}));  // the order given: manual sampling's
  EXPECT_EQ(given, (ParamMap{{"seed", "3"}, {"max-visited", "10"}}));
  // What it prints parses back to the same case.
  ParamMap printed;
  for (const auto& value : settings.values(/*search=*/true)) printed[value.name] = value.text();
  const CaseSettings again = CaseSettings::take(printed, /*search=*/true);
  EXPECT_EQ(again.values(true), settings.values(true));
  EXPECT_TRUE(printed.empty());
}

TEST(Termination, TheLimitDeclarationParsesEveryLimitAndItsAbsence) {
  const Termination parsed = Termination::declaration().parse(
      {{"max-visited", "5"}, {"max-stall", "none"}, {"time-limit", "2.5"}, {"target", "0.1"}}, "the limits");
  EXPECT_EQ(parsed.max_visits, 5);
  EXPECT_FALSE(parsed.max_stall);
  EXPECT_EQ(parsed.time_limit, 2.5);
  EXPECT_EQ(parsed.target_quality, 0.1);
  EXPECT_EQ(parsed.given_limits(), (std::vector<Limit>{Limit::target, Limit::max_visits, Limit::time_limit}));
  EXPECT_THROW(Termination::declaration().parse({{"max-evaluations", "0x10"}}, "the limits"), std::invalid_argument);
  EXPECT_THROW(Termination::declaration().parse({{"time-limit", "0x1p3"}}, "the limits"), std::invalid_argument);
}

}  // namespace
}  // namespace holdfast

namespace holdfast {
namespace {

// The line every front end may print: the time left only once a tenth of the work is done
// (before, "about 0 s left" said nothing), the best value in six digits.
TEST(Progress, TheLineSaysTheTimeLeftOnlyOnceItMeansSomething) {
  Progress progress;
  progress.solver = "swap";
  progress.done = 50;
  progress.total = 900;
  progress.unit = "visits";
  progress.evaluations = 20;
  progress.seconds = 0.2;
  progress.best = 0.09096008232;
  progress.best_force_closure = true;
  EXPECT_EQ(progress_line(progress), "swap: 50 of 900 visits, 20 evaluations, best Q1 0.0909601, 0 s");
  progress.done = 300;
  progress.seconds = 3.0;
  EXPECT_EQ(progress_line(progress), "swap: 300 of 900 visits, 20 evaluations, best Q1 0.0909601, 3 s, about 6 s left");
  progress.total = 0;
  progress.best.reset();
  EXPECT_EQ(progress.fraction(), -1.0);
  EXPECT_EQ(progress_line(progress), "swap: 300 visits, 20 evaluations, best none yet, 3 s");
}

}  // namespace
}  // namespace holdfast
