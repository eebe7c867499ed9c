// The benchmark harness (src/harness/): configs refused by name, the run log of a smoke sweep,
// results independent of the job count, shards merged equal to the unsharded sweep, resume after
// a SIGKILL, interruption by SIGTERM and SIGINT, error rows, warm starts, regression checks and
// recommend.
#include "test_support.h"

#include <harness/config_file.h>
#include <harness/csv.h>
#include <harness/number_list.h>
#include <harness/run_log.h>
#include <harness/run_plan.h>
#include <harness/run_row.h>
#include <harness/sweep.h>
#include <harness/sweep_spec.h>

#include <holdfast/errors.h>
#include <holdfast/problem.h>
#include <holdfast/settings.h>
#include <holdfast/solver.h>
#include <holdfast/text_parsing.h>
#include <registry.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace holdfast::test;
using namespace holdfast::harness;

const std::string kSource = fs::path(HOLDFAST_DATASETS_DIR).parent_path().string();

std::string source_path(const std::string& relative) { return (fs::path(kSource) / relative).string(); }

// The rows of a run log, by run id.
std::map<std::string, RunRow> rows_by_id(const std::string& dir) {
  std::map<std::string, RunRow> rows;
  for (auto& row : read_run_log(dir).rows) {
    EXPECT_TRUE(rows.emplace(row.run_id, row).second) << "run " << row.run_id << " twice in " << dir;
  }
  return rows;
}

// `text` with the value of every "seconds" key replaced by 0.
std::string untimed(const std::string& text) {
  static const std::regex seconds(R"("seconds":[-+0-9.eE]+)");
  return std::regex_replace(text, seconds, R"("seconds":0)");
}

// Every row of `a` the same as that of `b` apart from timings, and the same run ids.
void expect_same_rows(const std::string& a, const std::string& b) {
  const auto rows_a = rows_by_id(a), rows_b = rows_by_id(b);
  ASSERT_EQ(rows_a.size(), rows_b.size()) << a << " vs " << b;
  for (const auto& [id, row] : rows_a) {
    const auto it = rows_b.find(id);
    ASSERT_NE(it, rows_b.end()) << "run " << id << " of " << a << " missing from " << b;
    std::string difference;
    EXPECT_TRUE(same_apart_from_timings(row, it->second, &difference)) << "run " << id << " differs in " << difference;
  }
  // And the files themselves, byte for byte once every "seconds" is blanked out.
  for (const std::string file : {"/runs.jsonl", "/traces.jsonl"}) {
    EXPECT_EQ(untimed(read_text(a + file)), untimed(read_text(b + file))) << file;
  }
  // The traces too, apart from their seconds.
  const RunLog log_a = read_run_log(a), log_b = read_run_log(b);
  ASSERT_EQ(log_a.traces.size(), log_b.traces.size());
  for (const auto& [id, trace] : log_a.traces) {
    expect_same_trace(trace, log_b.traces.at(id), "trace of " + id);
  }
}

