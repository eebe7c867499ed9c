// Datasets laid out as YCB or Dex-Net lay theirs out (every object a folder holding a file of the
// same name): a model's identity is its path relative to the sweep's root, so that same-named
// files stay apart in runs.csv, the report's tables and its figure names, and the same file
// reached two ways (through a config's root, by an absolute path) is one model for `report
// --baseline`. The sweep of 1,000 such objects through GNU parallel is tests/dataset.
#include <gtest/gtest.h>
#include <harness/sweep_spec.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "test_support.h"

using namespace holdfast;
using namespace holdfast::test;

namespace fs = std::filesystem;

namespace {

std::set<std::string> column(const std::vector<std::map<std::string, std::string>>& rows, const std::string& name) {
  std::set<std::string> values;
  for (const auto& row : rows) values.insert(row.at(name));
  return values;
}

// Two different objects, both named part.xy: a unit square in a/ and a 3 x 1 rectangle in b/.
std::string two_parts() {
  const std::string dir = temp_dir() + "/data";
  fs::create_directories(dir + "/a");
  fs::create_directories(dir + "/b");
  write_text(dir + "/a/part.xy", "0 0\n1 0\n1 1\n0 1\n");
  write_text(dir + "/b/part.xy", "0 0\n3 0\n3 1\n0 1\n");
  return dir;
}

// A sweep config beside `data`, with its root there, over the models `path` names.
std::string config(const std::string& data, const std::string& name, const std::string& path) {
  const std::string file = fs::path(data).parent_path().string() + "/" + name + ".toml";
  write_text(file, "name = \"" + name + "\"\nroot = \"data\"\npoints = \"3-4\"\nmu = [0.2, 0.4]\n\n[[model]]\npath = \"" +
                       path + "\"\n");
  return file;
}

}  // namespace

TEST(DatasetIdentity, AModelIsItsPathRelativeToTheRootHoweverItIsGiven) {
  const std::string data = two_parts();
  const harness::Origin origin{"", 0, "--model"};
  const auto relative = harness::expand_models("a/part.xy", data, origin);
  const auto absolute = harness::expand_models(data + "/a/part.xy", data, origin);
  const auto roundabout = harness::expand_models("b/../a/./part.xy", data, origin);
  ASSERT_EQ(relative.size(), 1u);
  ASSERT_EQ(absolute.size(), 1u);
  ASSERT_EQ(roundabout.size(), 1u);
  EXPECT_EQ(relative[0].name, "a/part.xy");
  EXPECT_EQ(absolute[0].name, "a/part.xy");
  EXPECT_EQ(roundabout[0].name, "a/part.xy");
  EXPECT_EQ(absolute[0].path, relative[0].path);
  // Outside the root: the absolute path. The hash is of the bytes, wherever the file is.
  const auto outside = harness::expand_models(data + "/a/part.xy", data + "/b", origin);
  ASSERT_EQ(outside.size(), 1u);
  EXPECT_EQ(outside[0].name, fs::path(data + "/a/part.xy").lexically_normal().string());
  EXPECT_EQ(outside[0].hash, relative[0].hash);
  EXPECT_EQ(relative[0].hash, harness::hash_text("0 0\n1 0\n1 1\n0 1\n"));
  // A glob gives each match its identity, and the two files their own hashes.
  const auto both = harness::expand_models("*/part.xy", data, origin);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].name, "a/part.xy");
  EXPECT_EQ(both[1].name, "b/part.xy");
  EXPECT_NE(both[0].hash, both[1].hash);
}

