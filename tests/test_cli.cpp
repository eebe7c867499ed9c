// The command line (SPEC section 5): exit codes, one-line errors, help, and the JSON of info,
// evaluate, refine and search checked against values worked out by hand.
#include "signal_run.h"
#include "test_support.h"

#include <exhaustive/exhaustive.h>
#include <holdfast/run_settings.h>
#include <registry.h>
#include <swap/swap.h>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using holdfast::RunSettings;
using holdfast::Setting;
using holdfast::solver_registry;
using holdfast::test::CliRun;
using holdfast::test::contains;
using holdfast::test::dataset;
using holdfast::test::expect_usage_error;
using holdfast::test::list_dir;
using holdfast::test::run_cli;
using holdfast::test::run_cli_process;
using holdfast::test::shared_mesh;
using holdfast::test::Interrupted;
using holdfast::test::interrupt_run;
using holdfast::test::signal_run;
using holdfast::test::SignalAt;
using holdfast::test::temp_dir;
using holdfast::test::unwrapped;
using holdfast::test::write_text;
using nlohmann::json;

namespace {

std::string joined(const std::vector<std::string>& args) {
  std::string text = "holdfast";
  for (const auto& arg : args) text += " " + arg;
  return text;
}

json run_json(const std::vector<std::string>& args) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.status, 0) << joined(args) << "\nerr: " << run.err;
  EXPECT_TRUE(run.err.empty()) << joined(args) << "\nerr: " << run.err;
  try {
    return json::parse(run.out);
  } catch (const std::exception& error) {
    ADD_FAILURE() << joined(args) << ": output is not one JSON object: " << error.what() << "\n" << run.out;
    return json::object();
  }
}

// Drops every "seconds" entry, at any depth (timings differ between runs).
void drop_seconds(json& value) {
  if (value.is_object()) {
    value.erase("seconds");
    for (auto& [key, item] : value.items()) drop_seconds(item);
  } else if (value.is_array()) {
    for (auto& item : value) drop_seconds(item);
  }
}

const double kSqrt2 = std::sqrt(2.0);