// A sweep by flags alone over small models, 2D and 3D, several solvers, m, mu and seeds.
std::vector<std::string> small_sweep(const std::string& output) {
  return {"sweep",    "--model", dataset("square.xy"), "--model", dataset("lshape.xy"), "--model",
          dataset("octahedron.off"), "--solver", "swap", "--solver", "rnd=swap:sampling=random", "--solver",
          "exhaustive", "--points", "3-4", "--mu", "0.1,0.3", "--seeds", "2", "--quiet", "--output", output};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// --- number lists and CSV --------------------------------------------------------------------

TEST(HarnessNumberList, RangesStepsAndRoundedRealSteps) {
  EXPECT_EQ(parse_integer_list("4-11"), (std::vector<long long>{4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(parse_integer_list("3,5,8-10"), (std::vector<long long>{3, 5, 8, 9, 10}));
  EXPECT_EQ(parse_integer_list("1-9:2"), (std::vector<long long>{1, 3, 5, 7, 9}));
  const std::vector<double> mu = parse_number_list("0.05-0.25:0.05");
  ASSERT_EQ(mu.size(), 5u);
  EXPECT_EQ(mu.back(), 0.25);  // exactly: rounded to 12 significant digits
  EXPECT_EQ(mu[2], 0.15);
  EXPECT_THROW(parse_integer_list("3,3"), std::invalid_argument);
  EXPECT_THROW(parse_integer_list("5-3"), std::invalid_argument);
  EXPECT_THROW(parse_number_list("0.1-0.3"), std::invalid_argument);  // a real range needs a step
  EXPECT_THROW(parse_integer_list("-1"), std::invalid_argument);
}

TEST(HarnessCsv, QuotedFieldsRoundTripAndATornLastLineIsDropped) {
  const std::vector<std::string> fields = {"plain", "a,b", "say \"hi\"", ""};
  bool torn = false;
  const auto records = parse_csv(csv_line(fields) + "x,y", "t.csv", &torn);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].fields, fields);
  EXPECT_TRUE(torn);
}

// --- configs ---------------------------------------------------------------------------------

struct BadConfig {
  std::string text;
  long line;
  std::string field;    // the field the message names
  std::string problem;  // and a part of what it says
};

TEST(HarnessConfig, EveryBadFieldIsRefusedWithFileLineAndName) {
  const std::string model = "[[model]]\npath = \"" + dataset("square.xy") + "\"\n";
  const std::string swap = "[[solver]]\nid = \"swap\"\n";
  const std::vector<BadConfig> cases = {
      {"points = [3]\nmuu = 0.1\n" + model + swap, 2, "muu", "unknown field"},
      {"points = [3]\nmu = \"lots\"\n" + model + swap, 2, "mu", "lots"},
      {"points = [3]\nmu = true\n" + model + swap, 2, "mu", "'true' is not a number"},
      {"points = [3, 3]\n" + model + swap, 1, "points", "twice"},
      {"points = [0]\n" + model + swap, 1, "points", "from 1"},
      {"points = [3]\nseeds = 0\n" + model + swap, 2, "seeds", "seed count"},
      {"points = [3]\nthreads = -2\n" + model + swap, 2, "threads", "from 0"},
      {"points = [3]\nwarm-start = \"yes\"\n" + model + swap, 2, "warm-start", "true or false"},
      {"points = [3]\nkernel = \"slow\"\n" + model + swap, 2, "kernel", "slow"},
      {"points = [3]\ncone-norm = \"unit\"\n" + model + swap, 2, "cone-norm", "unit"},
      {"points = [3]\nlimits = { max-visits = 3 }\n" + model + swap, 2, "limits.max-visits", "unknown field"},
      {"points = [3]\nlimits = { time-limit = -1 }\n" + model + swap, 2, "limits.time-limit", ""},
      {"points = [3]\n[[model]]\nrefine = 1\n" + swap, 2, "model[1]", "no path"},
      {"points = [3]\n[[model]]\npath = \"no-such-model.xy\"\n" + swap, 3, "model[1].path", "no-such-model.xy"},
      {"points = [3]\n" + model + "colour = 1\n" + swap, 4, "model[1].colour", "unknown field"},
      {"points = [3]\n" + model + "points = [50]\n" + swap, 4, "points", "exceeds the 4 elements"},
      {"points = [3]\n" + model + "[[solver]]\nid = \"annealing\"\n", 5, "solver[1].id", "annealing"},
      {"points = [3]\n" + model + "[[solver]]\nid = \"swap\"\nsettings = { sampling = \"bogus\" }\n", 6,
       "solver[1].settings.sampling", "bogus"},
      {"points = [3]\n" + model + "[[solver]]\nid = \"swap\"\nsettings = { colour = \"red\" }\n", 6,
       "solver[1].settings.colour", "colour"},
      {"points = [3]\n" + model + "[[solver]]\nid = \"exhaustive\"\nlimits = { max-visited = 5 }\n", 6,
       "solver[1].limits.max-visited", "does not apply"},
      {"points = [3]\n" + model + "[[solver]]\nid = \"exhaustive\"\nwarm-start = true\n", 6, "solver[1].warm-start",
       "exhaustive"},
      {"points = [3]\n" + model + swap + swap, 6, "solver[2].label", "also that of"},
      {"points = [3\n" + model + swap, 2, "", "array"},
  };
  const std::string dir = temp_dir();
  for (const auto& bad : cases) {
    const std::string path = dir + "/bad.toml";
    write_text(path, bad.text);
    const auto caught = holdfast::test::input_error([&] {
      SweepSpec spec = read_sweep_config(path, holdfast::solver_registry());
      validate(spec, holdfast::solver_registry());
      plan_runs(spec, holdfast::solver_registry());
    });
    ASSERT_TRUE(caught.thrown) << bad.text;
    EXPECT_EQ(caught.file, path) << bad.text;
    EXPECT_EQ(caught.line, bad.line) << caught.message;
    EXPECT_TRUE(contains(caught.message, bad.field)) << caught.message;
    EXPECT_TRUE(contains(caught.message, bad.problem)) << caught.message;
  }
}

TEST(HarnessConfig, ARefusedConfigIsExitStatusTwoWithOneLineAndNoRunLog) {
  const std::string dir = temp_dir();
  write_text(dir + "/bad.toml", "points = [3]\n[[model]]\npath = \"" + dataset("square.xy") +
                                    "\"\n[[solver]]\nid = \"swap\"\nsettings = { starts = \"nowhere\" }\n");
  const auto run = run_cli({"sweep", dir + "/bad.toml", "--output", dir + "/out"});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, dir + "/bad.toml:6: solver[1].settings.starts")) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(dir + "/out/runs.csv"));
}

TEST(HarnessConfig, BadFlagsAreRefusedByName) {
  const std::string out = temp_dir() + "/out";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--points", "3-x"}, "--points"},
      {{"--mu", "0.1,0.1"}, "--mu"},
      {{"--solver", "nosuch"}, "nosuch"},
      {{"--solver", "swap:sampling=sideways"}, "sideways"},
      {{"--shard", "4/3"}, "shard"},
      {{"--jobs", "-1"}, "--jobs"},
  };
  for (const auto& [flags, named] : cases) {
    std::vector<std::string> args = {"sweep", "--model", dataset("square.xy"), "--points", "3", "--output", out};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto run = run_cli(args);
    EXPECT_EQ(run.status, 2) << flags.front() << ": " << run.err;
    EXPECT_TRUE(contains(run.err, named)) << run.err;
  }
  EXPECT_FALSE(fs::exists(out + "/runs.csv"));
  // A model that cannot be read is refused before any run, naming its file and line.
  const std::string bad_model = temp_dir() + "/bad.xy";
  write_text(bad_model, "0 0\n1 0\n1 x\n0 1\n");
  const auto refused = run_cli({"sweep", "--model", dataset("square.xy"), "--model", bad_model, "--points", "3",
                                "--output", out});
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, bad_model + ":3")) << refused.err;
  EXPECT_FALSE(fs::exists(out + "/runs.csv"));
}

