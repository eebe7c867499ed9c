// Issue 17: a limit is one entry of the limit table (holdfast/termination.h), and every front end
// takes it from there. A fake one (fake_limit.h: --max-fake, evaluations per walk) is installed
// for each test of FakeLimit: the command line's flags, help and stop, the sweep's flags, config
// keys, experiment.json and run log, the library request the Python module and the server
// build, and the listings (`solvers --json`, the server's /api/solvers) all take it, with no
// other code. Without it the same flag is refused, so what takes it is the table.
#include "fake_limit.h"
#include "sweep_from_flags.h"
#include "test_support.h"

#include <api/requests.h>
#include <api/search.h>
#include <harness/config_file.h>
#include <harness/limits.h>
#include <harness/run_columns.h>
#include <harness/run_plan.h>
#include <harness/run_row.h>
#include <harness/runner.h>
#include <harness/sweep_spec.h>
#include <holdfast/result_json.h>
#include <registry.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace holdfast;
using namespace holdfast::harness;
using namespace holdfast::test;

class FakeLimit : public ::testing::Test {
 protected:
  const ScopedLimitTable fake_{limits_with_fake_limit()};
};

// A model where no walk runs out of candidates within a few evaluations.
std::string pawn() { return dataset("pawn-312.off"); }

bool honours(const std::string& solver, Limit limit) {
  const std::vector<Limit> honoured = find_solver(solver).honoured_limits();
  return std::find(honoured.begin(), honoured.end(), limit) != honoured.end();
}

SweepSpec pawn_sweep(const ParamMap& limits, const std::string& solver = "swap:starts=closest") {
  SweepFlags flags;
  flags.models = {pawn()};
  flags.points = "4";
  flags.solvers = {solver};
  flags.limits = limits;
  return sweep_from_flags(flags);
}

TEST(FakeLimitAbsent, IsRefusedWithoutItsEntry) {
  expect_usage_error({"search", pawn(), "--points", "4", "--max-fake", "5"}, {"--max-fake"});
  EXPECT_FALSE(contains(run_cli({"search", "--help"}).out, "--max-fake"));
  EXPECT_FALSE(limit_names().find(kFakeLimit.name()).has_value());
  EXPECT_FALSE(honours("swap", kFakeLimit));
  EXPECT_THROW(limit_table().entry(kFakeLimit), std::invalid_argument);
}

TEST_F(FakeLimit, IsAFlagWithItsHelpOfSearchAndSweep) {
  for (const char* command : {"search", "sweep"}) {
    const CliRun help = run_cli({command, "--help"});
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_TRUE(contains(help.out, "--max-fake none|N")) << command << "\n" << help.out;
    EXPECT_TRUE(contains(unwrapped(help.out), "stop each walk after N evaluations")) << command;
  }
  // Only swap's walks stop through should_stop: the help says who honours it.
  EXPECT_TRUE(contains(unwrapped(run_cli({"search", "--help"}).out),
                       "stop each walk after N evaluations (honoured by swap) [default: none]"));
}

TEST_F(FakeLimit, StopsEachWalkOfASearchWithItsStatusAndMessage) {
  const CliRun one = run_cli({"search", pawn(), "--points", "4", "--starts", "closest", "--max-fake", "5", "--json"});
  ASSERT_EQ(one.status, 0) << one.err;
  const nlohmann::json walk = nlohmann::json::parse(one.out);
  EXPECT_EQ(walk["status"], "evaluation-limit");
  EXPECT_EQ(walk["evaluations"], 5);
  EXPECT_EQ(walk["message"], "--max-fake 5 reached");
  EXPECT_EQ(walk["limits"]["max_fake"], 5);
  // Per walk: three starts evaluate 5 each, where --max-evaluations 5 shares 5 among them.
  const CliRun three = run_cli({"search", pawn(), "--points", "4", "--threads", "1", "--max-fake", "5", "--json"});
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(nlohmann::json::parse(three.out)["evaluations"], 15);
  const CliRun budget = run_cli({"search", pawn(), "--points", "4", "--threads", "1", "--max-evaluations", "5", "--json"});
  ASSERT_EQ(budget.status, 0) << budget.err;
  EXPECT_EQ(nlohmann::json::parse(budget.out)["evaluations"], 5);
  // Checked as the table says, and refused by a solver that does not honour it.
  expect_usage_error({"search", pawn(), "--points", "4", "--max-fake", "0"}, {"--max-fake", "0"});
  expect_usage_error({"search", pawn(), "--points", "4", "--max-fake", "five"}, {"--max-fake", "five"});
  expect_usage_error({"search", pawn(), "--points", "4", "--solver", "exhaustive", "--max-fake", "5"},
                     {"--max-fake does not apply to --solver exhaustive (it honours --time-limit and --max-evaluations)"});
}

TEST_F(FakeLimit, TheStopRuleValidationAndTextComeFromTheTable) {
  Termination limits = Termination::declaration().parse({{kFakeLimit.name(), "5"}}, "the limits");
  EXPECT_EQ(limits.given_limits(), std::vector<Limit>{kFakeLimit});
  SearchState state;
  state.evaluations = 4;
  EXPECT_FALSE(limits.should_stop(state).has_value());
  state.evaluations = 5;
  EXPECT_EQ(limits.should_stop(state), Status::evaluation_limit);
  EXPECT_FALSE(limits.budget_exhausted(5, 0.0).has_value());  // a walk's limit, not the solve's
  EXPECT_EQ(status_message(Status::evaluation_limit, limits), "--max-fake 5 reached");
  Termination zero;
  limit_table().entry(kFakeLimit).set(zero, SettingData(std::int64_t{0}));
  try {
    zero.validate();
    ADD_FAILURE() << "--max-fake 0 taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "--max-fake (evaluations per walk) must be >= 1, got 0");
  }
}

