// --quality q1 (issue 20, item 3): evaluate, evaluate --sets and search compute Q1 alone and
// print Q2 and Q3 as absent (JSON null, text "not computed", an empty CSV field), never 0; Q1,
// signed Q1, force closure and a search's choices are those of --quality all.
#include "test_support.h"

#include <holdfast/case_settings.h>
#include <holdfast/problem.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace holdfast::test;
using json = nlohmann::json;

namespace {

json run_json(const std::vector<std::string>& args) {
  const auto run = run_cli(args);
  EXPECT_EQ(run.status, 0) << run.err;
  return run.status == 0 ? json::parse(run.out) : json::object();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

// The square's four side midpoints at mu 0.5: Q2 = 17 sqrt(2) / 12 with --quality all (by hand,
// test_cli.cpp), null with q1; everything else identical.
TEST(QualityParts, EvaluateJsonAndText) {
  const std::vector<std::string> base = {"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const json all = run_json(with({"--json"}));
  const json q1 = run_json(with({"--quality", "q1", "--json"}));
  EXPECT_NEAR(all.at("q2").get<double>(), 17 * std::sqrt(2.0) / 12, 1e-12);
  EXPECT_TRUE(q1.at("q2").is_null());
  EXPECT_TRUE(q1.at("q3").is_null());
  for (const char* key : {"q1", "signed_q1", "force_closure"}) EXPECT_EQ(q1.at(key), all.at(key)) << key;
  EXPECT_EQ(run_json(with({"--quality", "all", "--json"})), all);  // the default

  const auto text = run_cli(with({"--quality", "q1"}));
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "Q2             not computed\n")) << text.out;
  EXPECT_TRUE(contains(text.out, "Q3             not computed\n")) << text.out;
  EXPECT_FALSE(contains(run_cli(with({})).out, "not computed"));
}

// Every row as evaluate gives it alone with the same --quality; Q2 and Q3 empty in CSV.
// Under either force norm (the L-infinity kernel computes its volume by its own hull), and
// through a sweep's run log: Q2 and Q3 absent, Q1 that of --quality all.
TEST(QualityParts, BothForceNormsAndTheRunLogLeaveTheVolumeOut) {
  for (const char* norm : {"l1", "linf"}) {
    const std::vector<std::string> base = {"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5",
                                           "--force-norm", norm, "--json"};
    std::vector<std::string> alone = base;
    alone.insert(alone.end(), {"--quality", "q1"});
    const json all = run_json(base);
    const json q1 = run_json(alone);
    EXPECT_GT(all.at("q2").get<double>(), 0.0) << norm;
    EXPECT_TRUE(q1.at("q2").is_null()) << norm;
    EXPECT_TRUE(q1.at("q3").is_null()) << norm;
    EXPECT_EQ(q1.at("q1"), all.at("q1")) << norm;
  }
  const std::string out = temp_dir() + "/sweep";
  const auto sweep = run_cli({"sweep", "--model", dataset("square.xy"), "--solver", "swap", "--points", "4", "--mu", "0.3",
                              "--force-norm", "linf", "--quality", "q1", "--output", out, "--quiet"});
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  std::ifstream runs(out + "/runs.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(runs, line));
  const json row = json::parse(line);
  EXPECT_TRUE(row.at("q2").is_null()) << line;
  EXPECT_TRUE(row.at("q3").is_null()) << line;
  EXPECT_GT(row.at("q1").get<double>(), 0.0) << line;
}

TEST(QualityParts, EvaluateSets) {
  const std::string dir = temp_dir();
  holdfast::test::write_text(dir + "/sets.txt", "0,1,2,3\n0 2\n1,3,2\n");
  const std::vector<std::string> sets = {"0,1,2,3", "0,2", "1,3,2"};
  const auto csv = run_cli({"evaluate", dataset("square.xy"), "--sets", dir + "/sets.txt", "--mu", "0.5", "--quality", "q1"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  const auto rows = lines_of(csv.out);
  ASSERT_EQ(rows.size(), 4u);
  const auto jsonl = run_cli(
      {"evaluate", dataset("square.xy"), "--sets", dir + "/sets.txt", "--mu", "0.5", "--quality", "q1", "--json"});
  const auto json_rows = lines_of(jsonl.out);
  ASSERT_EQ(json_rows.size(), 3u);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const json alone =
        run_json({"evaluate", dataset("square.xy"), "--elements", sets[i], "--mu", "0.5", "--quality", "q1", "--json"});
    const json row = json::parse(json_rows[i]);
    EXPECT_TRUE(row.at("q2").is_null()) << i;
    EXPECT_TRUE(row.at("q3").is_null()) << i;
    EXPECT_EQ(row.at("q1"), alone.at("q1")) << i;
    EXPECT_EQ(row.at("signed_q1"), alone.at("signed_q1")) << i;
    // set,line,elements,contacts_file,contact_count,q1,q2,q3,...: the q2 and q3 fields empty.
    std::vector<std::string> fields;
    std::stringstream row_text(rows[i + 1]);
    for (std::string field; std::getline(row_text, field, ',');) fields.push_back(field);
    ASSERT_EQ(fields.size(), 10u) << rows[i + 1];
    EXPECT_FALSE(fields[5].empty());
    EXPECT_TRUE(fields[6].empty()) << rows[i + 1];
    EXPECT_TRUE(fields[7].empty()) << rows[i + 1];
  }
}

// The pawn, 4 points, 40 visits: the same walk and choice; the result's and every start's Q2 null.
TEST(QualityParts, SearchChoosesTheSameAndLeavesTheVolumeOut) {
  const std::vector<std::string> base = {"search", dataset("pawn-312.off"), "--points", "4", "--mu", "0.2",
                                         "--max-visited", "40", "--json"};
  std::vector<std::string> q1_args = base;
  q1_args.insert(q1_args.end(), {"--quality", "q1"});
  const json all = run_json(base);
  const json q1 = run_json(q1_args);
  EXPECT_EQ(q1.at("elements"), all.at("elements"));
  EXPECT_EQ(q1.at("q1"), all.at("q1"));
  EXPECT_EQ(q1.at("evaluations"), all.at("evaluations"));
  EXPECT_TRUE(all.at("q2").is_number());
  EXPECT_TRUE(q1.at("q2").is_null());
  EXPECT_TRUE(q1.at("q3").is_null());
  ASSERT_FALSE(q1.at("runs").empty());
  for (const auto& run : q1.at("runs")) EXPECT_TRUE(run.at("q2").is_null()) << run.dump();
}

TEST(QualityParts, MeasureQ2NeedsTheVolume) {
  expect_usage_error({"search", dataset("square.xy"), "--points", "4", "--measure", "q2", "--quality", "q1"},
                     {"--measure q2", "--quality q1"});
  expect_usage_error({"evaluate", dataset("square.xy"), "--elements", "0,1", "--quality", "q3"},
                     {"--quality", "q3"});
  // The library refuses it too.
  holdfast::ContactSettings contact;
  EXPECT_THROW(holdfast::Problem(holdfast::test::shared_dataset("square.xy"), contact, 2, holdfast::Measure::q2, {},
                                 holdfast::NonClosureRanking::signed_q1, holdfast::Kernel::fast,
                                 holdfast::QualityParts::ball_only),
               std::invalid_argument);
}

// Declared once: the case settings list it with its default, so every front end has it.
TEST(QualityParts, DeclaredAmongTheCaseSettings) {
  bool found = false;
  for (const auto& setting : holdfast::CaseSettings::contact_declaration().settings()) {
    if (setting.name == "quality") found = true;
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(holdfast::CaseSettings{}.quality, holdfast::QualityParts::all);
  const auto help = run_cli({"evaluate", "--help"});
  EXPECT_TRUE(contains(help.out, "--quality")) << help.out;
}