// A dataset of many scans, one of them corrupt: --skip-unreadable runs the others, naming the
// file that was left out on standard error and in experiment.json; with no model readable it is
// refused as without the flag.
TEST(HarnessCli, SkipUnreadableRunsTheModelsThatCanBeRead) {
  const std::string dir = temp_dir();
  const std::string bad_model = dir + "/bad.xy";
  write_text(bad_model, "0 0\n1 0\n1 x\n0 1\n");
  const std::string out = dir + "/out";
  const auto run = run_cli({"sweep", "--model", dataset("square.xy"), "--model", bad_model, "--points", "3", "--mu",
                            "0.5", "--solver", "exhaustive", "--skip-unreadable", "--output", out, "--quiet"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "holdfast: sweep: skipped, cannot be read: " + bad_model + ":3")) << run.err;
  const RunLog log = read_run_log(out);
  ASSERT_EQ(log.experiment["unreadable_models"].size(), 1u) << log.experiment.dump();
  EXPECT_TRUE(contains(log.experiment["unreadable_models"][0].get<std::string>(), bad_model + ":3"));
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_TRUE(contains(log.rows.front().model, "square.xy"));
  EXPECT_EQ(log.rows.front().status, "proved-optimal");
  const auto alone = run_cli({"sweep", "--model", bad_model, "--points", "3", "--skip-unreadable", "--output",
                              dir + "/alone"});
  EXPECT_EQ(alone.status, 2);
  EXPECT_TRUE(contains(alone.err, bad_model + ":3")) << alone.err;
  EXPECT_FALSE(fs::exists(dir + "/alone/runs.csv"));
}

// A sweep's progress in a Slurm log (standard error not a terminal): lines with --progress,
// nothing without. Each run lasts its time limit, so the sweep outlasts the first second.
TEST(HarnessCli, SweepProgressComesAsLinesWhenAskedFor) {
  const std::string dir = temp_dir();
  const std::vector<std::string> sweep = {"sweep", "--model", dataset("pawn-1248.off"), "--refine", "2", "--points", "7",
                                          "--mu", "0.1,0.2", "--solver", "swap", "--time-limit", "0.7", "--jobs", "1"};
  std::vector<std::string> logged = sweep;
  for (const std::string arg : {std::string("--progress"), std::string("--output"), dir + "/logged"}) logged.push_back(arg);
  const auto run = run_cli(logged);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.rfind("holdfast: sweep: ", 0), 0u) << run.err;  // the line of a run finished after 1 s
  EXPECT_TRUE(contains(run.err, "/2 runs, ")) << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos);
  std::vector<std::string> silent = sweep;
  for (const std::string arg : {std::string("--output"), dir + "/silent"}) silent.push_back(arg);
  const auto quiet = run_cli(silent);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_FALSE(contains(quiet.err, "/2 runs, ")) << quiet.err;
}

// What --skip-unreadable must not do: give shards plans that depend on their node's files, or
// let a resume drop the rows of a model an earlier session could read.
TEST(HarnessCli, SkipUnreadableLosesNoRecordedRun) {
  const std::string dir = temp_dir();
  const std::string second = dir + "/second.xy";
  write_text(second, "0 0\n2 0\n2 1\n0 1\n");
  const std::vector<std::string> sweep = {"sweep", "--model", dataset("square.xy"), "--model", second, "--points", "3",
                                          "--mu", "0.5", "--solver", "exhaustive", "--quiet", "--skip-unreadable"};
  std::vector<std::string> sharded = sweep;
  for (const char* arg : {"--shard", "1/2", "--output", "unused"}) sharded.push_back(arg);
  const auto refused = run_cli(sharded);
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "--skip-unreadable with --shard")) << refused.err;
  std::vector<std::string> first = sweep;
  for (const std::string arg : {std::string("--output"), dir + "/run"}) first.push_back(arg);
  ASSERT_EQ(run_cli(first).status, 0);
  ASSERT_EQ(read_run_log(dir + "/run").rows.size(), 2u);
  write_text(second, "not a contour\n");
  std::vector<std::string> resumed = first;
  resumed.push_back("--resume");
  const auto resume = run_cli(resumed);
  EXPECT_EQ(resume.status, 2);
  EXPECT_TRUE(contains(resume.err, "holds 1 runs of " + second + ", which cannot be read now")) << resume.err;
  EXPECT_EQ(read_run_log(dir + "/run").rows.size(), 2u);
}

TEST(HarnessConfig, TheNamedConfigsAreValidAndPlanTheirRuns) {
  for (const std::string name : {"smoke", "optimum", "paper", "paper-all-elements", "regression"}) {
    const std::string path = source_path("bench/configs/" + name + ".toml");
    SweepSpec spec;
    ASSERT_NO_THROW(spec = read_sweep_config(path, holdfast::solver_registry())) << path;
    ASSERT_NO_THROW(validate(spec, holdfast::solver_registry())) << path;
    const Plan plan = plan_runs(spec, holdfast::solver_registry());
    EXPECT_GT(plan.runs.size(), 0u) << path;
    std::set<std::string> ids;
    for (const auto& run : plan.runs) ids.insert(run.run_id);
    EXPECT_EQ(ids.size(), plan.runs.size()) << "run ids repeat in " << path;
  }
  // The paper's sweep: mu 0.01 to 0.25, m 3-11 in 2D and 4-11 in 3D, the five reference objects.
  const SweepSpec paper = read_sweep_config(source_path("bench/configs/paper.toml"), holdfast::solver_registry());
  EXPECT_EQ(paper.mu, (std::vector<double>{0.01, 0.05, 0.10, 0.15, 0.20, 0.25}));
  EXPECT_EQ(paper.models.size(), 5u);
  EXPECT_FALSE(paper.warm_start);
}

// --- the run log -----------------------------------------------------------------------------