// Every digit, so that a value read back is the value written.
std::string fmt_double(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

// ------------------------------------------------------------------------ one-line errors

TEST(CliErrors, MissingModelFile) {
  const std::string path = temp_dir() + "/no-such-model.xy";
  expect_usage_error({"info", path}, {path, "cannot open"});
  expect_usage_error({"evaluate", path, "--elements", "0,1"}, {path});
  expect_usage_error({"search", path, "--points", "2"}, {path});
  const std::string mesh = temp_dir() + "/no-such-model.off";
  expect_usage_error({"info", mesh}, {mesh});
}

TEST(CliErrors, BadPolygonLinesNameFileAndLine) {
  const std::string dir = temp_dir();
  write_text(dir + "/three.xy", "0 0\n1 0\n1 1 1\n0 1\n");
  expect_usage_error({"info", dir + "/three.xy"}, {dir + "/three.xy:3:", "2 numbers"});
  expect_usage_error({"evaluate", dir + "/three.xy", "--elements", "0,1"}, {dir + "/three.xy:3:"});
  write_text(dir + "/nan.xy", "# x y\n0 0\n1 0\n1 nan\n0 1\n");
  expect_usage_error({"info", dir + "/nan.xy"}, {dir + "/nan.xy:4:", "finite"});
  write_text(dir + "/inf.xy", "0 0\n-inf 0\n1 1\n");
  expect_usage_error({"info", dir + "/inf.xy"}, {dir + "/inf.xy:2:"});
  write_text(dir + "/line.xy", "0 0\n1 0\n");
  expect_usage_error({"info", dir + "/line.xy"}, {dir + "/line.xy", "3 vertices"});
}

TEST(CliErrors, BadMeshFilesNameFileAndLine) {
  const std::string dir = temp_dir();
  write_text(dir + "/bad.off", "OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 9\n3 1 3 2\n");
  expect_usage_error({"info", dir + "/bad.off"}, {dir + "/bad.off:9:", "vertex 9"});
  write_text(dir + "/open.off", "OFF\n4 3 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n");
  // Three triangles of a tetrahedron: an open surface, refused naming the option that takes it.
  expect_usage_error({"evaluate", dir + "/open.off", "--elements", "0"}, {dir + "/open.off", "not closed", "--allow-open"});
}

TEST(CliErrors, ElementIds) {
  const std::string square = dataset("square.xy");
  expect_usage_error({"evaluate", square, "--elements", "0,99"}, {"--elements", "99", "4 elements"});
  expect_usage_error({"evaluate", square, "--elements", "0,4"}, {"4"});
  expect_usage_error({"evaluate", square, "--elements", "0,1,0"}, {"--elements", "repeated"});
  expect_usage_error({"evaluate", square, "--elements", "0,-1"}, {"--elements", "-1"});
  expect_usage_error({"evaluate", square, "--elements", "0,x"}, {"--elements", "x"});
  expect_usage_error({"search", square, "--points", "2", "--candidates", "0,9"}, {"--candidates", "9"});
  const std::string file = temp_dir() + "/candidates.txt";
  write_text(file, "0\n# two more\n1, 7\n");
  expect_usage_error({"search", square, "--points", "2", "--candidates", file}, {file, "7", "out of range"});
  write_text(file, "0\n1 x\n");
  expect_usage_error({"search", square, "--points", "2", "--candidates", file}, {file + ":2:", "x"});
}

TEST(CliErrors, ContactSettings) {
  const std::string square = dataset("square.xy"), cube = dataset("cube.off");
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--mu", "-1"}, {"mu", "-1"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--mu", "nan"}, {"mu"});
  expect_usage_error({"evaluate", cube, "--elements", "0,1", "--cone-edges", "2"}, {"2", "cone"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--lambda", "-1"}, {"lambda", "-1"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--lambda", "0"}, {"lambda"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--lambda", "abc"}, {"lambda", "abc"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--torque-origin", "1,2,3"}, {"--torque-origin", "1,2,3"});
  expect_usage_error({"evaluate", cube, "--elements", "0,1", "--torque-origin", "1,2"}, {"--torque-origin", "1,2"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--torque-origin", "1,nan"}, {"--torque-origin"});
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--cone-norm", "unit"}, {"unit"});
  expect_usage_error({"search", square, "--points", "2", "--mu", "-0.5"}, {"mu"});
}

TEST(CliErrors, ElementsOrContactsExactlyOne) {
  const std::string dir = temp_dir();
  write_text(dir + "/c.csv", "0.5,0,0,1\n");
  const std::string square = dataset("square.xy");
  expect_usage_error({"evaluate", square, "--elements", "0,1", "--contacts", dir + "/c.csv"}, {"--elements", "--contacts"});
  expect_usage_error({"evaluate", square}, {"--elements", "--contacts"});
}

TEST(CliErrors, CommandLineShape) {
  expect_usage_error({}, {});
  expect_usage_error({"info"}, {"MODEL"});
  expect_usage_error({"evaluate"}, {"MODEL"});
  expect_usage_error({"search", dataset("square.xy")}, {"--points"});
  expect_usage_error({"refine", dataset("square.xy"), "-o", temp_dir() + "/x.xy"}, {"--times"});
  expect_usage_error({"info", dataset("square.xy"), "--no-such-flag"}, {"--no-such-flag"});
  expect_usage_error({"evaluate", dataset("square.xy"), "--elements", "0,1", "--mu", "abc"}, {"abc"});
}

TEST(CliErrors, UnknownSubcommandIsNamed) {
  // SPEC 5: one clear line that says what is wrong. The word the user typed should appear.
  expect_usage_error({"frobnicate", dataset("square.xy")}, {"frobnicate"});
}

TEST(CliErrors, SearchSettings) {
  const std::string square = dataset("square.xy");
  expect_usage_error({"search", square, "--points", "0"}, {"--points", "0"});
  expect_usage_error({"search", square, "--points", "5"}, {"5", "4"});
  expect_usage_error({"search", square, "--points", "2", "--solver", "magic"}, {"magic"});
  expect_usage_error({"search", square, "--points", "2", "--solver", "exhaustive", "--sampling", "random"},
                     {"exhaustive", "sampling"});
  expect_usage_error({"search", square, "--points", "2", "--sampling", "sideways"}, {"sideways"});
  expect_usage_error({"search", square, "--points", "2", "--starts", "nowhere"}, {"nowhere"});
  expect_usage_error({"search", square, "--points", "2", "--measure", "q9"}, {"q9"});
  expect_usage_error({"search", square, "--points", "2", "--seed", "-3"}, {"seed"});
  expect_usage_error({"search", square, "--points", "2", "--sampling", "manual"}, {"--candidates"});
}

TEST(CliErrors, LimitsTheSolverDoesNotHonourAreRefusedByName) {
  const std::string square = dataset("square.xy");
  for (const auto& [flag, value] : std::vector<std::pair<std::string, std::string>>{
           {"--target", "0.1"}, {"--max-visited", "5"}, {"--max-stall", "5"}}) {
    const CliRun run = run_cli({"search", square, "--points", "2", "--solver", "exhaustive", flag, value});
    expect_usage_error(run, {}, flag);
    EXPECT_EQ(run.err, "holdfast: " + flag +
                           " does not apply to --solver exhaustive (it honours --time-limit and --max-evaluations)\n");
  }
  EXPECT_EQ(run_cli({"search", square, "--points", "2", "--solver", "exhaustive", "--time-limit", "5",
                     "--max-evaluations", "100"})
                .status,
            0);
}

TEST(CliErrors, SolverFlagsForAnotherSolverAreRefused) {
  const std::string square = dataset("square.xy");
  const CliRun sampling = run_cli({"search", square, "--points", "2", "--solver", "exhaustive", "--sampling", "random"});
  expect_usage_error(sampling, {}, "--sampling for exhaustive");
  EXPECT_EQ(sampling.err, "holdfast: --sampling does not apply to --solver exhaustive (its settings: --max-subsets, --prune)\n");
  const CliRun subsets = run_cli({"search", square, "--points", "2", "--max-subsets", "10"});
  expect_usage_error(subsets, {}, "--max-subsets for swap");
  EXPECT_EQ(subsets.err, "holdfast: --max-subsets does not apply to --solver swap (its settings: --sampling, "
                         "--distance, --neighborhood, --starts, --prune, --init)\n");
}

TEST(CliErrors, SettingsThatDoNotApplyToTheSampling) {
  const std::string square = dataset("square.xy");
  const CliRun starts =
      run_cli({"search", square, "--points", "2", "--sampling", "manual", "--candidates", "0,1,2", "--starts", "closest"});
  expect_usage_error(starts, {}, "--starts with manual sampling");
  EXPECT_EQ(starts.err,
            "holdfast: --starts does not apply to --sampling manual, which visits the --candidates list in order\n");
  expect_usage_error({"search", square, "--points", "2", "--sampling", "random", "--distance", "discrete"},
                     {"--distance", "--sampling random"});
  expect_usage_error({"search", square, "--points", "2", "--max-subsets", "0", "--solver", "exhaustive"},
                     {"--max-subsets", "'0'", ">= 1"});
  expect_usage_error({"search", square, "--points", "2", "--threads", "-1"}, {"--threads", "-1"});
}

TEST(CliErrors, RefineLevels) {
  expect_usage_error({"info", dataset("square.xy"), "--refine", "13"}, {"--refine", "13"});
  expect_usage_error({"info", dataset("square.xy"), "--refine", "-1"}, {"--refine", "-1"});
  // 1248 * 4^7 = 20 million triangles would not fit in memory with their wrenches.
  expect_usage_error({"info", dataset("pawn-1248.off"), "--refine", "7"}, {"pawn-1248.off", "2.04e+07", "1e7"});
}

TEST(CliErrors, NumbersTooLargeToComputeWith) {
  const std::string dir = temp_dir();
  const std::string cube = dataset("cube.off");
  expect_usage_error({"evaluate", cube, "--elements", "0,1", "--mu", "1e7"}, {"mu", "1e6"});
  expect_usage_error({"evaluate", cube, "--elements", "0,1", "--lambda", "1e300"}, {"wrenches", "lambda"});
  write_text(dir + "/huge.xy", "0 0\n1e300 0\n1e300 1e300\n0 1e300\n");
  expect_usage_error({"info", dir + "/huge.xy"}, {dir + "/huge.xy", "rescale"});
  write_text(dir + "/tiny.xy", "0 0\n1e-300 0\n1e-300 1e-300\n0 1e-300\n");
  expect_usage_error({"evaluate", dir + "/tiny.xy", "--elements", "0,1,2,3"}, {dir + "/tiny.xy", "rescale"});
}

// Within the workable range, lambda auto makes the quality independent of the size.
TEST(CliEvaluate, ExtremeButWorkableSizesGiveTheSquaresQuality) {
  const std::string dir = temp_dir();
  for (const char* size : {"1e90", "1e-90"}) {
    const std::string s = size;
    write_text(dir + "/square.xy", "0 0\n" + s + " 0\n" + s + " " + s + "\n0 " + s + "\n");
    const json result = run_json({"evaluate", dir + "/square.xy", "--elements", "0,1,2,3", "--mu", "0.5", "--json"});
    EXPECT_NEAR(result.value("q1", 0.0), std::sqrt(2.0) / 4, 1e-15) << size;
    EXPECT_NEAR(result.value("q2", 0.0), 17 * std::sqrt(2.0) / 12, 1e-14) << size;
  }
}

TEST(CliErrors, OpenMeshIsRefused) {
  const std::string teapot = shared_mesh("teapot.obj");
  if (teapot.empty()) GTEST_SKIP() << "../shared/meshes is missing";
  // info reports it (exit 0, closed false); the commands that need a closed model refuse it.
  const json info = run_json({"info", teapot, "--json"});
  EXPECT_EQ(info.at("closed"), false);
  EXPECT_EQ(info.at("boundary_edges").get<long>() + info.at("nonmanifold_edges").get<long>(), 1036);
  expect_usage_error({"evaluate", teapot, "--elements", "0,1,2"}, {teapot, "not closed", "1036"});
  expect_usage_error({"search", teapot, "--points", "3"}, {teapot, "not closed"});
}

TEST(CliErrors, ContactsFileWithABadLine) {
  const std::string dir = temp_dir();
  const std::string square = dataset("square.xy");
  write_text(dir + "/fields.csv", "# x,y,nx,ny\n0.5,0,0,1\n1,0.5,-1\n");
  expect_usage_error({"evaluate", square, "--contacts", dir + "/fields.csv"}, {dir + "/fields.csv:3:", "4 numbers"});
  write_text(dir + "/word.csv", "0.5,0,0,1\n\n1,0.5,minus one,0\n");
  expect_usage_error({"evaluate", square, "--contacts", dir + "/word.csv"}, {dir + "/word.csv:3:"});
  write_text(dir + "/zero.csv", "0.5,0,0,1\n1,0.5,0,0\n");
  expect_usage_error({"evaluate", square, "--contacts", dir + "/zero.csv"}, {dir + "/zero.csv:2:", "zero"});
  write_text(dir + "/empty.csv", "# nothing\n");
  expect_usage_error({"evaluate", square, "--contacts", dir + "/empty.csv"}, {dir + "/empty.csv"});
  expect_usage_error({"evaluate", square, "--contacts", dir + "/missing.csv"}, {dir + "/missing.csv"});
  // 3D wants six numbers.
  expect_usage_error({"evaluate", dataset("cube.off"), "--contacts", dir + "/fields.csv"}, {dir + "/fields.csv:2:", "6"});
}

// ------------------------------------------------------------------------------------ help

TEST(CliHelp, TopLevelHelpListsTheCommands) {
  const CliRun run = run_cli({"--help"});
  EXPECT_EQ(run.status, 0);
  for (const char* command : {"info", "refine", "evaluate", "search", "check", "solvers"}) {
    EXPECT_TRUE(contains(run.out, command)) << command << " missing from:\n" << run.out;
  }
}

TEST(CliHelp, SearchHelpMentionsEveryFlagOfTheSpec) {
  const CliRun run = run_cli({"search", "--help"});
  EXPECT_EQ(run.status, 0);
  for (const char* flag : {"MODEL", "--points", "--mu", "--solver", "--measure", "--sampling", "--candidates",
                           "--distance", "--neighborhood", "--starts", "--max-visited", "--max-stall", "--target",
                           "--time-limit", "--seed", "--refine", "--json", "--cone-edges", "--cone-norm", "--lambda",
                           "--torque-origin"}) {
    EXPECT_TRUE(contains(run.out, flag)) << flag << " missing from:\n" << run.out;
  }
}

TEST(CliHelp, OtherCommandsMentionTheirFlags) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"info", {"MODEL", "--refine", "--json"}},
      {"refine", {"MODEL", "--times", "-o"}},
      {"evaluate",
       {"MODEL", "--elements", "--contacts", "--mu", "--cone-edges", "--cone-norm", "unit-normal", "unit-edge",
        "--lambda", "--torque-origin", "--refine", "--json", "--verify"}},
      {"check",
       {"MODEL", "--elements", "--contacts", "--q1", "--mu", "--cone-edges", "--cone-norm", "--lambda",
        "--torque-origin", "--refine", "--json"}},
      {"search", {"--verify"}}};
  for (const auto& [command, flags] : commands) {
    const CliRun run = run_cli({command, "--help"});
    EXPECT_EQ(run.status, 0) << command;
    for (const auto& flag : flags) EXPECT_TRUE(contains(run.out, flag)) << command << ": " << flag << "\n" << run.out;
  }
}

// Issue 22.14: recommend takes one model and no config; its help says what its flags do there,
// not what they do in a sweep.
TEST(CliHelp, RecommendHelpIsItsOwn) {
  const CliRun run = run_cli({"recommend", "--help"});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string help = unwrapped(run.out);
  for (const char* sweep_only : {"config", "every model", "--model", "default 1;"}) {
    EXPECT_FALSE(contains(help, sweep_only)) << sweep_only << "\n" << help;
  }
  for (const char* own : {"refine the model K times first", "each m keeps the best Q1 of every variant and seed (default swap)",
                          "default 0, one per core", "the Q1 a force-closure set must reach",
                          "tried from the smallest up, stopping at the first that reaches the target"}) {
    EXPECT_TRUE(contains(help, own)) << own << "\n" << help;
  }
  // The sweep's help is unchanged.
  const std::string sweep = unwrapped(run_cli({"sweep", "--help"}).out);
  EXPECT_TRUE(contains(sweep, "replaces the config's solvers")) << sweep;
  EXPECT_TRUE(contains(sweep, "refine every model K times first")) << sweep;
  EXPECT_TRUE(contains(sweep, "threads of each run (default 1; results never depend on it)")) << sweep;
}

TEST(CliHelp, SolversListsTheRegistry) {
  const CliRun run = run_cli({"solvers"});
  EXPECT_EQ(run.status, 0);
  EXPECT_TRUE(contains(run.out, "swap"));
  EXPECT_TRUE(contains(run.out, "exhaustive"));
  EXPECT_TRUE(contains(run.out, "--sampling"));
}