TEST_F(FakeLimit, TheRequestOfThePythonModuleAndTheServerTakesIt) {
  // max_fake=5 in Python and "max_fake": 5 in a server's body are this request.
  const api::SearchRequest request =
      api::parse_search_request({{kFakeLimit.name(), "5"}, {"points", "4"}, {"starts", "closest"}});
  EXPECT_EQ(request.limits.given_limits(), std::vector<Limit>{kFakeLimit});
  const api::SearchRun run = api::run_search(api::load_model_source(pawn()), request);
  EXPECT_EQ(run.result.status, Status::evaluation_limit);
  EXPECT_EQ(run.result.evaluations, 5);
  try {
    api::parse_search_request({{kFakeLimit.name(), "0"}, {"points", "4"}});
    ADD_FAILURE() << "--max-fake 0 taken";
  } catch (const std::exception& error) {
    EXPECT_TRUE(contains(error.what(), "--max-fake")) << error.what();
  }
  EXPECT_THROW(api::parse_search_request({{kFakeLimit.name(), "5"}, {"points", "4"}, {"solver", "exhaustive"}}),
               std::invalid_argument);
}

TEST_F(FakeLimit, IsListedWhereTheSolversAndTheLimitsAre) {
  // `solvers --json`, the server's /api/solvers and the Python module's docstrings are this listing.
  const nlohmann::json listing = api::solvers();
  int found = 0;
  for (const auto& setting : listing["limit_settings"]) {
    if (setting["name"] != kFakeLimit.name()) continue;
    ++found;
    EXPECT_EQ(setting["kind"], "integer");
    EXPECT_EQ(setting["default"], "none");
    EXPECT_EQ(setting["minimum"], 1);
  }
  EXPECT_EQ(found, 1);
  for (const auto& solver : listing["solvers"]) {
    const auto& limits = solver["limits"];
    const bool listed = std::find(limits.begin(), limits.end(), kFakeLimit.name()) != limits.end();
    EXPECT_EQ(listed, solver["id"] == "swap") << solver["id"];
  }
  const CliRun solvers = run_cli({"solvers", "--json"});
  ASSERT_EQ(solvers.status, 0) << solvers.err;
  EXPECT_TRUE(contains(solvers.out, "\"max-fake\"")) << solvers.out;
  EXPECT_TRUE(contains(unwrapped(run_cli({"solvers"}).out), "--max-fake"));
}

TEST_F(FakeLimit, ReachesTheSweepItsConfigExperimentJsonAndTheRunLog) {
  const SweepSpec plain = pawn_sweep({});
  // By flag.
  const SweepSpec spec = pawn_sweep({{kFakeLimit.name(), "5"}});
  EXPECT_EQ(spec.limits.given_limits(), std::vector<Limit>{kFakeLimit});
  EXPECT_EQ(limits_text(spec.limits), "max-fake=5");
  EXPECT_NE(fingerprint(spec), fingerprint(plain));
  // By config key, at the top and for one solver.
  const std::string dir = temp_dir();
  write_text(dir + "/limits.toml", "points = [4]\n[limits]\nmax-fake = 5\n[[model]]\npath = \"" + pawn() +
                                       "\"\n[[solver]]\nid = \"swap\"\nlimits = { max-fake = 7 }\n");
  const SweepSpec config = read_sweep_config(dir + "/limits.toml", solver_registry());
  EXPECT_EQ(limits_text(config.limits), "max-fake=5");
  EXPECT_EQ(limits_text(config.solvers.at(0).limits), "max-fake=7");
  // Refused, naming it, by value and by a solver that does not honour it.
  for (const auto& [limits, solver] : std::vector<std::pair<ParamMap, std::string>>{
           {{{kFakeLimit.name(), "0"}}, "swap"}, {{{kFakeLimit.name(), "5"}}, "exhaustive"}}) {
    try {
      pawn_sweep(limits, solver);
      ADD_FAILURE() << "--max-fake taken by the sweep for " << solver;
    } catch (const std::exception& error) {
      EXPECT_TRUE(contains(error.what(), "--max-fake")) << error.what();
    }
  }
  // experiment.json both ways.
  const SweepSpec back = sweep_from_json(sweep_json(spec));
  EXPECT_EQ(limits_text(back.limits), "max-fake=5");
  EXPECT_EQ(fingerprint(back), fingerprint(spec));
  EXPECT_EQ(sweep_json(spec)["limits"]["max_fake"], 5);
  // The run, its id, its stop, and its row through runs.csv and runs.jsonl.
  const Plan plan = plan_runs(spec, solver_registry());
  ASSERT_EQ(plan.runs.size(), 1u);
  const RunSpec& run = plan.runs.front();
  EXPECT_EQ(limits_text(run.limits), "max-fake=5");
  EXPECT_NE(run.run_id, plan_runs(plain, solver_registry()).runs.front().run_id);
  const RunOutput output = execute_run(run, plan.model_of(run), find_solver("swap"), nullptr, nullptr, nullptr);
  ASSERT_NE(output.row.status, "error") << output.row.error;
  EXPECT_EQ(output.row.status, "evaluation-limit");
  EXPECT_EQ(output.row.evaluations, 5);
  EXPECT_EQ(limits_text(row_from_csv(run_columns({output.row}), csv_fields(output.row)).limits), "max-fake=5");
  EXPECT_EQ(row_json(output.row)["limits"]["max_fake"], 5);
  EXPECT_EQ(limits_text(row_from_json(row_json(output.row)).limits), "max-fake=5");
  EXPECT_EQ(limits_text(run_from_row(row_from_json(row_json(output.row)), ".").limits), "max-fake=5");
}

}  // namespace