TEST(HarnessRunLog, SmokeSweepWritesTheHeaderAndEveryColumnOfTheIssue) {
  const std::string out = temp_dir() + "/smoke";
  const auto run = run_cli({"sweep", source_path("bench/configs/smoke.toml"), "--output", out, "--quiet", "--jobs", "2"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;  // --quiet

  const std::string csv = read_text(out + "/runs.csv");
  const auto records = parse_csv(csv, out + "/runs.csv");
  ASSERT_GT(records.size(), 1u);
  const std::vector<std::string>& header = records.front().fields;
  for (const std::string column :
       {"run_id", "model", "element_count", "dimension", "points", "mu", "cone_edges", "solver", "settings", "seed",
        "start", "status", "q1", "q2", "q3", "signed_q1", "force_closure", "elements", "evaluations", "seconds",
        "best_known_q1", "best_known_source", "gap"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
  const std::vector<RunRow> csv_rows = read_runs_csv(out + "/runs.csv");
  const RunLog log = read_run_log(out);
  // smoke.toml: 2D models 2 m x 2 mu x (swap 2 seeds + swap-random 2 seeds + exhaustive 1), the
  // two 3D models 1 m x 2 mu x 5.
  ASSERT_EQ(log.rows.size(), 2u * 2 * 2 * 5 + 2u * 1 * 2 * 5);
  ASSERT_EQ(csv_rows.size(), log.rows.size());
  EXPECT_EQ(log.traces.size(), log.rows.size());
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const RunRow& row = log.rows[i];
    std::string difference;
    EXPECT_TRUE(same_apart_from_timings(row, csv_rows[i], &difference) || difference == "starts")
        << "CSV and JSONL differ in " << difference;
    EXPECT_EQ(row.elements, csv_rows[i].elements);
    EXPECT_EQ(row.quality.q1, csv_rows[i].quality.q1);  // written to read back exactly
    EXPECT_EQ(row.status == "error", false) << row.error;
    EXPECT_EQ(static_cast<int>(row.elements.size()), row.points);
    ASSERT_TRUE(row.best_known_q1.has_value());
    // At most the optimum, up to the 1e-12 relative within which qualities tie.
    EXPECT_LE(row.quality.q1, *row.best_known_q1 * (1 + 1e-12));
    if (row.solver == "exhaustive") {
      EXPECT_EQ(row.status, "proved-optimal");
      EXPECT_EQ(row.best_known_source, "optimum");
      EXPECT_EQ(row.best_known_run, row.run_id);
    }
    if (row.best_known_source == "optimum" && *row.best_known_q1 > 0) {
      ASSERT_TRUE(row.gap.has_value());
      EXPECT_NEAR(*row.gap, 1.0 - row.quality.q1 / *row.best_known_q1, 1e-15);
      EXPECT_GE(*row.gap, -1e-12);
    }
  }
  // The JSONL has elements as a list, settings as an object.
  std::ifstream jsonl(out + "/runs.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(jsonl, line));
  const auto first = nlohmann::json::parse(line);
  EXPECT_TRUE(first.at("elements").is_array());
  EXPECT_TRUE(first.at("settings").is_object());
  EXPECT_TRUE(first.at("q1").is_number());

  const auto experiment = nlohmann::json::parse(read_text(out + "/experiment.json"));
  for (const std::string key : {"version", "git_commit", "host", "cpu_model", "cores", "compiler", "build_type", "date",
                                "config_text", "seeds", "limits", "sweep", "fingerprint"}) {
    EXPECT_TRUE(experiment.contains(key)) << key;
  }
  EXPECT_EQ(experiment.at("seeds"), nlohmann::json::array({1, 2}));
  EXPECT_EQ(experiment.at("status"), "finished");
  EXPECT_EQ(experiment.at("rows"), log.rows.size());
  EXPECT_GT(experiment.at("cores").get<int>(), 0);
  // Nothing left behind but the four files.
  auto files = holdfast::test::list_dir(out);
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"experiment.json", "runs.csv", "runs.jsonl", "traces.jsonl"}));
}

TEST(HarnessRunLog, TheSameRowsForOneAndTwoJobsApartFromTimings) {
  const std::string dir = temp_dir();
  ASSERT_EQ(run_cli(with(small_sweep(dir + "/one"), {"--jobs", "1"})).status, 0);
  ASSERT_EQ(run_cli(with(small_sweep(dir + "/two"), {"--jobs", "2"})).status, 0);
  expect_same_rows(dir + "/one", dir + "/two");
  // And the rows are in the same order, byte for byte apart from the seconds columns.
  const auto one = read_run_log(dir + "/one").rows, two = read_run_log(dir + "/two").rows;
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].run_id, two[i].run_id);
}

TEST(HarnessRunLog, AFolderWithARunLogIsRefusedWithoutResume) {
  const std::string out = temp_dir() + "/out";
  ASSERT_EQ(run_cli(small_sweep(out)).status, 0);
  const auto again = run_cli(small_sweep(out));
  EXPECT_EQ(again.status, 2);
  EXPECT_TRUE(contains(again.err, "--resume")) << again.err;
  // A resume with other settings is another sweep: refused.
  auto other = small_sweep(out);
  *(std::find(other.begin(), other.end(), "--mu") + 1) = "0.1,0.4";
  const auto refused = run_cli(with(other, {"--resume"}));
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "another sweep")) << refused.err;
  // A resume of a finished sweep runs nothing.
  const auto resumed = run_cli(with(small_sweep(out), {"--resume"}));
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(contains(resumed.out, " 0 ran now")) << resumed.out;
}