TEST(CliHelp, UsageLinesBeginWithHoldfast) {
  for (const std::string command : {"info", "refine", "evaluate", "search", "solvers"}) {
    const CliRun run = run_cli({command, "--help"});
    EXPECT_EQ(run.status, 0) << command;
    EXPECT_TRUE(contains(run.out, "Usage: holdfast " + command + " ")) << run.out;
  }
}

// Every declared setting of every solver is a flag of search, with the declaration's
// placeholder, and the default of its default-constructed Options: a default changed in the
// struct changes the help.
TEST(CliHelp, SearchHelpIsDerivedFromTheDeclarations) {
  const CliRun run = run_cli({"search", "--help"});
  ASSERT_EQ(run.status, 0);
  const std::string help = unwrapped(run.out);
  for (const char* group : {"model and contacts:", "search:", "limits:", "swap settings:", "exhaustive settings:",
                            "output:"}) {
    EXPECT_TRUE(contains(help, group)) << group;
  }
  std::vector<std::pair<std::string, Setting>> declared;  // (solver, setting); run settings under ""
  for (const auto& setting : RunSettings::declaration().settings()) declared.emplace_back("", setting);
  std::map<std::string, std::set<std::string>> defaults;  // by name, over the solvers declaring it
  for (const auto& entry : solver_registry()) {
    for (const auto& setting : entry.settings) {
      declared.emplace_back(entry.id, setting);
      defaults[setting.name].insert(setting.default_setting().text());
    }
  }
  for (const auto& [solver, setting] : declared) {
    EXPECT_TRUE(contains(help, setting.usage() + " ")) << setting.name << "\n" << help;
    if (setting.kind == holdfast::SettingKind::flag) continue;
    const std::string text = setting.default_setting().text();
    // A flag shared by solvers with different defaults names each solver's.
    if (!solver.empty() && defaults[setting.name].size() > 1) {
      EXPECT_TRUE(contains(help, text + " for " + solver)) << setting.name << " " << solver;
    } else {
      EXPECT_TRUE(contains(help, "[default: " + text + "]")) << setting.name;
    }
  }
  EXPECT_TRUE(contains(help, "--max-subsets N"));
  EXPECT_TRUE(contains(help, "[default: " + std::to_string(holdfast::ExhaustiveOptions{}.max_subsets) + "]"));
  EXPECT_TRUE(contains(help, "--sampling deterministic|random|manual"));
  EXPECT_TRUE(contains(help, "[default: " + holdfast::to_string(holdfast::SwapOptions{}.sampling) + "]"));
  EXPECT_TRUE(contains(help, "--seed N"));
  EXPECT_TRUE(contains(help, "[default: " + std::to_string(holdfast::RunSettings{}.seed) + "]"));
  EXPECT_TRUE(contains(help, "--cone-norm unit-normal|unit-edge"));
  EXPECT_TRUE(contains(help, "--measure q1|q2"));
}

TEST(CliSolvers, TextListsEverySolverItsSettingsAndLimits) {
  const CliRun run = run_cli({"solvers"});
  ASSERT_EQ(run.status, 0);
  ASSERT_FALSE(run.out.empty());
  EXPECT_EQ(run.out.back(), '\n');
  const std::string text = unwrapped(run.out);
  for (const auto& entry : solver_registry()) {
    EXPECT_TRUE(contains(text, entry.id + ": " + entry.summary)) << entry.id;
    for (const auto& setting : entry.settings) {
      EXPECT_TRUE(contains(text, setting.usage() + " " + setting.default_text()))
          << setting.name << "\n" << text;
    }
  }
  EXPECT_TRUE(contains(text, "exhaustive: every m-subset of the candidates: the proved optimum deterministic: every "
                             "seed gives the same result"));
  EXPECT_TRUE(contains(text, "limits it honours: --time-limit and --max-evaluations"));
  EXPECT_TRUE(contains(text, "--seed N [default: 1]"));
  EXPECT_TRUE(contains(text, "--threads N [default: 0]"));
}

TEST(CliSolvers, JsonListsTheSolversWithTheDefaultsOfTheirOptions) {
  const json listing = run_json({"solvers", "--json"});
  ASSERT_TRUE(listing.contains("solvers"));
  std::map<std::string, json> by_id;
  for (const auto& solver : listing.at("solvers")) by_id[solver.at("id")] = solver;
  ASSERT_TRUE(by_id.count("swap"));
  ASSERT_TRUE(by_id.count("exhaustive"));
  EXPECT_EQ(by_id.size(), holdfast::solver_registry().size());

  const json& exhaustive = by_id["exhaustive"];
  EXPECT_EQ(exhaustive.at("deterministic"), true);
  EXPECT_EQ(exhaustive.at("limits"), json::array({"time-limit", "max-evaluations"}));
  ASSERT_EQ(exhaustive.at("settings").size(), 2u);  // max-subsets, prune
  const json& subsets = exhaustive["settings"][0];
  EXPECT_EQ(subsets.at("name"), "max-subsets");
  EXPECT_EQ(subsets.at("kind"), "integer");
  EXPECT_EQ(subsets.at("default"), holdfast::ExhaustiveOptions{}.max_subsets);  // a number
  EXPECT_EQ(subsets.at("minimum"), 1);
  EXPECT_FALSE(subsets.at("help").get<std::string>().empty());

  const json& swap = by_id["swap"];
  EXPECT_EQ(swap.at("deterministic"), false);
  EXPECT_EQ(swap.at("limits").size(), 5u);
  const json& sampling = swap.at("settings").at(0);
  EXPECT_EQ(sampling.at("name"), "sampling");
  EXPECT_EQ(sampling.at("kind"), "choice");
  EXPECT_EQ(sampling.at("default"), holdfast::to_string(holdfast::SwapOptions{}.sampling));
  EXPECT_EQ(sampling.at("choices"), json::array({"deterministic", "random", "manual"}));
  const json& starts = swap.at("settings").at(3);
  EXPECT_EQ(starts.at("name"), "starts");
  EXPECT_EQ(starts.at("kind"), "list");
  EXPECT_EQ(starts.at("default"), "closest,furthest,random");
  EXPECT_EQ(starts.at("only_with").at("setting"), "sampling");

  ASSERT_EQ(listing.at("run_settings").size(), 2u);
  EXPECT_EQ(listing["run_settings"][0].at("name"), "seed");
  EXPECT_EQ(listing["run_settings"][0].at("default"), holdfast::RunSettings{}.seed);
  EXPECT_EQ(listing["run_settings"][1].at("name"), "threads");
}

// ------------------------------------------------------------------------------------ info

namespace {

// `info DATASET --json` of a closed model: its counts, and its centroid and rho to 1e-15.
void expect_info(const std::string& name, int elements, int vertices, const std::vector<double>& centroid, double rho) {
  const json info = run_json({"info", dataset(name), "--json"});
  EXPECT_EQ(info.at("dimension"), centroid.size());
  EXPECT_EQ(info.at("elements"), elements);
  EXPECT_EQ(info.at("vertices"), vertices);
  EXPECT_EQ(info.at("closed"), true);
  ASSERT_EQ(info.at("centroid").size(), centroid.size());
  for (std::size_t k = 0; k < centroid.size(); ++k) EXPECT_NEAR(info["centroid"][k].get<double>(), centroid[k], 1e-15);
  EXPECT_NEAR(info.at("rho").get<double>(), rho, 1e-15);
}

}  // namespace

TEST(CliInfo, JsonForTheSquare) {
  expect_info("square.xy", 4, 4, {0.5, 0.5}, kSqrt2 / 2);  // rho: centre to a corner
}

TEST(CliInfo, JsonForTheCube) {
  expect_info("cube.off", 12, 8, {0.0, 0.0, 0.0}, std::sqrt(3.0));  // rho: 0 to (1,1,1)
}

TEST(CliInfo, RefineMultipliesElements) {
  const json square = run_json({"info", dataset("square.xy"), "--refine", "3", "--json"});
  EXPECT_EQ(square.at("elements"), 32);
  EXPECT_NEAR(square.at("rho").get<double>(), kSqrt2 / 2, 1e-15);
  const json cube = run_json({"info", dataset("cube.off"), "--refine", "2", "--json"});
  EXPECT_EQ(cube.at("elements"), 12 * 16);
  // 8 + 18 edges, then 26 + 12 * 4 * 3 / 2 = 26 + 72 = 98.
  EXPECT_EQ(cube.at("vertices"), 98);
}

TEST(CliInfo, HumanOutputSaysOrientation) {
  const std::string dir = temp_dir();
  write_text(dir + "/cw.xy", "0 0\n0 1\n1 1\n1 0\n");
  const CliRun cw = run_cli({"info", dir + "/cw.xy"});
  EXPECT_EQ(cw.status, 0);
  EXPECT_TRUE(contains(cw.out, "clockwise"));
  EXPECT_FALSE(contains(cw.out, "counter-clockwise"));
  const CliRun ccw = run_cli({"info", dataset("square.xy")});
  EXPECT_TRUE(contains(ccw.out, "counter-clockwise"));
}

// -------------------------------------------------------------------------------- evaluate

