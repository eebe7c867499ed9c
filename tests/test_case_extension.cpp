// Issue 17: a case setting is one declaration, and every front end takes it from there. A fake
// one (fake_case_setting.h) is installed for each test of FakeCaseSetting: the command line's
// flags and help, the sweep's flags, config keys, experiment.json and run log, the library
// request the Python module and the server build, and the listings (`solvers --json`, the
// server's /api/solvers, the Python docstrings) all take it, with no other code. Without it the
// same flag is refused, so what takes it is the declaration. (The server itself:
// tests/serve/test_serve_api.cpp, FakeCaseSettingReachesTheServer.)
#include "fake_case_setting.h"
#include "sweep_from_flags.h"
#include "test_support.h"

#include <api/requests.h>
#include <harness/config_file.h>
#include <harness/run_columns.h>
#include <harness/run_plan.h>
#include <harness/run_row.h>
#include <harness/runner.h>
#include <harness/sweep_case.h>
#include <harness/sweep_spec.h>
#include <registry.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace {

using namespace holdfast;
using namespace holdfast::harness;
using namespace holdfast::test;

class FakeCaseSetting : public ::testing::Test {
 protected:
  const ScopedCaseDeclarations fake_{contact_with_fake_setting(), CaseSettings::production_search_declaration()};
};

std::string value_in(const CaseSettings& settings, const std::string& name) {
  for (const auto& value : settings.values(/*search=*/true)) {
    if (value.name == name) return value.text();
  }
  return "(not in effect)";
}

SweepSpec square_sweep(const ParamMap& case_settings) {
  SweepFlags flags;
  flags.models = {dataset("square.xy")};
  flags.points = "3";
  flags.case_settings = case_settings;
  return sweep_from_flags(flags);
}