TEST(HarnessRunLog, AFailedRunIsAnErrorRowAndTheSweepGoesOn) {
  const std::string out = temp_dir() + "/out";
  // exhaustive refuses problems with more subsets than max-subsets: the m = 2 run on the
  // 4-segment square (6 subsets) fails, the m = 3 run (4 subsets) and the swap runs do not.
  const auto run = run_cli({"sweep", "--model", dataset("square.xy"), "--solver", "exhaustive:max-subsets=5", "--solver",
                            "swap", "--points", "2-3", "--output", out, "--quiet"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = read_run_log(out).rows;
  ASSERT_EQ(rows.size(), 4u);
  int errors = 0;
  for (const auto& row : rows) {
    if (row.solver == "exhaustive" && row.points == 2) {
      EXPECT_EQ(row.status, "error");
      EXPECT_FALSE(row.error.empty());
      EXPECT_TRUE(row.elements.empty());
      EXPECT_FALSE(row.gap.has_value());
      ++errors;
    } else {
      EXPECT_NE(row.status, "error") << row.error;
    }
  }
  EXPECT_EQ(errors, 1);
  EXPECT_TRUE(contains(run.out, "1 failed")) << run.out;
  const auto csv = read_runs_csv(out + "/runs.csv");
  EXPECT_EQ(std::count_if(csv.begin(), csv.end(), [](const RunRow& row) { return row.status == "error"; }), 1);
}

// --- shards and merge ------------------------------------------------------------------------

TEST(HarnessShards, ThreeShardsMergedAreExactlyTheUnshardedRows) {
  const std::string dir = temp_dir();
  ASSERT_EQ(run_cli(small_sweep(dir + "/all")).status, 0);
  std::size_t total = 0;
  std::set<std::string> seen;
  for (int shard = 1; shard <= 3; ++shard) {
    const std::string part = dir + "/part" + std::to_string(shard);
    ASSERT_EQ(run_cli(with(small_sweep(part), {"--shard", std::to_string(shard) + "/3"})).status, 0);
    for (const auto& row : read_run_log(part).rows) EXPECT_TRUE(seen.insert(row.run_id).second) << "shards overlap";
    total += read_run_log(part).rows.size();
  }
  EXPECT_EQ(total, read_run_log(dir + "/all").rows.size());
  const auto merged = run_cli({"sweep", "merge", dir + "/part1", dir + "/part2", dir + "/part3", "--output", dir + "/merged"});
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_TRUE(contains(merged.out, "0 runs missing")) << merged.out;
  expect_same_rows(dir + "/all", dir + "/merged");
  // Merging two shards of three is a failure that writes nothing (issue 22.2: it passed for the
  // whole sweep), unless --partial asks for it; merging another sweep's part is refused.
  const std::size_t third = read_run_log(dir + "/part3").rows.size();
  ASSERT_GT(third, 0u);
  const auto lacking = run_cli({"sweep", "merge", dir + "/part1", dir + "/part2", "--output", dir + "/lacking"});
  EXPECT_EQ(lacking.status, 1) << lacking.err;
  EXPECT_EQ(lacking.err, "holdfast: sweep merge: " + std::to_string(third) + " of the sweep's " + std::to_string(total) +
                             " runs are in none of the 2 folders (a shard not given, not run or not finished); nothing "
                             "written to " + dir + "/lacking (--partial merges them anyway)\n");
  EXPECT_TRUE(lacking.out.empty()) << lacking.out;
  EXPECT_FALSE(fs::exists(dir + "/lacking"));
  const auto partial =
      run_cli({"sweep", "merge", dir + "/part1", dir + "/part2", "--output", dir + "/partial", "--partial"});
  ASSERT_EQ(partial.status, 0) << partial.err;
  EXPECT_TRUE(contains(partial.out, ": " + std::to_string(total - third) + " rows, 0 duplicates dropped, " +
                                        std::to_string(third) + " runs missing"))
      << partial.out;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir + "/partial/experiment.json")).at("status"), "incomplete");
  // Its report says first that it is incomplete, and marks the findings; the whole one does not.
  const auto report = run_cli({"report", dir + "/partial", "-o", dir + "/partial-report", "--no-figures"});
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_EQ(report.out.rfind("incomplete   " + std::to_string(total - third) + " of the sweep's " +
                                 std::to_string(total) + " planned runs recorded: the findings are on partial data\n",
                             0),
            0u)
      << report.out;
  const std::string summary = read_text(dir + "/partial-report/summary.md");
  const std::string note = "**Incomplete run log: " + std::to_string(total - third) + " of the sweep's " +
                           std::to_string(total) + " planned runs are recorded (a merge of part of the sweep's shards)";
  ASSERT_TRUE(contains(summary, note)) << summary;
  EXPECT_LT(summary.find(note), summary.find("From the run log")) << summary;
  EXPECT_TRUE(contains(summary, "**On partial data**")) << summary;
  EXPECT_TRUE(contains(summary, "** (partial data) |")) << summary;
  const auto shard = run_cli({"report", dir + "/part1", "-o", dir + "/shard-report", "--no-figures"});
  ASSERT_EQ(shard.status, 0) << shard.err;
  EXPECT_TRUE(contains(read_text(dir + "/shard-report/summary.md"), "(shard 1 of 3: merge the shards"));
  const auto whole = run_cli({"report", dir + "/merged", "-o", dir + "/whole-report", "--no-figures"});
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_FALSE(contains(whole.out, "partial")) << whole.out;
  EXPECT_FALSE(contains(read_text(dir + "/whole-report/summary.md"), "partial data"));
  EXPECT_FALSE(contains(read_text(dir + "/whole-report/summary.md"), "Incomplete run log"));
  ASSERT_EQ(run_cli({"sweep", "--model", dataset("square.xy"), "--points", "3", "--output", dir + "/other", "--quiet"}).status, 0);
  const auto refused = run_cli({"sweep", "merge", dir + "/part1", dir + "/other", "--output", dir + "/bad"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "another sweep")) << refused.err;
}