// Square [0,1]^2, centroid (1/2,1/2), rho = sqrt2/2, lambda = sqrt2, contacts at the four
// midpoints. Each contact gives (n +- mu t, -+ mu lambda / 2): the hull is an antiprism between two
// squares of area 2(1 + mu^2) = 2.5 at torque -+a, a = mu lambda / 2 = sqrt2/4. Q1 = a (the flat
// facets); Q2 = (2a/6)(2.5 + 2.5 + 4 * 3) = 17a/3 (prismatoid; mid-section area 3); Q3 = 3/17.
TEST(CliEvaluate, SquareMidpointsByHand) {
  const json result = run_json({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--json"});
  for (const char* key : {"q1", "q2", "q3", "signed_q1", "force_closure", "elements", "mu", "cone_edges", "cone_norm",
                          "lambda", "torque_origin"}) {
    EXPECT_TRUE(result.contains(key)) << key;
  }
  const double a = kSqrt2 / 4;
  EXPECT_NEAR(result.at("q1").get<double>(), a, 1e-12);
  EXPECT_NEAR(result.at("q2").get<double>(), 17 * kSqrt2 / 12, 1e-12);
  EXPECT_NEAR(result.at("q3").get<double>(), 3.0 / 17, 1e-12);
  EXPECT_NEAR(result.at("signed_q1").get<double>(), a, 1e-12);
  EXPECT_EQ(result.at("force_closure"), true);
  EXPECT_EQ(result.at("elements"), json::array({0, 1, 2, 3}));
  EXPECT_EQ(result.at("mu").get<double>(), 0.5);
  EXPECT_EQ(result.at("cone_edges"), 2);  // a 2D cone's edges, whatever the 3D default
  EXPECT_EQ(result.at("cone_norm"), "unit-normal");
  EXPECT_NEAR(result.at("lambda").get<double>(), kSqrt2, 1e-15);
  ASSERT_EQ(result.at("torque_origin").size(), 2u);
  EXPECT_NEAR(result["torque_origin"][0].get<double>(), 0.5, 1e-15);
  EXPECT_NEAR(result["torque_origin"][1].get<double>(), 0.5, 1e-15);
}

TEST(CliEvaluate, FrictionlessSquareIsNotForceClosure) {
  // mu = 0: four normals through the centroid, no torque: W spans only the force plane.
  const json result = run_json({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0", "--json"});
  EXPECT_EQ(result.at("force_closure"), false);
  EXPECT_EQ(result.at("q1").get<double>(), 0.0);
  EXPECT_EQ(result.at("q2").get<double>(), 0.0);
  EXPECT_EQ(result.at("q3").get<double>(), 0.0);
  // The origin lies in the flat hull: distance 0.
  EXPECT_NEAR(result.at("signed_q1").get<double>(), 0.0, 1e-12);
}

TEST(CliEvaluate, ExplicitLambdaAndTorqueOrigin) {
  // lambda 2 (instead of sqrt2) scales the torque half-height: a = mu * 2 / 2 = 0.5 for mu 0.5.
  // The flat facets are then at distance 0.5; Q1 is the smaller of that and the side facets.
  // Q2 scales linearly with lambda (one axis): 17 sqrt2/12 * 2 / sqrt2 = 17/6.
  const json result = run_json({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--lambda",
                                "2", "--json"});
  EXPECT_NEAR(result.at("lambda").get<double>(), 2.0, 0.0);
  EXPECT_NEAR(result.at("q2").get<double>(), 17.0 / 6, 1e-12);
  EXPECT_LE(result.at("q1").get<double>(), 0.5 + 1e-12);
  // Torque origin given as the centroid's coordinates: same numbers as the default.
  const json at = run_json({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5",
                            "--torque-origin", "0.5,0.5", "--json"});
  EXPECT_NEAR(at.at("q1").get<double>(), kSqrt2 / 4, 1e-12);
  EXPECT_NEAR(at.at("q2").get<double>(), 17 * kSqrt2 / 12, 1e-12);
}

TEST(CliEvaluate, ContactsFileMatchesElements) {
  const std::string dir = temp_dir();
  // The four midpoints with inward normals, deliberately not of unit length.
  write_text(dir + "/mid.csv", "# x,y,nx,ny\n0.5,0,0,2\n1,0.5,-3,0\r\n0.5, 1, 0, -0.25\n0 0.5 7 0\n");
  const json from_file =
      run_json({"evaluate", dataset("square.xy"), "--contacts", dir + "/mid.csv", "--mu", "0.5", "--json"});
  const json from_ids = run_json({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--json"});
  for (const char* key : {"q1", "q2", "q3", "signed_q1"}) {
    const double expected = from_ids.at(key).get<double>();
    EXPECT_NEAR(from_file.at(key).get<double>(), expected, 1e-12 * std::abs(expected)) << key;
  }
  EXPECT_EQ(from_file.at("force_closure"), true);
  EXPECT_NEAR(from_file.at("q1").get<double>(), kSqrt2 / 4, 1e-12);

  // A header line naming the columns in this layout is skipped; any other is an error.
  write_text(dir + "/header.csv", "x,y,nx,ny\n0.5,0,0,2\n1,0.5,-3,0\n0.5,1,0,-0.25\n0,0.5,7,0\n");
  const json with_header =
      run_json({"evaluate", dataset("square.xy"), "--contacts", dir + "/header.csv", "--mu", "0.5", "--json"});
  EXPECT_EQ(with_header.at("q1"), from_file.at("q1"));
  write_text(dir + "/header3d.csv", "x,y,z,nx,ny,nz\n0.5,0,0,1\n");
  expect_usage_error({"evaluate", dataset("square.xy"), "--contacts", dir + "/header3d.csv"},
                     {dir + "/header3d.csv:1:", "4 numbers"});
}

TEST(CliEvaluate, RefineMakesIdsReferToTheRefinedModel) {
  const std::string square = dataset("square.xy");
  const CliRun valid = run_cli({"evaluate", square, "--refine", "1", "--elements", "0,1,2,3,4,5,6,7", "--json"});
  EXPECT_EQ(valid.status, 0) << valid.err;
  expect_usage_error({"evaluate", square, "--refine", "1", "--elements", "0,8"}, {"8", "8 elements"});
  // Refined element 2e is the first half of segment e, centred at its first quarter point:
  // (0.25,0) (1,0.25) (0.75,1) (0,0.75), the normals of the parents.
  const std::string dir = temp_dir();
  write_text(dir + "/quarters.csv", "0.25,0,0,1\n1,0.25,-1,0\n0.75,1,0,-1\n0,0.75,1,0\n");
  const json ids = run_json({"evaluate", square, "--refine", "1", "--elements", "0,2,4,6", "--mu", "0.3", "--json"});
  const json file = run_json({"evaluate", square, "--contacts", dir + "/quarters.csv", "--mu", "0.3", "--json"});
  EXPECT_EQ(ids.at("elements"), json::array({0, 2, 4, 6}));
  for (const char* key : {"q1", "q2", "signed_q1"}) {
    EXPECT_NEAR(ids.at(key).get<double>(), file.at(key).get<double>(), 1e-12) << key;
  }
  // The quarter points form a pinwheel: every contact's torque is negative. Bottom contact,
  // r = (-1/4, -1/2): r x n = -1/4 and r x t = -1/2, so the edges have torques
  // lambda (-1/4 -+ 0.3/2) = lambda * (-0.4, -0.1); the others are the same by symmetry. No
  // wrench can resist a negative torque: not force closure, signed Q1 <= -0.1 lambda.
  EXPECT_EQ(ids.at("force_closure"), false);
  EXPECT_EQ(ids.at("q1").get<double>(), 0.0);
  EXPECT_LE(ids.at("signed_q1").get<double>(), -0.1 * kSqrt2 + 1e-12);
}

// ---------------------------------------------------------------------------------- refine

TEST(CliRefine, WritesTheRefinedModel) {
  const std::string dir = temp_dir();
  const std::string out = dir + "/cube-2.off";
  const CliRun run = run_cli({"refine", dataset("cube.off"), "--times", "2", "-o", out});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.err.empty());
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"cube-2.off"});  // no temporary left
  const json info = run_json({"info", out, "--json"});
  EXPECT_EQ(info.at("elements"), 12 * 16);
  EXPECT_EQ(info.at("closed"), true);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(info["centroid"][k].get<double>(), 0.0, 1e-15);

  // 2D to .csv, with --json.
  const json polygon = run_json({"refine", dataset("triangle.xy"), "--times", "3", "-o", dir + "/t.csv", "--json"});
  EXPECT_EQ(polygon.at("elements"), 24);
  EXPECT_EQ(run_json({"info", dir + "/t.csv", "--json"}).at("elements"), 24);
}

TEST(CliRefine, UnwritableOutputLeavesNothing) {
  ASSERT_FALSE(std::filesystem::exists("/nonexistent-dir"));
  expect_usage_error({"refine", dataset("cube.off"), "--times", "1", "-o", "/nonexistent-dir/x.off"},
                     {"/nonexistent-dir/x.off"});
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir"));

  // The output path is an existing folder: the final rename fails, the temporary is removed.
  const std::string dir = temp_dir();
  std::filesystem::create_directory(dir + "/taken.off");
  expect_usage_error({"refine", dataset("cube.off"), "--times", "1", "-o", dir + "/taken.off"}, {dir + "/taken.off"});
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"taken.off"});
  EXPECT_TRUE(std::filesystem::is_empty(dir + "/taken.off"));

  // A 3D model cannot be written as a polygon file, and nothing is created.
  expect_usage_error({"refine", dataset("cube.off"), "--times", "1", "-o", dir + "/cube.xy"}, {dir + "/cube.xy"});
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"taken.off"});
}

// ---------------------------------------------------------------------------------- search

TEST(CliSearch, JsonHasTheSpecKeysAndTheObviousAnswer) {
  const json result = run_json({"search", dataset("square.xy"), "--points", "4", "--mu", "0.5", "--json"});
  for (const char* key : {"solver", "q1", "q2", "q3", "elements", "evaluations", "visited", "seconds", "status", "start",
                          "seed", "mu", "cone_edges", "cone_norm", "lambda", "torque_origin", "sampling", "distance",
                          "neighborhood", "starts", "measure"}) {
    EXPECT_TRUE(result.contains(key)) << key;
  }
  EXPECT_EQ(result.at("solver"), "swap");
  // Four points out of four segments: the only set, evaluated by hand above.
  EXPECT_EQ(result.at("elements"), json::array({0, 1, 2, 3}));
  EXPECT_NEAR(result.at("q1").get<double>(), kSqrt2 / 4, 1e-12);
  EXPECT_NEAR(result.at("q2").get<double>(), 17 * kSqrt2 / 12, 1e-12);
  EXPECT_EQ(result.at("seed"), 1);  // the default
  EXPECT_GE(result.at("evaluations").get<long long>(), 1);
  EXPECT_GE(result.at("seconds").get<double>(), 0.0);
}

