// The case settings and the limits in a sweep come from their declarations (CaseSettings,
// Termination::declaration()): these tests walk every declared one, so a setting or a limit added
// later is checked here without a test of its own. Each gets a value other than its default and
// must be a flag of `sweep --help`, a config key, part of experiment.json's sweep, of each run's
// case and id, and of the run log's row, read back as it was given.
#include "test_support.h"
#include "sweep_from_flags.h"

#include <harness/config_file.h>
#include <harness/run_columns.h>
#include <harness/run_plan.h>
#include <harness/run_row.h>
#include <harness/runner.h>
#include <harness/sweep_case.h>
#include <harness/sweep_spec.h>

#include <holdfast/errors.h>
#include <holdfast/result_json.h>
#include <holdfast/settings.h>
#include <registry.h>

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace {

using namespace holdfast::harness;
using namespace holdfast::test;
using holdfast::ParamMap;
using holdfast::Setting;
using holdfast::SettingKind;

// A value of `setting` other than its default that a 2D model (the square) takes. A setting of
// a shape of its own has no value to derive: it needs a line in `examples`.
std::string other_value(const Setting& setting) {
  // The square's elements have their centres at (0.5,0), (1,0.5), (0.5,1), (0,0.5): the region
  // keeps all four, the excluded one takes the second away, leaving 3 for m = 3.
  static const std::map<std::string, std::string> examples = {{"lambda", "2"},
                                                              {"torque-origin", "0.25,-0.5"},
                                                              {"region", "box:-1,-1,2,2"},
                                                              {"exclude-region", "box:0.9,0.4,1.1,0.6"},
                                                              {"gravity", "0,-1"}};
  if (setting.name == "task") {  // a file: an upward push on the square
    static const std::string path = [] {
      const std::string file = temp_dir() + "/task.txt";
      write_text(file, "0 1 0\n");
      return file;
    }();
    return path;
  }
  if (const auto it = examples.find(setting.name); it != examples.end()) return it->second;
  const std::string default_text = setting.default_setting().text();
  switch (setting.kind) {
    case SettingKind::choice:
      for (const auto& choice : setting.choices) {
        if (choice != default_text) return choice;
      }
      break;
    case SettingKind::flag: return default_text == "true" ? "false" : "true";
    case SettingKind::integer:
    case SettingKind::number: {
      const std::string minimum = setting.minimum ? holdfast::to_text(*setting.minimum) : "0";
      return minimum != default_text ? minimum : holdfast::to_text(setting.default_value) + "1";
    }
    default: break;
  }
  ADD_FAILURE() << "case setting " << setting.name << ": give it an example value in other_value()";
  return default_text;
}

// --flip-normals is refused without --allow-open and on a closed model (the square): it is
// walked on an open surface of its own below.
bool applies_to_open_surfaces_only(const std::string& name) { return name == "flip-normals"; }

std::string value_in(const holdfast::CaseSettings& settings, const std::string& name) {
  for (const auto& value : settings.values(/*search=*/true)) {
    if (value.name == name) return value.text();
  }
  return "(not in effect)";
}

// `root`: the folder --model paths are relative to, which names the model and so the run ids
// (a model outside it is named by its absolute path).
SweepSpec square_sweep(const ParamMap& case_settings, const ParamMap& limits = {}, const std::string& root = ".") {
  SweepFlags flags;
  flags.models = {dataset("square.xy")};
  flags.points = "3";
  flags.case_settings = case_settings;
  flags.limits = limits;
  SweepSpec spec;
  apply_flags(spec, flags, root, holdfast::solver_registry());
  validate(spec, holdfast::solver_registry());
  return spec;
}

TEST(SweepCaseSettings, AreEveryCaseSettingButTheAxesAndTheCandidates) {
  std::vector<std::string> names, expected;
  for (const auto& setting : sweep_case_settings()) names.push_back(setting.name);
  for (const auto& setting : holdfast::CaseSettings::settings()) {
    if (setting.name != "points" && setting.name != "mu" && setting.name != "cone-edges" && setting.name != "candidates") {
      expected.push_back(setting.name);
    }
  }
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(names.empty());
}

TEST(SweepCaseSettings, EachIsAFlagOfSweepAndRecommendHelp) {
  const auto sweep = run_cli({"sweep", "--help"});
  const auto recommend = run_cli({"recommend", "--help"});
  for (const auto& setting : sweep_case_settings()) {
    EXPECT_TRUE(contains(sweep.out, setting.usage())) << setting.name << "\n" << sweep.out;
    EXPECT_TRUE(contains(recommend.out, setting.usage())) << setting.name;
  }
  for (const auto& setting : holdfast::Termination::declaration().settings()) {
    EXPECT_TRUE(contains(sweep.out, setting.usage())) << setting.name;
  }
}

TEST(SweepCaseSettings, EachGivenByFlagOrConfigReachesTheRunItsIdAndItsRow) {
  const SweepSpec plain = square_sweep({});
  const Plan plain_plan = plan_runs(plain, holdfast::solver_registry());
  ASSERT_EQ(plain_plan.runs.size(), 1u);
  const std::string dir = temp_dir();
  for (const auto& setting : sweep_case_settings()) {
    if (applies_to_open_surfaces_only(setting.name)) continue;  // FlipNormalsReachesARunOnAnOpenSurface
    SCOPED_TRACE(setting.name);
    const std::string value = other_value(setting);
    ASSERT_NE(value, setting.default_setting().text());
    // By flag.
    const SweepSpec spec = square_sweep({{setting.name, value}});
    EXPECT_EQ(value_in(spec.case_settings, setting.name), value);
    // By config, under the same name, with the same value.
    write_text(dir + "/case.toml", "points = [3]\n" + setting.name + " = \"" + value + "\"\n[[model]]\npath = \"" +
                                       dataset("square.xy") + "\"\n[[solver]]\nid = \"swap\"\n");
    const SweepSpec configured = read_sweep_config(dir + "/case.toml", holdfast::solver_registry());
    EXPECT_EQ(value_in(configured.case_settings, setting.name), value);
    // Through experiment.json and back, with the same fingerprint; and a fingerprint of its own.
    const SweepSpec back = sweep_from_json(sweep_json(spec));
    EXPECT_EQ(value_in(back.case_settings, setting.name), value);
    EXPECT_EQ(fingerprint(back), fingerprint(spec));
    EXPECT_NE(fingerprint(spec), fingerprint(plain));
    // In the run's case, under an id of its own.
    const Plan plan = plan_runs(spec, holdfast::solver_registry());
    ASSERT_EQ(plan.runs.size(), 1u);
    const RunSpec& run = plan.runs.front();
    EXPECT_EQ(value_in(run.case_settings, setting.name), value);
    EXPECT_NE(run.run_id, plain_plan.runs.front().run_id);
    // Run, and in its row, through runs.csv and runs.jsonl.
    const RunOutput output = execute_run(run, plan.model_of(run), holdfast::find_solver("swap"), nullptr, nullptr, nullptr);
    ASSERT_NE(output.row.status, "error") << output.row.error;
    EXPECT_EQ(value_in(output.row.case_settings(), setting.name), value);
    const RunRow from_csv = row_from_csv(run_columns({output.row}), csv_fields(output.row));
    const RunRow from_json = row_from_json(row_json(output.row));
    EXPECT_EQ(value_in(from_csv.case_settings(), setting.name), value);
    EXPECT_EQ(value_in(from_json.case_settings(), setting.name), value);
    std::string difference;
    EXPECT_TRUE(same_apart_from_timings(from_json, output.row, &difference)) << difference;  // runs.csv has no starts
    // And the regression check's run of that row is the same run.
    EXPECT_EQ(value_in(run_from_row(from_csv, ".").case_settings, setting.name), value);
  }
}

TEST(SweepCaseSettings, AtItsDefaultASettingChangesNoRunIdAndNoColumn) {
  ParamMap defaults;
  for (const auto& setting : sweep_case_settings()) {
    if (!applies_to_open_surfaces_only(setting.name)) defaults[setting.name] = setting.default_setting().text();
  }
  const SweepSpec spec = square_sweep(defaults);
  const Plan plan = plan_runs(spec, holdfast::solver_registry());
  const Plan plain = plan_runs(square_sweep({}), holdfast::solver_registry());
  EXPECT_EQ(plan.runs.front().run_id, plain.runs.front().run_id);
  RunRow row;
  row.set_case(plan.runs.front().case_settings);
  EXPECT_TRUE(row.other_case_settings.empty());
}

// --flip-normals false without --allow-open: at its default it counts as not given
// (SettingsDeclaration::parse), by flag and by config, and changes no run; true is refused.
TEST(SweepCaseSettings, FlipNormalsAtItsDefaultNeedsNoAllowOpen) {
  // The flags' paths are relative to the config's folder, as the config's are: the same model
  // name, and so the same run ids, from whatever folder the tests run.
  const std::string dir = temp_dir();
  const std::string plain_id = plan_runs(square_sweep({}, {}, dir), holdfast::solver_registry()).runs.front().run_id;
  const SweepSpec by_flag = square_sweep({{"flip-normals", "false"}}, {}, dir);
  EXPECT_EQ(plan_runs(by_flag, holdfast::solver_registry()).runs.front().run_id, plain_id);
  write_text(dir + "/case.toml", "points = [3]\nflip-normals = false\n[[model]]\npath = \"" + dataset("square.xy") +
                                     "\"\n[[solver]]\nid = \"swap\"\n");
  const SweepSpec by_config = read_sweep_config(dir + "/case.toml", holdfast::solver_registry());
  EXPECT_EQ(plan_runs(by_config, holdfast::solver_registry()).runs.front().run_id, plain_id);
  // And `holdfast sweep` runs that config.
  const CliRun swept = run_cli({"sweep", dir + "/case.toml", "--output", dir + "/out", "--quiet"});
  EXPECT_EQ(swept.status, 0) << swept.err;
  EXPECT_EQ(value_in(sweep_from_json(sweep_json(by_flag)).case_settings, "flip-normals"), "(not in effect)");
  try {
    square_sweep({{"flip-normals", "true"}});
    ADD_FAILURE() << "--flip-normals true taken without --allow-open";
  } catch (const std::exception& error) {
    EXPECT_TRUE(contains(error.what(), "--flip-normals does not apply to --allow-open false")) << error.what();
  }
}

// The unit box without its lid (triangles wound outward), swept with --allow-open and
// --flip-normals: both reach the run and its row; without --allow-open the run is an error row
// naming the option.
TEST(SweepCaseSettings, FlipNormalsReachesARunOnAnOpenSurface) {
  const std::string path = temp_dir() + "/lidless.off";
  write_text(path, "OFF\n8 10 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                   "3 0 2 1\n3 0 3 2\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n");
  auto sweep_of = [&](const ParamMap& case_settings) {
    SweepFlags flags;
    flags.models = {path};
    flags.points = "4";
    flags.case_settings = case_settings;
    return holdfast::test::sweep_from_flags(flags);
  };
  const SweepSpec spec = sweep_of({{"allow-open", "true"}, {"flip-normals", "true"}});
  const Plan plan = plan_runs(spec, holdfast::solver_registry());
  ASSERT_EQ(plan.runs.size(), 1u);
  const RunSpec& run = plan.runs.front();
  const RunOutput output = execute_run(run, plan.model_of(run), holdfast::find_solver("swap"), nullptr, nullptr, nullptr);
  ASSERT_NE(output.row.status, "error") << output.row.error;
  EXPECT_EQ(value_in(output.row.case_settings(), "flip-normals"), "true");
  EXPECT_EQ(value_in(output.row.case_settings(), "allow-open"), "true");
  EXPECT_EQ(value_in(row_from_json(row_json(output.row)).case_settings(), "flip-normals"), "true");
  // Without --allow-open the open model is refused, naming the option.
  const Plan unopened = plan_runs(sweep_of({}), holdfast::solver_registry());
  ASSERT_EQ(unopened.runs.size(), 1u);
  const RunOutput refused = execute_run(unopened.runs.front(), unopened.model_of(unopened.runs.front()),
                                        holdfast::find_solver("swap"), nullptr, nullptr, nullptr);
  EXPECT_EQ(refused.row.status, "error");
  EXPECT_TRUE(contains(refused.row.error, "--allow-open")) << refused.row.error;
}

TEST(SweepCaseSettings, ABadValueIsRefusedThroughItsFlagOrItsConfigLine) {
  const std::string dir = temp_dir();
  for (const auto& setting : sweep_case_settings()) {
    SCOPED_TRACE(setting.name);
    const auto by_flag = input_error([&] { square_sweep({{setting.name, "no-such-value"}}); });
    ASSERT_TRUE(by_flag.thrown);
    EXPECT_TRUE(contains(by_flag.message, "--" + setting.name)) << by_flag.message;
    write_text(dir + "/bad.toml", "points = [3]\n\n" + setting.name + " = \"no-such-value\"\n[[model]]\npath = \"" +
                                      dataset("square.xy") + "\"\n[[solver]]\nid = \"swap\"\n");
    const auto by_config = input_error([&] { read_sweep_config(dir + "/bad.toml", holdfast::solver_registry()); });
    ASSERT_TRUE(by_config.thrown);
    EXPECT_EQ(by_config.line, 3);
    EXPECT_TRUE(contains(by_config.message, setting.name)) << by_config.message;
  }
}

// Each setting its declaration marks an axis (Setting::axis: the force norm) takes a list, by
// flag and by config, and the sweep runs each value: the runs of the default keep the ids of a
// sweep without the list, the others those of a sweep of that value alone; experiment.json lists
// the axis and reads back to the same sweep. A value listed twice is refused, naming the flag or
// the config line; recommend takes one value.
TEST(SweepCaseSettings, EachAxisTakesAListAndTheSweepRunsEachValue) {
  const std::string dir = temp_dir();
  int axes = 0;
  for (const auto& setting : sweep_case_settings()) {
    if (!setting.axis) continue;
    ++axes;
    SCOPED_TRACE(setting.name);
    const std::string base = setting.default_setting().text(), other = other_value(setting);
    const std::string list = base + "," + other;
    const SweepSpec spec = square_sweep({{setting.name, list}});
    ASSERT_EQ(spec.case_axes.size(), 1u);
    EXPECT_EQ(spec.case_axes.front().values, (std::vector<std::string>{base, other}));
    const Plan plan = plan_runs(spec, holdfast::solver_registry());
    ASSERT_EQ(plan.runs.size(), 2u);
    const auto single_id = [&](const std::string& value) {
      return plan_runs(square_sweep({{setting.name, value}}), holdfast::solver_registry()).runs.front().run_id;
    };
    EXPECT_EQ(value_in(plan.runs[0].case_settings, setting.name), base);
    EXPECT_EQ(value_in(plan.runs[1].case_settings, setting.name), other);
    EXPECT_EQ(plan.runs[0].run_id, plan_runs(square_sweep({}), holdfast::solver_registry()).runs.front().run_id);
    EXPECT_EQ(plan.runs[1].run_id, single_id(other));
    // By config, as an array.
    write_text(dir + "/axis.toml", "points = [3]\n" + setting.name + " = [\"" + base + "\", \"" + other +
                                       "\"]\n[[model]]\npath = \"" + dataset("square.xy") + "\"\n[[solver]]\nid = \"swap\"\n");
    const SweepSpec configured = read_sweep_config(dir + "/axis.toml", holdfast::solver_registry());
    ASSERT_EQ(configured.case_axes.size(), 1u);
    EXPECT_EQ(configured.case_axes.front().values, spec.case_axes.front().values);
    // experiment.json: the axis as an array, read back to the same sweep.
    const auto json = sweep_json(spec);
    ASSERT_TRUE(json.at(holdfast::json_key(setting.name)).is_array()) << json.dump();
    EXPECT_EQ(json.at(holdfast::json_key(setting.name)).size(), 2u);
    const SweepSpec back = sweep_from_json(json);
    ASSERT_EQ(back.case_axes.size(), 1u);
    EXPECT_EQ(back.case_axes.front().values, spec.case_axes.front().values);
    EXPECT_EQ(fingerprint(back), fingerprint(spec));
    EXPECT_NE(fingerprint(spec), fingerprint(square_sweep({{setting.name, other}})));
    // A flag of one value over a config's list ends the axis.
    SweepFlags flags;
    flags.case_settings = {{setting.name, other}};
    SweepSpec overridden = configured;
    apply_flags(overridden, flags, ".", holdfast::solver_registry());
    EXPECT_TRUE(overridden.case_axes.empty());
    EXPECT_EQ(value_in(overridden.case_settings, setting.name), other);
    // Refused: a value listed twice, a bad value in the list.
    const auto twice = input_error([&] { square_sweep({{setting.name, other + "," + other}}); });
    ASSERT_TRUE(twice.thrown);
    EXPECT_TRUE(contains(twice.message, "--" + setting.name) && contains(twice.message, "listed twice")) << twice.message;
    const auto bad = input_error([&] { square_sweep({{setting.name, base + ",no-such-value"}}); });
    ASSERT_TRUE(bad.thrown);
    EXPECT_TRUE(contains(bad.message, "--" + setting.name) && contains(bad.message, "no-such-value")) << bad.message;
    write_text(dir + "/twice.toml", "points = [3]\n\n" + setting.name + " = [\"" + other + "\", \"" + other +
                                        "\"]\n[[model]]\npath = \"" + dataset("square.xy") + "\"\n[[solver]]\nid = \"swap\"\n");
    const auto by_config = input_error([&] { read_sweep_config(dir + "/twice.toml", holdfast::solver_registry()); });
    ASSERT_TRUE(by_config.thrown);
    EXPECT_EQ(by_config.line, 3);
    const auto recommend = run_cli({"recommend", dataset("square.xy"), "--target", "0.1", "--" + setting.name, list});
    EXPECT_EQ(recommend.status, 2);
    EXPECT_TRUE(contains(recommend.err, "--" + setting.name)) << recommend.err;
  }
  EXPECT_GE(axes, 1);
  // A setting that is no axis takes one value: a list is not one of its values.
  for (const auto& setting : sweep_case_settings()) {
    if (setting.axis || setting.kind != SettingKind::choice) continue;
    const auto list = input_error([&] { square_sweep({{setting.name, setting.choices.at(0) + "," + setting.choices.at(1)}}); });
    EXPECT_TRUE(list.thrown) << setting.name;
  }
}

// A value of each limit, its text and both JSON shapes: limits_text, runs.jsonl and
// experiment.json read each back.
TEST(SweepLimits, EachDeclaredLimitRoundTripsThroughFlagsTextAndJson) {
  const std::map<std::string, std::string> values = {{"target", "0.5"}, {"time-limit", "30"}};
  for (const auto& setting : holdfast::Termination::declaration().settings()) {
    SCOPED_TRACE(setting.name);
    const auto it = values.find(setting.name);
    const std::string value = it != values.end() ? it->second : "7";
    const SweepSpec spec = square_sweep({}, {{setting.name, value}});
    EXPECT_EQ(limits_text(spec.limits), setting.name + "=" + value);
    EXPECT_EQ(limits_text(limits_from_text(limits_text(spec.limits), Origin{})), limits_text(spec.limits));
    const nlohmann::json json = holdfast::limits_json(spec.limits);
    EXPECT_EQ(json.size(), holdfast::Termination::declaration().settings().size());
    EXPECT_EQ(limits_text(holdfast::limits_from_json(json)), limits_text(spec.limits));
    EXPECT_EQ(limits_text(sweep_from_json(sweep_json(spec)).limits), limits_text(spec.limits));
    EXPECT_EQ(limits_text(without_limit(spec.limits, setting.name)), "");
    EXPECT_EQ(limits_text(overlay({}, spec.limits)), limits_text(spec.limits));
  }
}

}  // namespace