TEST(HarnessShards, ThreeShardsThroughGnuParallel) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const std::string dir = temp_dir();
  ASSERT_EQ(run_cli(small_sweep(dir + "/all")).status, 0);
  std::string sweep;
  for (const auto& arg : small_sweep(dir + "/part{}")) sweep += " '" + arg + "'";
  const std::string command = "parallel --will-cite --halt now,fail=1 '" + std::string(HOLDFAST_CLI) + "'" + sweep +
                              " --jobs 1 --shard {}/3 ::: 1 2 3 >'" + dir + "/parallel.log' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir + "/parallel.log");
  const auto merged = run_cli({"sweep", "merge", dir + "/part1", dir + "/part2", dir + "/part3", "--output", dir + "/merged"});
  ASSERT_EQ(merged.status, 0) << merged.err;
  expect_same_rows(dir + "/all", dir + "/merged");
}

// --- interruption ----------------------------------------------------------------------------

// A sweep of a few seconds (the full-hull kernel, no pruning) whose rows come one by one.
std::vector<std::string> slow_sweep(const std::string& output) {
  return {"sweep", "--model", dataset("ellipse-2x1-400.xy"), "--solver", "swap:prune=false", "--kernel", "hull",
          "--points", "3-8", "--mu", "0.1,0.2,0.3", "--jobs", "1", "--output", output};
}