TEST(CliSearch, ElementsAreSortedAscending) {
  const json result = run_json({"search", dataset("ellipse-2x1-400.xy"), "--points", "3", "--mu", "0.2",
                                "--max-visited", "40", "--json"});
  const auto elements = result.at("elements").get<std::vector<int>>();
  ASSERT_EQ(elements.size(), 3u);
  EXPECT_TRUE(std::is_sorted(elements.begin(), elements.end()));
  EXPECT_EQ(std::adjacent_find(elements.begin(), elements.end()), elements.end());
  for (int e : elements) EXPECT_LT(e, 400);
}

TEST(CliSearch, SeededRandomStartIsReproducible) {
  const std::vector<std::string> args = {"search", dataset("square.xy"), "--refine", "2", "--points", "3", "--mu",
                                         "0.3", "--seed", "7", "--starts", "random", "--json"};
  json first = run_json(args);
  json second = run_json(args);
  EXPECT_EQ(first.at("seed"), 7);
  EXPECT_EQ(first.at("start"), "random");
  drop_seconds(first);
  drop_seconds(second);
  EXPECT_EQ(first, second) << first.dump(1) << "\n" << second.dump(1);
  EXPECT_FALSE(first.contains("seconds"));
}

TEST(CliSearch, SolverSettingsAreTypedAndRunSettingsPrinted) {
  const json exhaustive = run_json({"search", dataset("square.xy"), "--points", "3", "--solver", "exhaustive",
                                    "--max-subsets", "1000", "--threads", "1", "--seed", "5", "--json"});
  ASSERT_TRUE(exhaustive.contains("solver_settings"));
  EXPECT_EQ(exhaustive.at("solver_settings"), (json{{"max_subsets", 1000}, {"prune", true}}));
  EXPECT_TRUE(exhaustive["solver_settings"]["max_subsets"].is_number_integer());
  EXPECT_EQ(exhaustive.at("max_subsets"), 1000);
  EXPECT_EQ(exhaustive.at("threads"), 1);
  EXPECT_EQ(exhaustive.at("seed"), 5);
  EXPECT_EQ(exhaustive.at("runs"), json::array());

  const json swap = run_json({"search", dataset("square.xy"), "--points", "3", "--sampling", "random", "--json"});
  EXPECT_EQ(swap.at("solver_settings"),
            (json{{"sampling", "random"}, {"starts", "closest,furthest,random"}, {"prune", true}, {"init", "sequence"}}));
  EXPECT_FALSE(swap.contains("distance"));  // random sampling measures no distances
  EXPECT_GE(swap.at("threads").get<int>(), 1);

  const CliRun text = run_cli({"search", dataset("square.xy"), "--points", "3", "--threads", "1", "--quiet"});
  EXPECT_TRUE(contains(text.out, "settings       sampling deterministic, distance euclidean, neighborhood extended, "
                                 "starts closest,furthest,random, prune true, init sequence; seed 1, threads 1\n"))
      << text.out;
}

// Standard error here is a pipe, as in a Slurm log: no progress unless --progress asks for it, and
// then whole lines (no carriage returns redrawing one), each naming the program.
TEST(CliSearch, ProgressComesAsLinesWhenAskedForOffATerminal) {
  const std::vector<std::string> search = {"search", dataset("pawn-1248.off"), "--refine", "2", "--points", "7",
                                           "--threads", "1", "--time-limit", "1.5", "--json"};
  std::vector<std::string> asked = search;
  asked.push_back("--progress");
  const CliRun logged = run_cli(asked);
  ASSERT_EQ(logged.status, 0) << logged.err;
  EXPECT_EQ(logged.err.rfind("holdfast: swap: ", 0), 0u) << logged.err;
  EXPECT_EQ(logged.err.back(), '\n');
  EXPECT_EQ(logged.err.find('\r'), std::string::npos);
  const CliRun silent = run_cli(search);
  ASSERT_EQ(silent.status, 0) << silent.err;
  EXPECT_EQ(silent.err, "");
}

TEST(CliSearch, ExhaustiveAgreesOnTheSquare) {
  const json result = run_json({"search", dataset("square.xy"), "--points", "4", "--mu", "0.5", "--solver",
                                "exhaustive", "--json"});
  EXPECT_EQ(result.at("solver"), "exhaustive");
  EXPECT_EQ(result.at("elements"), json::array({0, 1, 2, 3}));
  EXPECT_NEAR(result.at("q1").get<double>(), kSqrt2 / 4, 1e-12);
}

// ----------------------------------------------------------------------------------- check