TEST(DatasetIdentity, SameNamedModelsInDifferentFoldersStayApart) {
  const std::string data = two_parts();
  const std::string run = temp_dir() + "/run", report = temp_dir() + "/report";
  const auto swept = run_cli({"sweep", config(data, "parts", "*/part.xy"), "--output", run, "--quiet"});
  ASSERT_EQ(swept.status, 0) << swept.err;
  const auto rows = read_csv_rows(run + "/runs.csv");
  ASSERT_EQ(rows.size(), 8u);  // 2 models x m 3, 4 x 2 mu, swap
  EXPECT_EQ(column(rows, "model"), (std::set<std::string>{"a/part.xy", "b/part.xy"}));

  const auto reported = run_cli({"report", run, "-o", report, "--no-figures"});
  ASSERT_EQ(reported.status, 0) << reported.err;
  const auto cases = read_csv_rows(report + "/cases.csv");
  ASSERT_EQ(cases.size(), 8u);  // one per model, m and mu: none merged
  EXPECT_EQ(column(cases, "model"), (std::set<std::string>{"a/part.xy", "b/part.xy"}));
  // The square and the rectangle differ: their Q1 at the same (m, mu) are not one case's.
  std::map<std::string, std::string> q1_at_4_02;
  for (const auto& c : cases) {
    if (c.at("points") == "4" && c.at("mu") == "0.2") q1_at_4_02[c.at("model")] = c.at("q1");
  }
  ASSERT_EQ(q1_at_4_02.size(), 2u);
  EXPECT_NE(q1_at_4_02["a/part.xy"], q1_at_4_02["b/part.xy"]);
  EXPECT_EQ(column(read_csv_rows(report + "/table.csv"), "model"), (std::set<std::string>{"a/part.xy", "b/part.xy"}));

  // Every figure a file of its own: the summary's figures all written, none twice.
  const auto files = list_dir(report + "/figures");
  const std::set<std::string> names(files.begin(), files.end());
  for (const char* figure : {"q1-m-a-part.xy-swap.gp", "q1-m-b-part.xy-swap.gp", "q1-map-a-part.xy-swap.gp",
                             "q1-map-b-part.xy-swap.gp"}) {
    EXPECT_TRUE(names.count(figure)) << figure;
  }
  const std::string render = read_text(report + "/figures/render.gp");
  std::set<std::string> scripts;
  std::size_t loads = 0;
  for (std::size_t at = render.find("load \""); at != std::string::npos; at = render.find("load \"", at + 1)) {
    scripts.insert(render.substr(at, render.find('\n', at) - at));
    ++loads;
  }
  EXPECT_GT(loads, 0u);
  EXPECT_EQ(scripts.size() * 2, loads);  // each figure loaded once for SVG and once for PNG
}

TEST(DatasetIdentity, TheSameFileGivenAbsoluteAndThroughARootMatchesInTheBaseline) {
  const std::string data = two_parts();
  const std::string through_root = temp_dir() + "/root-run", absolute = temp_dir() + "/absolute-run";
  const auto first = run_cli({"sweep", config(data, "root", "a/part.xy"), "--output", through_root, "--quiet"});
  ASSERT_EQ(first.status, 0) << first.err;
  // The same file by its absolute path, outside the current folder (the flags' root): another
  // name in runs.csv, the same bytes.
  const auto second = run_cli({"sweep", "--model", data + "/a/part.xy", "--points", "3-4", "--mu", "0.2,0.4",
                               "--output", absolute, "--quiet"});
  ASSERT_EQ(second.status, 0) << second.err;
  ASSERT_EQ(column(read_csv_rows(through_root + "/runs.csv"), "model"), (std::set<std::string>{"a/part.xy"}));
  ASSERT_NE(column(read_csv_rows(absolute + "/runs.csv"), "model"), (std::set<std::string>{"a/part.xy"}));

  const std::string report = temp_dir() + "/report";
  const auto compared = run_cli({"report", absolute, "--baseline", through_root, "-o", report, "--no-figures"});
  ASSERT_EQ(compared.status, 0) << compared.err;
  EXPECT_TRUE(contains(compared.out, "(4 cases in both, 0 lower here")) << compared.out;
  const auto rows = read_csv_rows(report + "/baseline.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    EXPECT_FALSE(row.at("q1").empty());
    EXPECT_EQ(row.at("q1"), row.at("baseline_q1"));  // one deterministic solver, one file
  }

  // Another file of the same name is another model: no case in both.
  const std::string other = temp_dir() + "/other-run", report_other = temp_dir() + "/report-other";
  const auto third = run_cli({"sweep", "--model", data + "/b/part.xy", "--points", "3-4", "--mu", "0.2,0.4",
                              "--output", other, "--quiet"});
  ASSERT_EQ(third.status, 0) << third.err;
  const auto apart = run_cli({"report", other, "--baseline", through_root, "-o", report_other, "--no-figures"});
  ASSERT_EQ(apart.status, 0) << apart.err;
  EXPECT_TRUE(contains(apart.out, "(0 cases in both")) << apart.out;
}