std::size_t lines_of(const std::string& path) {
  const std::string text = read_text(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Starts `holdfast ARGS`, waits until runs.csv in `output` holds `rows` rows, sends `signal`,
// and returns the exit status (128 + the signal when killed by it); -1 when the sweep finished
// before.
int interrupt_sweep(const std::vector<std::string>& args, const std::string& output, std::size_t rows, int signal) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string program = HOLDFAST_CLI;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return -1;  // finished first
    if (fs::exists(output + "/runs.csv") && lines_of(output + "/runs.csv") >= rows + 1) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, signal);
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(HarnessInterrupt, ResumeAfterSigkillNeitherRedoesNorDuplicatesARun) {
  const std::string dir = temp_dir();
  ASSERT_EQ(run_cli(with(slow_sweep(dir + "/whole"), {"--quiet"})).status, 0);
  const std::size_t total = read_run_log(dir + "/whole").rows.size();
  ASSERT_EQ(total, 18u);

  const int status = interrupt_sweep(slow_sweep(dir + "/killed"), dir + "/killed", 3, SIGKILL);
  ASSERT_EQ(status, 128 + SIGKILL) << "the sweep finished before the kill: make it longer";
  const std::size_t kept = read_run_log(dir + "/killed").rows.size();
  EXPECT_GE(kept, 3u);
  EXPECT_LT(kept, total);
  const auto resumed = run_cli_process(with(slow_sweep(dir + "/killed"), {"--resume", "--quiet"}));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(contains(resumed.out, std::to_string(kept) + " recorded before, " + std::to_string(total - kept) + " ran now"))
      << resumed.out;
  expect_same_rows(dir + "/whole", dir + "/killed");
  EXPECT_EQ(lines_of(dir + "/killed/runs.csv"), total + 1);
  EXPECT_EQ(lines_of(dir + "/killed/traces.jsonl"), total);
  const auto experiment = nlohmann::json::parse(read_text(dir + "/killed/experiment.json"));
  EXPECT_EQ(experiment.at("sessions").size(), 2u);
  EXPECT_EQ(experiment.at("status"), "finished");
}

TEST(HarnessInterrupt, SigtermAndSigintStopASweepKeepingItsRowsWithStatus143And130) {
  const std::string dir = temp_dir();
  for (const auto& [signal, expected] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    const std::string out = dir + "/out" + std::to_string(signal);
    const int status = interrupt_sweep(slow_sweep(out), out, 2, signal);
    ASSERT_NE(status, -1) << "the sweep finished before the signal";
    EXPECT_EQ(status, expected);
    const RunLog log = read_run_log(out);
    EXPECT_GE(log.rows.size(), 2u);
    EXPECT_LT(log.rows.size(), 18u);
    EXPECT_EQ(log.torn_lines, 0u);  // stopped between rows, files rewritten whole
    const auto experiment = nlohmann::json::parse(read_text(out + "/experiment.json"));
    EXPECT_EQ(experiment.at("status"), "interrupted");
    EXPECT_EQ(read_runs_csv(out + "/runs.csv").size(), log.rows.size());
  }
}

// --- warm starts -----------------------------------------------------------------------------

// A solver that declares `init`, as swap and anneal are to: swap's result, or the initial set
// when that is better, so that it never returns worse than its start (what warm starts rest on).
class KeepsItsStart : public holdfast::Solver {
 public:
  KeepsItsStart(std::vector<int> init, std::unique_ptr<holdfast::Solver> swap, const holdfast::RunSettings& run)
      : Solver(run), init_(std::move(init)), swap_(std::move(swap)) {}
  std::string name() const override { return "warm-swap"; }
  std::vector<holdfast::Limit> limits() const override { return swap_->limits(); }
  holdfast::SettingValues settings() const override {
    holdfast::SettingValues values = swap_->settings();
    values.push_back({"init", holdfast::SettingKind::text, ids_text(init_)});
    return values;
  }

 protected:
  holdfast::Result search(const holdfast::Problem& problem, const holdfast::Termination& termination) override {
    holdfast::Result result = swap_->solve(problem, termination);
    result.solver = name();
    if (init_.empty()) return result;
    const holdfast::Quality start = problem.report(init_);
    if (holdfast::is_better(problem.score(start), problem.score(result.quality))) {
      result.elements = init_;
      result.quality = start;
      result.contacts.clear();
      result.start = "init";
      result.start_element = -1;
    }
    return result;
  }

 private:
  std::vector<int> init_;
  std::unique_ptr<holdfast::Solver> swap_;
};

SolverList with_warm_swap() {
  SolverList solvers = holdfast::solver_registry();
  holdfast::SolverEntry entry = holdfast::find_solver("swap");
  entry.id = "warm-swap";
  holdfast::Setting init;
  init.name = "init";
  init.help = "the initial set, element ids";
  init.kind = holdfast::SettingKind::text;
  init.default_value = std::string();
  // Once swap declares `init` itself (its default "sequence" names no elements), it is swap's.
  const bool swap_declares_init = std::any_of(entry.settings.begin(), entry.settings.end(),
                                              [](const holdfast::Setting& setting) { return setting.name == "init"; });
  if (!swap_declares_init) entry.settings.push_back(init);
  entry.make = [swap_declares_init](const holdfast::ParamMap& params,
                                    const holdfast::RunSettings& run) -> std::unique_ptr<holdfast::Solver> {
    holdfast::ParamMap rest = params;
    std::string ids = rest.count("init") ? rest.at("init") : "";
    if (!swap_declares_init) rest.erase("init");  // else swap begins its walks with the set too
    if (ids == "sequence") ids.clear();
    return std::make_unique<KeepsItsStart>(ids_from_text(ids), holdfast::make_solver("swap", rest, run), run);
  };
  solvers.push_back(entry);
  return solvers;
}

TEST(HarnessWarmStart, BestQualityNeverFallsAsMOrMuGrows) {
  const SolverList solvers = with_warm_swap();
  SweepFlags flags;
  flags.models = {dataset("rectangle-3x1-256.xy"), dataset("dodecahedron-60.off")};
  flags.solvers = {"warm-swap:starts=closest", "swap:starts=closest"};
  flags.points = "4-6";
  flags.mu = "0.05,0.1,0.2";
  flags.warm_start = true;
  SweepSpec spec;
  apply_flags(spec, flags, ".", solvers);
  // Until swap declares `init`, it runs cold beside the warm-started variant.
  const auto& swap_settings = holdfast::find_solver("swap").settings;
  const bool swap_takes_init = std::any_of(swap_settings.begin(), swap_settings.end(),
                                           [](const holdfast::Setting& setting) { return setting.name == "init"; });
  validate(spec, solvers);
  const Plan plan = plan_runs(spec, solvers);
  SweepOptions options;
  options.output = temp_dir() + "/warm";
  options.jobs = 2;
  const SweepOutcome outcome = run_sweep(spec, plan, options, solvers);
  ASSERT_EQ(outcome.rows.size(), 2u * 3 * 3 * 2);
  std::map<std::tuple<std::string, int, double>, RunRow> by_case;
  for (const auto& row : outcome.rows) {
    ASSERT_NE(row.status, "error") << row.error;
    if (row.solver == "swap") {
      EXPECT_EQ(row.warm_start, swap_takes_init);
      if (!swap_takes_init) {
        EXPECT_TRUE(row.init.empty());
      }
      continue;
    }
    by_case[{row.model, row.points, row.mu}] = row;
  }
  ASSERT_EQ(by_case.size(), 2u * 3 * 3);
  const std::vector<double> mus = {0.05, 0.1, 0.2};
  int warmed = 0;
  for (const auto& [key, row] : by_case) {
    const auto& [model, m, mu] = key;
    EXPECT_TRUE(row.warm_start);
    if (!row.warm_from.empty()) {
      ++warmed;
      EXPECT_EQ(static_cast<int>(row.init.size()), m);
      const auto init = std::find_if(row.settings.begin(), row.settings.end(),
                                     [](const auto& setting) { return setting.first == "init"; });
      ASSERT_NE(init, row.settings.end());
      EXPECT_EQ(ids_from_text(init->second), row.init);
    }
    if (m > 4) {
      EXPECT_GE(row.quality.q1, by_case.at({model, m - 1, mu}).quality.q1) << model << " m " << m;
    }
    const auto at = std::find(mus.begin(), mus.end(), mu);
    if (at != mus.begin()) {
      EXPECT_GE(row.quality.q1, by_case.at({model, m, *(at - 1)}).quality.q1) << model;
    }
  }
  EXPECT_EQ(warmed, 2 * (3 * 3 - 1));  // every run but the first (m 4, mu 0.05) of each model
  // The same sweep again gives the same rows: the warm-start chains do not depend on the jobs.
  SweepOptions again = options;
  again.output = temp_dir() + "/warm-again";
  again.jobs = 1;
  run_sweep(spec, plan, again, solvers);
  expect_same_rows(options.output, again.output);
}

TEST(HarnessWarmStart, ASolverWithoutInitIsRefusedByName) {
  const std::string dir = temp_dir();
  write_text(dir + "/warm.toml", "points = [3]\n[[model]]\npath = \"" + dataset("square.xy") +
                                     "\"\n[[solver]]\nid = \"exhaustive\"\nwarm-start = true\n");
  const auto run = run_cli({"sweep", dir + "/warm.toml", "--output", dir + "/out"});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "warm.toml:6: solver[1].warm-start: solver exhaustive takes no initial set")) << run.err;
}

// --- regression checks -----------------------------------------------------------------------