namespace {

// The square's four midpoints with mu 0.5 (Q1 = sqrt2/4, worked out above), and a force-closure
// set on the cube: one triangle on each face.
const std::vector<std::string> kSquareSet = {"--elements", "0,1,2,3", "--mu", "0.5"};
const std::vector<std::string> kCubeSet = {"--elements", "0,2,4,6,8,10", "--mu", "0.5", "--cone-edges", "4"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The check's JSON, with its exit status.
std::pair<int, json> run_check_json(const std::vector<std::string>& args) {
  const CliRun run = run_cli(with(args, {"--json"}));
  EXPECT_TRUE(run.err.empty()) << joined(args) << "\nerr: " << run.err;
  try {
    return {run.status, json::parse(run.out)};
  } catch (const std::exception& error) {
    ADD_FAILURE() << joined(args) << ": output is not one JSON object: " << error.what() << "\n" << run.out;
    return {run.status, json::object()};
  }
}

}  // namespace

TEST(CliCheck, AgreesWithTheKernelOnTheSquare) {
  const auto [status, result] = run_check_json(with({"check", dataset("square.xy")}, kSquareSet));
  EXPECT_EQ(status, 0);
  for (const char* key : {"claimed_q1", "kernel_q1", "lp_q1", "critical_distance", "disagreement", "tolerance",
                          "closure", "rays", "ipopt", "agrees", "verdict", "elements", "mu", "lambda"}) {
    EXPECT_TRUE(result.contains(key)) << key;
  }
  EXPECT_EQ(result.at("agrees"), true);
  EXPECT_EQ(result.at("claim_source"), "kernel");
  EXPECT_NEAR(result.at("claimed_q1").get<double>(), kSqrt2 / 4, 1e-12);
  EXPECT_NEAR(result.at("lp_q1").get<double>(), kSqrt2 / 4, 1e-12);
  EXPECT_NEAR(result.at("critical_distance").get<double>(), kSqrt2 / 4, 1e-12);
  EXPECT_LE(std::abs(result.at("disagreement").get<double>()), result.at("tolerance").get<double>());
  EXPECT_NEAR(result.at("tolerance").get<double>(), 1e-7 * kSqrt2 / 4, 1e-15);
  EXPECT_GE(result["rays"].at("count").get<int>(), result["rays"].at("random").get<int>());
  EXPECT_EQ(result["rays"].at("random"), 64);
  EXPECT_EQ(result["closure"].at("status"), "optimal");
  EXPECT_GT(result["closure"].at("s").get<double>(), 0.0);
  EXPECT_EQ(result["ipopt"].at("tol"), 1e-13);
  EXPECT_EQ(result.at("span_dimension"), 3);

  const CliRun text = run_cli(with({"check", dataset("square.xy")}, kSquareSet));
  EXPECT_EQ(text.status, 0) << text.err;
  for (const char* part : {"claimed Q1", "LP Q1", "r(u*)", "closure LP", "disagreement", "rays", "AGREE"}) {
    EXPECT_TRUE(contains(text.out, part)) << part << " missing from:\n" << text.out;
  }
}

TEST(CliCheck, CatchesAQ1OnePercentOffIn2DAnd3D) {
  for (const auto& set : {with({"check", dataset("square.xy")}, kSquareSet), with({"check", dataset("cube.off")}, kCubeSet)}) {
    const auto [status, kernel] = run_check_json(set);
    ASSERT_EQ(status, 0) << joined(set);
    const double q1 = kernel.at("kernel_q1").get<double>();
    ASSERT_GT(q1, 0.0);
    for (const double factor : {1.01, 0.99}) {
      const auto [wrong_status, wrong] = run_check_json(with(set, {"--q1", fmt_double(factor * q1)}));
      EXPECT_EQ(wrong_status, 1) << joined(set) << " x " << factor;
      EXPECT_EQ(wrong.at("agrees"), false);
      EXPECT_EQ(wrong.at("claim_source"), "given");
      EXPECT_NEAR(wrong.at("lp_q1").get<double>(), q1, 1e-9 * q1);
      EXPECT_NEAR(wrong.at("disagreement").get<double>(), (1 - factor) * q1, 1e-9 * q1);
      EXPECT_TRUE(contains(wrong.at("verdict").get<std::string>(), factor > 1 ? "too large" : "too small"))
          << wrong.at("verdict");
    }
    // The kernel's own value, given as a number, agrees.
    const auto [same_status, same] = run_check_json(with(set, {"--q1", fmt_double(q1)}));
    EXPECT_EQ(same_status, 0) << same.at("verdict");
  }
  // Text output says so too, and the exit status is 1.
  const CliRun text = run_cli(with({"check", dataset("square.xy")}, with(kSquareSet, {"--q1", "0.36"})));
  EXPECT_EQ(text.status, 1);
  EXPECT_TRUE(contains(text.out, "DISAGREE")) << text.out;
  EXPECT_TRUE(contains(text.out, "kernel Q1")) << text.out;
}

TEST(CliCheck, NotForceClosureSets) {
  // Frictionless midpoints of the square: a flat H around the origin. The pinwheel of quarter
  // points of the refined square: every torque negative, the origin outside H.
  const std::vector<std::vector<std::string>> sets = {
      {"check", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0"},
      {"check", dataset("square.xy"), "--refine", "1", "--elements", "0,2,4,6", "--mu", "0.3"},
      {"check", dataset("cube.off"), "--elements", "0,1", "--mu", "0.3"}};
  for (const auto& set : sets) {
    const auto [status, result] = run_check_json(set);
    EXPECT_EQ(status, 0) << joined(set) << ": " << result.value("verdict", "");
    EXPECT_EQ(result.at("kernel_force_closure"), false);
    EXPECT_EQ(result.at("lp_force_closure"), false);
    EXPECT_LT(result.at("lp_q1").get<double>(), 1e-12);
    // Any positive claim for them is wrong.
    const auto [wrong_status, wrong] = run_check_json(with(set, {"--q1", "0.01"}));
    EXPECT_EQ(wrong_status, 1) << joined(set);
    EXPECT_EQ(wrong.at("agrees"), false);
  }
  // The frictionless midpoints' wrenches span 2 of the 3 dimensions: no ray is needed.
  const auto [flat_status, flat] = run_check_json(sets.front());
  EXPECT_EQ(flat_status, 0);
  EXPECT_EQ(flat.at("span_dimension"), 2);
  EXPECT_EQ(flat["rays"].at("count"), 0);
  const CliRun text = run_cli(sets.front());
  EXPECT_TRUE(contains(text.out, "the wrenches span 2 of 3 dimensions")) << text.out;
  EXPECT_TRUE(contains(text.out, "no rays needed: H is flat")) << text.out;
}

TEST(CliCheck, ContactsFileIsCheckedLikeElements) {
  const std::string dir = temp_dir();
  write_text(dir + "/mid.csv", "x,y,nx,ny\n0.5,0,0,1\n1,0.5,-1,0\n0.5,1,0,-1\n0,0.5,1,0\n");
  const auto [status, result] =
      run_check_json({"check", dataset("square.xy"), "--contacts", dir + "/mid.csv", "--mu", "0.5"});
  EXPECT_EQ(status, 0);
  EXPECT_NEAR(result.at("lp_q1").get<double>(), kSqrt2 / 4, 1e-12);
  EXPECT_EQ(result.at("contacts_file"), dir + "/mid.csv");
}

TEST(CliCheck, BadUsageIsOneLineAndExitTwo) {
  const std::string square = dataset("square.xy");
  expect_usage_error({"check", square}, {"--elements", "--contacts"});
  expect_usage_error({"check", square, "--elements", "0,1", "--contacts", "x.csv"}, {"--elements", "--contacts"});
  expect_usage_error({"check", square, "--elements", "0,1,9"}, {"--elements", "9"});
  expect_usage_error({"check", square, "--elements", "0,1,2,3", "--q1", "-0.1"}, {"--q1", "-0.1"});
  expect_usage_error({"check", square, "--elements", "0,1,2,3", "--q1", "abc"}, {"--q1"});
  expect_usage_error({"check", square, "--elements", "0,1,2,3", "--q1", "nan"}, {"--q1"});
  expect_usage_error({"check", square, "--elements", "0,1,2,3", "--mu", "-1"}, {"mu"});
  expect_usage_error({"check"}, {"MODEL"});
  expect_usage_error({"check", temp_dir() + "/none.xy", "--elements", "0"}, {"none.xy"});
}

TEST(CliVerify, EvaluateReportsTheCheck) {
  const json result = run_json(with({"evaluate", dataset("cube.off")}, with(kCubeSet, {"--verify", "--json"})));
  ASSERT_TRUE(result.contains("verify"));
  const json& verify = result.at("verify");
  EXPECT_EQ(verify.at("agrees"), true);
  EXPECT_EQ(verify.at("claimed_q1"), result.at("q1"));
  EXPECT_NEAR(verify.at("lp_q1").get<double>(), result.at("q1").get<double>(), 1e-9 * result.at("q1").get<double>());
  const CliRun text = run_cli(with({"evaluate", dataset("square.xy")}, with(kSquareSet, {"--verify"})));
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "Q2")) << text.out;
  EXPECT_TRUE(contains(text.out, "LP check")) << text.out;
  EXPECT_TRUE(contains(text.out, "AGREE")) << text.out;
  // Without --verify, no check.
  EXPECT_FALSE(run_json(with({"evaluate", dataset("square.xy")}, with(kSquareSet, {"--json"}))).contains("verify"));
}

TEST(CliVerify, SearchReportsTheCheckOfItsResult) {
  const json result = run_json({"search", dataset("lshape.xy"), "--refine", "1", "--points", "4", "--mu", "0.3",
                                "--max-visited", "20", "--verify", "--json"});
  ASSERT_TRUE(result.contains("verify"));
  EXPECT_EQ(result["verify"].at("agrees"), true);
  EXPECT_EQ(result["verify"].at("claimed_q1"), result.at("q1"));
  const CliRun text = run_cli({"search", dataset("square.xy"), "--points", "4", "--mu", "0.5", "--verify"});
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "AGREE")) << text.out;
}

// ----------------------------------------------------------------- the program as a process