TEST(FakeCaseSettingAbsent, IsRefusedWithoutItsDeclaration) {
  expect_usage_error({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--fake-grip", "7"}, {"--fake-grip"});
  EXPECT_FALSE(contains(run_cli({"evaluate", "--help"}).out, "--fake-grip"));
  EXPECT_FALSE(is_case_setting(kFakeSetting));
}

TEST_F(FakeCaseSetting, IsAFlagWithItsHelpOfEveryCommandThatTakesTheCase) {
  for (const char* command : {"evaluate", "search", "sweep", "recommend"}) {
    const CliRun help = run_cli({command, "--help"});
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_TRUE(contains(help.out, "--fake-grip N")) << command << "\n" << help.out;
    EXPECT_TRUE(contains(unwrapped(help.out), "how hard fake fingers grip")) << command;
  }
}

TEST_F(FakeCaseSetting, TheCommandLineParsesAndChecksIt) {
  const std::string square = dataset("square.xy");
  const CliRun evaluated = run_cli({"evaluate", square, "--elements", "0,1,2,3", "--fake-grip", "7"});
  EXPECT_EQ(evaluated.status, 0) << evaluated.err;
  const CliRun searched = run_cli({"search", square, "--points", "3", "--fake-grip", "9", "--json"});
  EXPECT_EQ(searched.status, 0) << searched.err;
  expect_usage_error({"evaluate", square, "--elements", "0,1,2,3", "--fake-grip", "0"}, {"--fake-grip", "0"});
  expect_usage_error({"search", square, "--points", "3", "--fake-grip", "ten"}, {"--fake-grip", "ten"});
}

TEST_F(FakeCaseSetting, TheRequestOfThePythonModuleAndTheServerTakesIt) {
  // fake_grip=7 in Python and "fake_grip": 7 in a server's body are this request (request_of,
  // to_request), parsed by the same declarations.
  const api::ModelSource source = api::load_model_source(dataset("square.xy"));
  EXPECT_TRUE(api::evaluate(source, {0, 1, 2, 3}, {{kFakeSetting, "7"}})["force_closure"].get<bool>());
  try {
    api::evaluate(source, {0, 1, 2, 3}, {{kFakeSetting, "10"}});
    ADD_FAILURE() << "--fake-grip 10 taken";
  } catch (const std::exception& error) {
    EXPECT_TRUE(contains(error.what(), "--fake-grip")) << error.what();
  }
  ParamMap given = {{kFakeSetting, "7"}, {"points", "3"}};
  const CaseSettings taken = CaseSettings::take(given, /*search=*/true);
  EXPECT_TRUE(given.empty());
  EXPECT_EQ(value_in(taken, kFakeSetting), "7");
  EXPECT_EQ(value_in(CaseSettings{}, kFakeSetting), "4");  // its default, in effect when not given
}

TEST_F(FakeCaseSetting, IsListedWhereTheSolversAndTheCaseAre) {
  // `solvers --json`, the server's /api/solvers and the Python module's docstrings are this listing.
  const nlohmann::json listing = api::solvers();
  int found = 0;
  for (const auto& setting : listing["case_settings"]) {
    if (setting["name"] != kFakeSetting) continue;
    ++found;
    EXPECT_EQ(setting["kind"], "integer");
    EXPECT_EQ(setting["default"], 4);
    EXPECT_EQ(setting["minimum"], 1);
    EXPECT_EQ(setting["maximum"], 9);
  }
  EXPECT_EQ(found, 1);
  const CliRun solvers = run_cli({"solvers", "--json"});
  ASSERT_EQ(solvers.status, 0) << solvers.err;
  EXPECT_TRUE(contains(solvers.out, "\"fake-grip\"")) << solvers.out;
}

TEST_F(FakeCaseSetting, ReachesTheSweepItsConfigExperimentJsonAndTheRunLog) {
  EXPECT_TRUE(is_case_setting(kFakeSetting));
  const SweepSpec plain = square_sweep({});
  // By flag.
  const SweepSpec spec = square_sweep({{kFakeSetting, "7"}});
  EXPECT_EQ(value_in(spec.case_settings, kFakeSetting), "7");
  EXPECT_NE(fingerprint(spec), fingerprint(plain));
  // By config key.
  const std::string dir = temp_dir();
  write_text(dir + "/case.toml", "points = [3]\nfake-grip = \"7\"\n[[model]]\npath = \"" + dataset("square.xy") +
                                     "\"\n[[solver]]\nid = \"swap\"\n");
  EXPECT_EQ(value_in(read_sweep_config(dir + "/case.toml", solver_registry()).case_settings, kFakeSetting), "7");
  // A bad value names the flag.
  try {
    square_sweep({{kFakeSetting, "0"}});
    ADD_FAILURE() << "--fake-grip 0 taken by the sweep";
  } catch (const std::exception& error) {
    EXPECT_TRUE(contains(error.what(), "--fake-grip")) << error.what();
  }
  // experiment.json both ways.
  const SweepSpec back = sweep_from_json(sweep_json(spec));
  EXPECT_EQ(value_in(back.case_settings, kFakeSetting), "7");
  EXPECT_EQ(fingerprint(back), fingerprint(spec));
  // The run, its id, and its row through runs.csv and runs.jsonl.
  const Plan plan = plan_runs(spec, solver_registry());
  ASSERT_EQ(plan.runs.size(), 1u);
  const RunSpec& run = plan.runs.front();
  EXPECT_EQ(value_in(run.case_settings, kFakeSetting), "7");
  EXPECT_NE(run.run_id, plan_runs(plain, solver_registry()).runs.front().run_id);
  const RunOutput output = execute_run(run, plan.model_of(run), find_solver("swap"), nullptr, nullptr, nullptr);
  ASSERT_NE(output.row.status, "error") << output.row.error;
  EXPECT_EQ(value_in(output.row.case_settings(), kFakeSetting), "7");
  EXPECT_EQ(value_in(row_from_csv(run_columns({output.row}), csv_fields(output.row)).case_settings(), kFakeSetting), "7");
  EXPECT_EQ(value_in(row_from_json(row_json(output.row)).case_settings(), kFakeSetting), "7");
  EXPECT_EQ(value_in(run_from_row(row_from_json(row_json(output.row)), ".").case_settings, kFakeSetting), "7");
}

// Declared an axis (.axis()), the fake setting is one of a sweep with no other code: a list of
// values by flag or config runs each, under ids of their own, and experiment.json lists them.
// Not declared one, a list is no value of it.
TEST(FakeCaseAxis, ASettingDeclaredAnAxisIsSweptWithNoOtherCode) {
  const ScopedCaseDeclarations fake(contact_with_fake_axis(), CaseSettings::production_search_declaration());
  const SweepSpec spec = square_sweep({{kFakeSetting, "3,7"}});
  const Plan plan = plan_runs(spec, solver_registry());
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(value_in(plan.runs[0].case_settings, kFakeSetting), "3");
  EXPECT_EQ(value_in(plan.runs[1].case_settings, kFakeSetting), "7");
  EXPECT_NE(plan.runs[0].run_id, plan.runs[1].run_id);
  EXPECT_EQ(plan.runs[1].run_id, plan_runs(square_sweep({{kFakeSetting, "7"}}), solver_registry()).runs.front().run_id);
  EXPECT_EQ(sweep_json(spec).at("fake_grip"), nlohmann::json::parse("[3, 7]"));
  EXPECT_EQ(fingerprint(sweep_from_json(sweep_json(spec))), fingerprint(spec));
  const std::string dir = temp_dir();
  write_text(dir + "/axis.toml", "points = [3]\nfake-grip = [3, 7]\n[[model]]\npath = \"" + dataset("square.xy") +
                                     "\"\n[[solver]]\nid = \"swap\"\n");
  const SweepSpec configured = read_sweep_config(dir + "/axis.toml", solver_registry());
  ASSERT_EQ(configured.case_axes.size(), 1u);
  EXPECT_EQ(configured.case_axes.front().values, (std::vector<std::string>{"3", "7"}));
}

TEST_F(FakeCaseSetting, NotDeclaredAnAxisItTakesOneValue) {
  EXPECT_THROW(square_sweep({{kFakeSetting, "3,7"}}), std::exception);
}

}  // namespace