// The fast rows of the committed table, one of them altered by `alter` (or none).
std::string table_copy(const std::string& dir, const std::function<void(std::vector<std::vector<std::string>>&)>& alter) {
  const std::string reference = source_path("reports/regression/reference.csv");
  auto records = parse_csv(read_text(reference), reference);
  std::vector<std::vector<std::string>> rows;
  for (const auto& record : records) rows.push_back(record.fields);
  const auto& header = rows.front();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::vector<std::vector<std::string>> kept = {header};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (std::stod(rows[i][column("seconds")]) < 0.05 && kept.size() < 9) kept.push_back(rows[i]);
  }
  alter(kept);
  std::string text;
  for (const auto& row : kept) text += csv_line(row);
  const std::string path = dir + "/table.csv";
  write_text(path, text);
  return path;
}

std::size_t column_of(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

TEST(HarnessRegression, TheCheckPassesOnTheTableAndFailsNamingEachAlteredRow) {
  const std::string dir = temp_dir();
  const std::string same = table_copy(dir, [](auto&) {});
  const auto passed = run_cli({"sweep", "--check", same, "--root", kSource, "--quiet"});
  ASSERT_EQ(passed.status, 0) << passed.out << passed.err;
  EXPECT_TRUE(contains(passed.out, "checked 8 of the 8 rows")) << passed.out;

  const std::string altered_dir = temp_dir();
  const std::string altered = table_copy(altered_dir, [](std::vector<std::vector<std::string>>& rows) {
    const auto q1 = column_of(rows.front(), "q1"), elements = column_of(rows.front(), "elements");
    rows[2][q1] = holdfast::format_number(std::stod(rows[2][q1]) * (1 + 1e-8));  // line 3 of the file
    std::string& ids = rows[5][elements];                                        // line 6
    ids = ids.substr(0, ids.rfind(' ')) + " 9999";
  });
  const auto failed = run_cli({"sweep", "--check", altered, "--root", kSource, "--quiet"});
  EXPECT_EQ(failed.status, 1) << failed.out << failed.err;
  EXPECT_TRUE(contains(failed.out, "line 3 ")) << failed.out;
  EXPECT_TRUE(contains(failed.out, "line 6 ")) << failed.out;
  EXPECT_TRUE(contains(failed.out, "2 moved")) << failed.out;
  // A change of 1e-10 relative is within the tolerance.
  const std::string within_dir = temp_dir();
  const std::string within = table_copy(within_dir, [](std::vector<std::vector<std::string>>& rows) {
    const auto q1 = column_of(rows.front(), "q1");
    rows[1][q1] = holdfast::format_number(std::stod(rows[1][q1]) * (1 + 1e-11));
  });
  EXPECT_EQ(run_cli({"sweep", "--check", within, "--root", kSource, "--quiet"}).status, 0);
}

TEST(HarnessRegression, RefreshWritesTheRecomputedValuesBack) {
  const std::string dir = temp_dir();
  const std::string table = table_copy(dir, [](std::vector<std::vector<std::string>>& rows) {
    rows[1][column_of(rows.front(), "q1")] = "0.5";
  });
  ASSERT_EQ(run_cli({"sweep", "--check", table, "--root", kSource, "--refresh", "--quiet"}).status, 1);
  EXPECT_EQ(run_cli({"sweep", "--check", table, "--root", kSource, "--quiet"}).status, 0);
}

// --- recommend -------------------------------------------------------------------------------

TEST(HarnessRecommend, TheSmallestMReachingTheTarget) {
  // The optimum on the L shape: print the table, then ask for a target between two m values.
  const auto table = run_cli({"recommend", dataset("lshape.xy"), "--mu", "0.1", "--target", "10", "--points",
                              "3-4", "--solver", "exhaustive", "--json", "--quiet"});
  ASSERT_EQ(table.status, 1) << table.err;  // no m reaches Q1 10
  const auto json = nlohmann::json::parse(table.out);
  ASSERT_EQ(json.at("table").size(), 2u);
  const double q1_3 = json["table"][0]["q1"], q1_4 = json["table"][1]["q1"];
  ASSERT_LT(q1_3, q1_4);
  const auto reached = run_cli({"recommend", dataset("lshape.xy"), "--mu", "0.1", "--target",
                                holdfast::format_number((q1_3 + q1_4) / 2), "--points", "3-4", "--solver", "exhaustive"});
  ASSERT_EQ(reached.status, 0) << reached.err;
  EXPECT_TRUE(contains(reached.out, "recommended m = 4")) << reached.out;
}

// As a sweep's: lines in a Slurm log with --progress, nothing without (each run lasts its time limit).
TEST(HarnessRecommend, ProgressComesAsLinesWhenAskedFor) {
  const std::vector<std::string> recommend = {"recommend", dataset("pawn-1248.off"), "--refine", "2", "--mu", "0.1",
                                              "--target", "10", "--points", "7-8", "--solver", "swap",
                                              "--time-limit", "0.7", "--jobs", "1"};
  std::vector<std::string> asked = recommend;
  asked.push_back("--progress");
  const auto logged = run_cli(asked);
  ASSERT_EQ(logged.status, 1) << logged.err;  // no m reaches Q1 10
  EXPECT_EQ(logged.err.rfind("holdfast: recommend: ", 0), 0u) << logged.err;
  EXPECT_TRUE(contains(logged.err, "/2 runs, ")) << logged.err;
  EXPECT_EQ(logged.err.find('\r'), std::string::npos);
  const auto silent = run_cli(recommend);
  ASSERT_EQ(silent.status, 1) << silent.err;
  EXPECT_FALSE(contains(silent.err, "/2 runs, ")) << silent.err;
}

}  // namespace