TEST(CliProcess, ExitCodesOfTheRealProgram) {
  const CliRun help = run_cli_process({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(contains(help.out, "search"));

  const CliRun ok = run_cli_process({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--json"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NEAR(json::parse(ok.out).at("q1").get<double>(), kSqrt2 / 4, 1e-12);

  const std::string missing = temp_dir() + "/missing.off";
  const CliRun bad = run_cli_process({"info", missing});
  expect_usage_error(bad, {missing}, "process: missing file");

  const CliRun usage = run_cli_process({"evaluate", dataset("square.xy")});
  expect_usage_error(usage, {"--elements"}, "process: no elements");

  // The LP check: 0 when it agrees, 1 when the value checked is wrong.
  EXPECT_EQ(run_cli_process({"check", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5"}).status, 0);
  EXPECT_EQ(run_cli_process({"check", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--q1", "0.36"})
                .status,
            1);
}

TEST(CliProcess, MalformedFilesNeverCrash) {
  const std::string dir = temp_dir();
  // Deterministic garbage, and some near-misses of each format.
  std::string garbage;
  unsigned state = 12345;
  for (int i = 0; i < 2000; ++i) {
    state = state * 1103515245u + 12345u;
    garbage.push_back(static_cast<char>(state >> 24));
  }
  const std::vector<std::pair<std::string, std::string>> files = {
      {"garbage.stl", garbage},
      {"garbage.ply", garbage},
      {"garbage.off", garbage},
      {"garbage.obj", garbage},
      {"garbage.xy", garbage},
      {"garbage.om", garbage},
      {"header.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float "
                     "y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"},
      {"counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n"},
      {"solid.stl", "solid\n"},
      {"binary-nan.stl", [] {
         std::string bytes(80, ' ');
         const std::uint32_t count = 4;
         bytes.append(reinterpret_cast<const char*>(&count), 4);
         const float nan = std::nanf("");
         for (int f = 0; f < 4; ++f) {
           for (int k = 0; k < 12; ++k) bytes.append(reinterpret_cast<const char*>(&nan), 4);
           bytes.append(2, '\0');
         }
         return bytes;
       }()},
  };
  for (const auto& [name, text] : files) {
    write_text(dir + "/" + name, text);
    const CliRun run = run_cli_process({"info", dir + "/" + name});
    expect_usage_error(run, {dir + "/" + name}, "process: " + name);
  }
}

// --kernel fast (the default) and --kernel hull give the same result to 1e-9, and say which ran.
TEST(Cli, KernelChoiceGivesTheSameQualityAndIsPrinted) {
  for (const std::string command : {"evaluate", "search"}) {
    std::vector<std::string> args = {command, dataset("pawn-312.off"), "--mu", "0.3", "--json"};
    if (command == "evaluate") {
      args.insert(args.end(), {"--elements", "3,40,77,150,201,260"});
    } else {
      args.insert(args.end(), {"--points", "5", "--max-visited", "40"});
    }
    const json fast = run_json(args);
    args.insert(args.end(), {"--kernel", "hull"});
    const json hull = run_json(args);
    EXPECT_EQ(fast["kernel"], "fast");
    EXPECT_EQ(hull["kernel"], "hull");
    EXPECT_NEAR(fast["q1"].get<double>(), hull["q1"].get<double>(), 1e-9 * hull["q1"].get<double>()) << command;
    EXPECT_GT(hull["q1"].get<double>(), 0.0) << command;
    EXPECT_EQ(fast["elements"], hull["elements"]) << command;
  }
  expect_usage_error({"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--kernel", "qhull"},
                     {"kernel", "qhull", "fast or hull"});
}

// Every result gives each chosen contact's pose (point, inward normal, element); --contacts-out
// writes them in the --contacts format, which evaluates to the same quality.
TEST(CliResults, ContactPosesInEveryResultAndAsCsv) {
  const std::string dir = temp_dir();
  const std::string csv = dir + "/chosen.csv";
  const CliRun written = run_cli({"search", dataset("pawn-312.off"), "--points", "5", "--mu", "0.2", "--max-visited",
                                  "40", "--contacts-out", csv, "--json"});
  ASSERT_EQ(written.status, 0) << written.err;
  // The file is named on standard error (issue 22.3), the JSON alone on standard output.
  EXPECT_EQ(written.err, "wrote " + csv + ": 5 contacts as x,y,z,nx,ny,nz\n");
  const json search = json::parse(written.out);
  ASSERT_EQ(search.at("contacts").size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const json& contact = search["contacts"][i];
    EXPECT_EQ(contact.at("element"), search["elements"][i]);
    EXPECT_EQ(contact.at("point").size(), 3u);
    double length = 0;
    for (const auto& c : contact.at("normal")) length += c.get<double>() * c.get<double>();
    EXPECT_NEAR(length, 1.0, 1e-12);
  }
  for (const auto& run : search.at("runs")) EXPECT_EQ(run.at("contacts").size(), 5u);
  const json again = run_json({"evaluate", dataset("pawn-312.off"), "--contacts", csv, "--mu", "0.2", "--json"});
  EXPECT_EQ(again.at("q1"), search.at("q1"));
  EXPECT_EQ(again.at("contacts_file"), csv);
  EXPECT_EQ(again.at("contacts")[2].at("point"), search.at("contacts")[2].at("point"));
  const json by_ids = run_json({"evaluate", dataset("square.xy"), "--elements", "0,2", "--json"});
  EXPECT_EQ(by_ids.at("contacts")[1], (json{{"element", 2}, {"point", {0.5, 1.0}}, {"normal", {0.0, -1.0}}}));
  const CliRun text = run_cli({"evaluate", dataset("square.xy"), "--elements", "0,2"});
  EXPECT_TRUE(contains(text.out, "      2  (0.5, 1)")) << text.out;
}

// For every registered solver, the JSON of a search is the same on 1 and 2 threads apart from
// timings (and the thread count itself): issue 3's promise, kept by every solver.
TEST(CliSearch, JsonIndependentOfTheThreadCountForEverySolver) {
  for (const auto& entry : holdfast::solver_registry()) {
    std::vector<json> runs;
    for (const char* threads : {"1", "2"}) {
      std::vector<std::string> args = {"search", dataset("lshape.xy"), "--refine", "1", "--points", "4", "--mu",
                                       "0.2", "--solver", entry.id, "--threads", threads, "--seed", "3", "--json"};
      runs.push_back(run_json(args));
      drop_seconds(runs.back());
      runs.back().erase("threads");
    }
    EXPECT_EQ(runs[0], runs[1]) << entry.id;
    EXPECT_EQ(runs[0].at("solver"), entry.id);
  }
}

// --------------------------------------------------------------------------- interruption

namespace {

// A forced end after `signals`: exit status 3, `says` as the one line on standard error, nothing
// on standard output. Returned for its timing.
Interrupted expect_forced_end(const std::vector<std::string>& args, const std::vector<SignalAt>& signals,
                              const std::string& says) {
  const Interrupted run = signal_run(args, signals);
  EXPECT_TRUE(run.exited) << "killed instead of a forced end\n" << run.err;
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_EQ(run.err, "holdfast: forced end: " + says + "; nothing more is written\n");
  EXPECT_TRUE(run.out.empty()) << run.out;
  return run;
}

}  // namespace

// SPEC 5: SIGINT and SIGTERM stop a search at its next step; the best set so far is printed
// with status "cancelled", and the exit status is 130 or 143. Both searches below would run
// for minutes (every element of the pawn from three starts on the hull kernel, unpruned;
// C(312, 7) = 4.6e13 subsets).
TEST(CliProcess, InterruptedSearchPrintsTheBestSoFarAndSaysSo) {
  struct Case {
    int signal_number;
    int expected_status;
    std::vector<std::string> args;
  };
  // The hull kernel without pruning: the pruned fast search would finish in about a second.
  const std::vector<std::string> swap = {"search", dataset("pawn-1248.off"), "--points", "7", "--kernel", "hull",
                                         "--no-prune", "--json"};
  const std::vector<std::string> exhaustive = {"search", dataset("pawn-312.off"), "--points", "7", "--solver",
                                               "exhaustive", "--max-subsets", "100000000000000", "--json"};
  for (const Case& c : {Case{SIGINT, 130, swap}, Case{SIGTERM, 143, swap}, Case{SIGTERM, 143, exhaustive},
                        Case{SIGINT, 130, exhaustive}}) {
    const std::string what = joined(c.args) + " with signal " + std::to_string(c.signal_number);
    const Interrupted run = interrupt_run(c.args, c.signal_number, 1.0);
    ASSERT_TRUE(run.exited) << what << ": ended by the signal instead of handling it\n" << run.err;
    EXPECT_EQ(run.status, c.expected_status) << what << "\n" << run.err;
    json result;
    ASSERT_NO_THROW(result = json::parse(run.out)) << what << "\n" << run.out;
    EXPECT_EQ(result.at("status"), "cancelled") << what;
    EXPECT_EQ(result.at("elements").size(), 7u) << what;
    EXPECT_GE(result.at("evaluations").get<long long>(), 1) << what;
    const std::string name = c.signal_number == SIGINT ? "SIGINT" : "SIGTERM";
    EXPECT_EQ(run.err, "holdfast: search interrupted by " + name +
                           ": the best set so far is printed, with status cancelled\n")
        << what;
  }
  // A search that is not interrupted still exits 0 (the handler leaves no trace).
  const CliRun finished = run_cli_process({"search", dataset("square.xy"), "--points", "3", "--json"});
  EXPECT_EQ(finished.status, 0) << finished.err;
  EXPECT_NE(json::parse(finished.out).at("status"), "cancelled");
}

// Issue 22.1: GNU timeout sends its signal to the program and then to the program's process
// group, so a second one arrives at once; a double Ctrl-C does the same. The second signal must not
// kill the program before it writes the best result so far. Searches, sweeps and recommend each
// run for minutes uninterrupted (the hull kernel, unpruned).
TEST(CliProcess, ASecondSignalAtOnceStillWritesTheResult) {
  const std::vector<std::string> anneal = {"search", dataset("pawn-1248.off"), "--points", "7", "--mu", "0.5",
                                           "--solver", "anneal", "--kernel", "hull", "--max-evaluations",
                                           "100000000", "--json"};
  const std::vector<std::string> swap = {"search", dataset("pawn-1248.off"), "--points", "7", "--kernel", "hull",
                                         "--no-prune", "--json"};
  struct Case {
    std::vector<std::string> args;
    int signal_number;
  };
  for (const Case& c : {Case{anneal, SIGTERM}, Case{swap, SIGTERM}, Case{anneal, SIGINT}, Case{anneal, SIGTERM}}) {
    const std::string name = c.signal_number == SIGINT ? "SIGINT" : "SIGTERM";
    const std::string what = joined(c.args) + ", " + name + " to the program then to its group";
    const Interrupted run = signal_run(c.args, {{c.signal_number, 0.5}, {c.signal_number, 0.0, true}});
    ASSERT_TRUE(run.exited) << what << ": killed by the second signal\n" << run.err;
    EXPECT_EQ(run.status, 128 + c.signal_number) << what << "\n" << run.err;
    json result;
    ASSERT_NO_THROW(result = json::parse(run.out)) << what << ": not one whole JSON object\n" << run.out;
    EXPECT_TRUE(result.at("q1").is_number()) << what;
    EXPECT_EQ(result.at("elements").size(), 7u) << what;
    EXPECT_EQ(result.at("status"), "cancelled") << what;
    EXPECT_EQ(run.err, "holdfast: search interrupted by " + name +
                           ": the best set so far is printed, with status cancelled\n")
        << what;
  }

  // Recommend and sweep use the same guard: their results too survive the second signal.
  const std::string dir = temp_dir();
  const Interrupted recommend = signal_run(
      {"recommend", dataset("pawn-1248.off"), "--target", "10", "--points", "7-9", "--solver", "swap:prune=false",
       "--kernel", "hull", "--json"},
      {{SIGTERM, 0.5}, {SIGTERM, 0.0, true}});
  ASSERT_TRUE(recommend.exited) << "recommend killed by the second signal\n" << recommend.err;
  EXPECT_EQ(recommend.status, 143) << recommend.err;
  EXPECT_NO_THROW(EXPECT_EQ(json::parse(recommend.out).at("command"), "recommend")) << recommend.out;
  EXPECT_EQ(recommend.err, "holdfast: recommend interrupted by SIGTERM\n");
  const Interrupted sweep = signal_run({"sweep", "--model", dataset("pawn-1248.off"), "--solver", "swap:prune=false",
                                        "--kernel", "hull", "--points", "7", "--output", dir + "/sweep", "--quiet"},
                                       {{SIGINT, 0.5}, {SIGINT, 0.0, true}});
  ASSERT_TRUE(sweep.exited) << "sweep killed by the second signal\n" << sweep.err;
  EXPECT_EQ(sweep.status, 130) << sweep.err;
  EXPECT_TRUE(contains(sweep.err, "holdfast: sweep interrupted by SIGINT: 0 of 1 runs recorded")) << sweep.err;
  EXPECT_TRUE(contains(sweep.out, "wrote " + dir + "/sweep/runs.csv")) << sweep.out;
  EXPECT_EQ(json::parse(holdfast::test::read_text(dir + "/sweep/experiment.json")).at("status"), "interrupted");
}

// Issue 22.1: work that never reaches a check (here the model's read, from a pipe that never
// delivers) still ends: 5 s after the second signal, or at once on a third, with one line and exit
// status 3, nothing on standard output.
TEST(CliProcess, AForcedEndSaysSoAndExits3) {
  const std::string dir = temp_dir();
  const std::string pipe = dir + "/never.xy";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  // Held open for writing, so that the program's open succeeds and its read waits.
  const int writer = open(pipe.c_str(), O_RDWR);
  ASSERT_GE(writer, 0);
  const std::vector<std::string> args = {"search", pipe, "--points", "3", "--json"};

  const Interrupted grace = expect_forced_end(args, {{SIGTERM, 0.2}, {SIGTERM, 0.2, true}},
                                              "the interrupted command did not stop within 5 s of the second signal");
  EXPECT_GE(grace.seconds_after_last_signal, 4.9);
  EXPECT_LT(grace.seconds_after_last_signal, 15.0);

  const Interrupted third = expect_forced_end(args, {{SIGINT, 0.2}, {SIGINT, 0.2}, {SIGINT, 0.2, true}},
                                              "a third signal came before the interrupted command could stop");
  EXPECT_LT(third.seconds_after_last_signal, 4.0);
  close(writer);
}

// Issue 10.9: a set too small for force closure says why, in the text and the JSON.
TEST(CliUsability, TooFewContactsForForceClosureGetAHint) {
  const CliRun text = run_cli({"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--mu", "0"});
  EXPECT_TRUE(contains(text.out, "hint           force closure needs at least 4 frictionless contacts on a 2D object; "
                                 "this set has 3"))
      << text.out;
  const json cube = run_json({"search", dataset("cube.off"), "--points", "2", "--mu", "0.3", "--json"});
  EXPECT_EQ(cube.at("force_closure"), false);
  EXPECT_EQ(cube.at("hint"), "force closure needs at least 3 frictional contacts on a 3D object; this set has 2");
  // Enough contacts: no hint, force closure or not.
  EXPECT_FALSE(run_json({"evaluate", dataset("square.xy"), "--elements", "0,1", "--json"}).contains("hint"));
  EXPECT_FALSE(contains(run_cli({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0"}).out, "hint"));
}

// Issue 10.7 and 10.15: the per-start lines show the measure the search ranked by; counts agree
// with their nouns.
TEST(CliUsability, StartLinesShowTheRankedMeasureAndCountsReadWell) {
  const CliRun q2 = run_cli({"search", dataset("square.xy"), "--points", "4", "--measure", "q2", "--mu", "0.5"});
  EXPECT_TRUE(contains(q2.out, "  start closest   element 0      Q2 ")) << q2.out;
  EXPECT_FALSE(contains(q2.out, "      Q1 ")) << q2.out;
  // Under --measure task, the task factor: the best start has the largest.
  const CliRun task = run_cli({"search", dataset("pawn-312.off"), "--points", "7", "--mu", "0.1", "--max-visited",
                               "60", "--gravity", "0,0,-1", "--measure", "task", "--json"});
  ASSERT_EQ(task.status, 0) << task.err;
  const json searched = json::parse(task.out);
  ASSERT_EQ(searched.at("runs").size(), 3u);  // closest, furthest, random
  const CliRun task_text = run_cli({"search", dataset("pawn-312.off"), "--points", "7", "--mu", "0.1", "--max-visited",
                                    "60", "--gravity", "0,0,-1", "--measure", "task"});
  for (const auto& run : searched.at("runs")) {
    EXPECT_TRUE(contains(task_text.out, fmt::format("task factor {:.10g}", run.at("task_factor").get<double>())))
        << task_text.out;
    EXPECT_LE(run.at("task_factor").get<double>(), searched.at("task_factor").get<double>());
  }
  const CliRun q1 = run_cli({"search", dataset("square.xy"), "--points", "1", "--refine", "1"});
  EXPECT_TRUE(contains(q1.out, "swap for 1 point, measure q1, 8 candidates")) << q1.out;
  EXPECT_TRUE(contains(q1.out, "refined 1 time)")) << q1.out;
}

// Issue 10.2: evaluate --sets gives, per line, what evaluate gives for that set alone, in CSV or
// JSON Lines; a bad line is refused by file and line before any row is written.
TEST(CliUsability, BatchEvaluationMatchesOneByOne) {
  const std::string dir = temp_dir();
  {
    std::ofstream contacts(dir + "/corners.csv");
    contacts << "0.5,0,0,1\n0.5,1,0,-1\n0,0.5,1,0\n1,0.5,-1,0\n";
    std::ofstream sets(dir + "/sets.txt");
    sets << "0,1,2,3\n# a comment\n0 2\n1,3,2\ncorners.csv\n";
  }
  const CliRun csv = run_cli({"evaluate", dataset("square.xy"), "--sets", dir + "/sets.txt", "--mu", "0.5"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header, "set,line,elements,contacts_file,contact_count,q1,q2,q3,signed_q1,force_closure");
  const std::vector<std::vector<std::string>> one_by_one = {
      {"--elements", "0,1,2,3"}, {"--elements", "0,2"}, {"--elements", "1,3,2"}, {"--contacts", dir + "/corners.csv"}};
  const json rows = [&] {
    json all = json::array();
    std::istringstream jsonl(
        run_cli({"evaluate", dataset("square.xy"), "--sets", dir + "/sets.txt", "--mu", "0.5", "--json"}).out);
    std::string line;
    while (std::getline(jsonl, line)) all.push_back(json::parse(line));
    return all;
  }();
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < one_by_one.size(); ++i) {
    ASSERT_TRUE(std::getline(lines, row)) << i;
    std::vector<std::string> args = {"evaluate", dataset("square.xy"), "--mu", "0.5", "--json"};
    args.insert(args.end(), one_by_one[i].begin(), one_by_one[i].end());
    const json alone = run_json(args);
    EXPECT_EQ(rows[i].at("q1"), alone.at("q1")) << i;
    EXPECT_EQ(rows[i].at("q2"), alone.at("q2")) << i;
    EXPECT_EQ(rows[i].at("force_closure"), alone.at("force_closure")) << i;
    EXPECT_TRUE(contains(row, fmt::format("{:.17g}", alone.at("q1").get<double>()))) << row;
  }
  EXPECT_EQ(rows[1].at("line"), 3);  // the comment line counts
  EXPECT_EQ(rows[3].at("contacts_file"), "corners.csv");
  {
    std::ofstream bad(dir + "/bad.txt");
    bad << "0,1\n0,9\n";
  }
  const CliRun refused = run_cli({"evaluate", dataset("square.xy"), "--sets", dir + "/bad.txt"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(refused.out.empty()) << refused.out;
  EXPECT_TRUE(contains(refused.err, dir + "/bad.txt:2: element 9 is out of range")) << refused.err;
}

// SPEC and issue 10.12: info on an open mesh says what is wrong and where (closed false, exit
// 0); the commands that need a closed model refuse it. A cube without its top face (2 triangles
// removed) has the 4 edges of the hole as boundary edges.
TEST(CliUsability, InfoReportsAnOpenMesh) {
  const std::string path = temp_dir() + "/open-box.off";
  holdfast::test::write_text(path,
                             "OFF\n8 10 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
                             "3 0 2 1\n3 0 3 2\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n"
                             "3 3 4 7\n");
  const CliRun text = run_cli({"info", path});
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "closed          no: 4 boundary edges and 0 non-manifold edges")) << text.out;
  const json info = run_json({"info", path, "--json"});
  EXPECT_EQ(info.at("closed"), false);
  EXPECT_EQ(info.at("boundary_edges"), 4);
  EXPECT_EQ(info.at("elements"), 10);
  EXPECT_EQ(info.at("vertices"), 8);
  EXPECT_NEAR(info.at("surface_area").get<double>(), 20.0, 1e-12);
  const CliRun refused = run_cli({"evaluate", path, "--elements", "0,1"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "the mesh is not closed")) << refused.err;
  // A closed model's text lists its perimeter or surface area and its bounding box, labels whole.
  const CliRun closed = run_cli({"info", dataset("pawn-312.off")});
  EXPECT_TRUE(contains(closed.out, "surface area    ")) << closed.out;
  EXPECT_TRUE(contains(closed.out, "bounding box    (-1, -1, 0) to (1, 1, 2.18)")) << closed.out;
  EXPECT_TRUE(contains(closed.out, "triangle area   ")) << closed.out;
}

// Issue 10.15: the text output stays within 80 columns where it wraps (the contacts line).
TEST(CliUsability, ContactsLineWrapsAt80Columns) {
  const CliRun run = run_cli({"evaluate", dataset("pawn-312.off"), "--elements", "1,2,3", "--torque-origin",
                              "0.125,0.25,0.375", "--lambda", "0.75"});
  std::istringstream lines(run.out);
  std::string line;
  bool wrapped = false;
  while (std::getline(lines, line)) {
    if (line.rfind("contacts are", 0) == 0 || line.rfind("               ", 0) == 0) {
      EXPECT_LE(line.size(), 80u) << line;
      wrapped = wrapped || line.rfind("               ", 0) == 0;
    }
  }
  EXPECT_TRUE(wrapped) << run.out;
}

// The paper states its neighbourhood for the 2D examples too: a search on a contour takes
// --neighborhood, says it changes nothing, and chooses what it chooses without it.
TEST(CliSearch, NeighborhoodOnAContourIsAcceptedAndSaidToChangeNothing) {
  const std::string square = holdfast::test::dataset("lshape.xy");
  const CliRun plain = run_cli({"search", square, "--points", "4", "--json", "--quiet"});
  for (const char* neighborhood : {"standard", "extended"}) {
    const CliRun given = run_cli({"search", square, "--points", "4", "--neighborhood", neighborhood, "--json", "--quiet"});
    ASSERT_EQ(given.status, 0) << given.err;
    EXPECT_NE(given.err.find("holdfast: note: --neighborhood changes nothing on a contour"), std::string::npos) << given.err;
    const auto a = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(given.out);
    EXPECT_EQ(a["elements"], b["elements"]);
    EXPECT_EQ(a["q1"], b["q1"]);
    EXPECT_EQ(b["notes"].size(), 1u);
  }
  EXPECT_TRUE(plain.err.empty()) << plain.err;
}
