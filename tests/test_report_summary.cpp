// What a reader of a report and of a sweep sees (issue 22, items 8-10 and 13): summary.md has one
// section per model and solver label, each figure once; a sweep of flags alone has a title, its
// findings only where the log can test them, a figure of the solvers case by case whose numbers
// are recomputed here from the tables; trace lines differ in dash as well as colour; gaps round
// to 0 within the tie tolerance; a sweep over models too small for some m runs the rest.
#include <gtest/gtest.h>
#include <harness/csv.h>
#include <harness/run_log.h>
#include <harness/run_row.h>
#include <harness/sweep.h>
#include <report/run_report.h>
#include <report/summary.h>
#include <holdfast/text_parsing.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "test_support.h"

using namespace holdfast;
using namespace holdfast::test;

namespace fs = std::filesystem;

namespace {

std::string source(const std::string& path) { return dataset("../" + path); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// summary.md's "Q1 against m and mu": one "### model — label" section per (model, label) of
// table.csv, in one table of all its rows; every figure of the summary embedded once.
void expect_one_section_per_label(const std::string& summary, const std::string& table_csv, const std::string& what) {
  std::set<std::pair<std::string, std::string>> labels;
  const auto table = read_csv_rows(table_csv);
  for (const auto& row : table) labels.insert({row.at("model"), row.at("label")});
  const auto lines = lines_of(summary);
  std::set<std::string> headings;
  std::map<std::string, int> embeds;
  std::size_t sections = 0, label_rows = 0;
  bool in_q1 = false;
  for (const auto& line : lines) {
    if (line.rfind("## ", 0) == 0) in_q1 = line == "## Q1 against m and mu";
    if (in_q1 && line.rfind("### ", 0) == 0) {
      ++sections;
      EXPECT_TRUE(headings.insert(line).second) << what << ": a second section " << line;
    }
    // The rows of the per-label tables: "| m | mu | runs | ..." rows begin with a number.
    if (in_q1 && std::regex_search(line, std::regex("^\\| [0-9]+ \\| "))) ++label_rows;
    static const std::regex embed("!\\[[^\\]]*\\]\\(figures/([^)]+)\\.png\\)");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), embed); it != std::sregex_iterator(); ++it) {
      ++embeds[(*it)[1]];
    }
  }
  EXPECT_EQ(sections, labels.size()) << what;
  EXPECT_EQ(label_rows, table.size()) << what;
  EXPECT_FALSE(embeds.empty()) << what;
  for (const auto& [figure, count] : embeds) EXPECT_EQ(count, 1) << what << ": figure " << figure;
}

// The report of a fresh sweep by flags alone over two 2D models, two solvers: swap and polish
// (polish often ends where swap does: the trace lines that hid each other).
struct FlagsOnlySweep {
  std::string dir;
  FlagsOnlySweep() : dir(temp_dir()) {
    const auto sweep = run_cli({"sweep", "--model", dataset("square.xy"), "--model", dataset("lshape.xy"), "--solver",
                                "swap", "--solver", "polish", "--points", "3-4", "--mu", "0,0.2", "--quiet", "--output",
                                dir + "/run"});
    EXPECT_EQ(sweep.status, 0) << sweep.err;
    const auto report = run_cli({"report", dir + "/run", "-o", dir + "/report", "--no-figures"});
    EXPECT_EQ(report.status, 0) << report.err;
  }
  std::string report(const std::string& file) const { return dir + "/report/" + file; }
};

const FlagsOnlySweep& flags_only_sweep() {
  static const FlagsOnlySweep sweep;
  return sweep;
}

}  // namespace

// Issue 22.9: the committed reports had a section per (model, solver) for each case (144
// sections and 305 embeds of 47 figures in reports/optimum).
TEST(ReportSummary, CommittedSummariesHaveOneSectionPerModelAndSolverAndEachFigureOnce) {
  for (const char* committed : {"reports/examples/smoke-report", "reports/paper", "reports/paper-all-elements",
                                "reports/paper-warm", "reports/optimum"}) {
    if (!fs::exists(source(committed) + "/summary.md")) continue;
    expect_one_section_per_label(read_text(source(committed) + "/summary.md"), source(committed) + "/table.csv",
                                 committed);
  }
}

// The committed summary is what the report writes now, from its findings on (above them the
// summary names the folders and the command it was made with, which differ here).
TEST(ReportSummary, CommittedSummaryIsRegeneratedFromTheFindingsOn) {
  const std::string committed = source("reports/optimum");
  if (!fs::exists(committed + "/summary.md")) GTEST_SKIP() << "no reports/optimum";
  const std::string out = temp_dir() + "/optimum";
  const auto run = run_cli({"report", source("reports/optimum-run"), "-o", out, "--no-figures"});
  ASSERT_EQ(run.status, 0) << run.err;
  auto from_findings = [](const std::string& text) { return text.substr(text.find("## The paper's findings")); };
  EXPECT_EQ(from_findings(read_text(out + "/summary.md")), from_findings(read_text(committed + "/summary.md")))
      << "regenerate with holdfast report reports/optimum-run -o reports/optimum";
  expect_one_section_per_label(read_text(out + "/summary.md"), out + "/table.csv", "regenerated optimum");
}

// Issue 22.10: a sweep of flags alone has no name; the title says what it swept.
TEST(ReportSummary, AFlagsOnlySweepIsTitledByItsModelsAndSolvers) {
  const auto& sweep = flags_only_sweep();
  const std::string summary = read_text(sweep.report("summary.md"));
  EXPECT_TRUE(contains(summary, "\n# Report: square.xy, lshape.xy by swap, polish\n")) << summary.substr(0, 300);
  const auto log = harness::read_run_log(sweep.dir + "/run");
  EXPECT_EQ(report::report_title(log), "square.xy, lshape.xy by swap, polish");
  harness::RunLog named = log;
  named.experiment["name"] = "mine";
  EXPECT_EQ(report::report_title(named), "mine");
}

// Only the findings the log can test get a row; the others are named in one line. findings.csv
// keeps every finding with its verdict.
TEST(ReportSummary, UntestedFindingsAreNamedInOneLine) {
  const auto& sweep = flags_only_sweep();
  const std::string summary = read_text(sweep.report("summary.md"));
  int tested = 0, untested = 0;
  std::string untested_line;
  for (const auto& line : lines_of(summary)) {
    if (line.rfind("Not tested (", 0) == 0) untested_line = line;
  }
  for (const auto& row : read_csv_rows(sweep.report("findings.csv"))) {
    const std::string claim = row.at("claim");
    if (row.at("verdict") == "not tested") {
      ++untested;
      EXPECT_TRUE(contains(untested_line, claim)) << claim;
      EXPECT_FALSE(contains(summary, "| " + claim + " |")) << claim << " has a row of its own";
    } else {
      ++tested;
      EXPECT_TRUE(contains(summary, "| " + claim + " | **" + row.at("verdict") + "**")) << claim;
    }
  }
  EXPECT_GT(untested, 0);  // two small 2D models cannot test the pawn's or the tetrahedron's findings
  EXPECT_GT(tested, 0);
  EXPECT_FALSE(contains(summary, "**not tested**"));
}

// The solvers case by case: each label's best Q1 of each case as a percentage of the case's best
// known Q1, recomputed here from table.csv and cases.csv; one marker type per label, and the
// summary shows the figure once.
TEST(ReportSummary, TheSolversFigureIsRecomputedFromTheTables) {
  const auto& sweep = flags_only_sweep();
  std::map<std::tuple<std::string, std::string, std::string>, double> best;  // model, m, mu
  for (const auto& c : read_csv_rows(sweep.report("cases.csv"))) {
    double b = std::stod(c.at("q1"));
    if (!c.at("best_known_q1").empty()) b = std::max(b, std::stod(c.at("best_known_q1")));
    best[{c.at("model"), c.at("points"), c.at("mu")}] = b;
  }
  std::map<std::string, std::map<std::pair<std::string, std::pair<int, double>>, double>> expected;  // label -> case
  for (const auto& row : read_csv_rows(sweep.report("table.csv"))) {
    const double b = best.at({row.at("model"), row.at("points"), row.at("mu")});
    if (b <= 0) continue;
    expected[row.at("label")][{row.at("model"), {std::stoi(row.at("points")), std::stod(row.at("mu"))}}] =
        100 * std::stod(row.at("q1_best")) / b;
  }
  ASSERT_EQ(expected.size(), 2u);
  const std::string data = read_text(sweep.report("figures/solvers.dat"));
  std::string label;
  std::map<std::string, int> seen;
  for (const auto& line : lines_of(data)) {
    if (line.rfind("# ", 0) == 0 && line.rfind("# case", 0) != 0) label = line.substr(2);
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    double x = 0, percent = 0, mu = 0;
    int m = 0;
    std::string model;
    in >> x >> percent >> std::quoted(model) >> m >> mu;
    ASSERT_TRUE(expected.count(label)) << label;
    const auto it = expected[label].find({model, {m, mu}});
    ASSERT_NE(it, expected[label].end()) << line;
    EXPECT_NEAR(percent, it->second, 1e-6) << line;
    ++seen[label];
  }
  for (const auto& [name, cases] : expected) EXPECT_EQ(seen[name], static_cast<int>(cases.size())) << name;
  const std::string script = read_text(sweep.report("figures/solvers.gp"));
  std::set<std::string> point_types;
  static const std::regex point_type("with points pt ([0-9]+)");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), point_type); it != std::sregex_iterator(); ++it) {
    point_types.insert((*it)[1]);
  }
  EXPECT_EQ(point_types.size(), 2u) << script;
  EXPECT_TRUE(contains(read_text(sweep.report("summary.md")), "](figures/solvers.png)"));
}

// In a trace figure of several labels each label's lines have a dash pattern of their own, the
// same in every panel and in the key.
TEST(ReportSummary, TraceLinesDifferInDashAsWellAsColour) {
  const auto& sweep = flags_only_sweep();
  int figures = 0;
  for (const auto& name : list_dir(sweep.report("figures"))) {
    if (name.rfind("trace-", 0) != 0 || name.substr(name.size() - 3) != ".gp") continue;
    ++figures;
    const std::string script = read_text(sweep.report("figures/" + name));
    std::map<std::string, std::set<std::string>> dashes_of;  // colour -> dash patterns
    static const std::regex line("with lines lw 2 dt ([0-9]+) lc rgb \"(#[0-9a-f]+)\"");
    for (auto it = std::sregex_iterator(script.begin(), script.end(), line); it != std::sregex_iterator(); ++it) {
      dashes_of[(*it)[2]].insert((*it)[1]);
    }
    ASSERT_EQ(dashes_of.size(), 2u) << name;  // swap and polish
    std::set<std::string> all;
    for (const auto& [colour, dashes] : dashes_of) {
      EXPECT_EQ(dashes.size(), 1u) << name << " " << colour;
      all.insert(dashes.begin(), dashes.end());
    }
    EXPECT_EQ(all.size(), 2u) << name;
  }
  EXPECT_GT(figures, 0);
}

// gaps.png: the key in a place of its own, clear of the x axis' label.
TEST(ReportSummary, TheGapFiguresKeyIsClearOfTheAxisLabel) {
  const std::string script = read_text(flags_only_sweep().report("figures/gaps.gp"));
  EXPECT_FALSE(contains(script, "set key below")) << script;
  EXPECT_TRUE(contains(script, "set key at screen 0.5, screen 0.015 center bottom horizontal\nset bmargin 6\n"))
      << script;
}

// Issue 22.13: a Q1 a little above the best known (rounding) gave a gap of -4.44e-16.
TEST(ReportSummary, GapsWithinTheTieToleranceAreZero) {
  EXPECT_EQ(report::reported_gap(-4.440892098500626e-16), 0.0);
  EXPECT_EQ(report::reported_gap(4e-13), 0.0);
  EXPECT_EQ(report::reported_gap(1e-6), 1e-6);
  EXPECT_EQ(report::reported_gap(-1e-6), -1e-6);  // a real excess is shown, not hidden
  for (const char* committed : {"reports/examples/smoke-report", "reports/paper", "reports/paper-all-elements",
                                "reports/paper-warm", "reports/optimum"}) {
    if (!fs::exists(source(committed) + "/gaps.csv")) continue;
    for (const auto& row : read_csv_rows(source(committed) + "/gaps.csv")) {
      EXPECT_GE(std::stod(row.at("min")), 0.0) << committed << " " << row.at("label");
    }
  }
}

// The progress line names a 3D run's cone edges in words; a merge of one folder says "folder".
TEST(ReportSummary, SweepWordingSaysWhatItCounts) {
  harness::RunRow row;
  row.model = "pawn-312.off";
  row.dimension = 3;
  row.points = 7;
  row.mu = 0.1;
  row.cone_edges = 8;
  row.label = "swap";
  row.seed = 1;
  EXPECT_EQ(harness::describe_run(row), "pawn-312.off m 7 mu 0.1 cone edges 8 swap seed 1");
  const std::string dir = temp_dir();
  ASSERT_EQ(run_cli({"sweep", "--model", dataset("square.xy"), "--points", "3", "--quiet", "--output", dir + "/a"}).status,
            0);
  const auto merged = run_cli({"sweep", "merge", dir + "/a", "--output", dir + "/merged"});
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(merged.out.rfind("merged 1 folder into ", 0), 0u) << merged.out;
}

// Issue 22.8: a sweep by flags over every contour with m = 4 to 6 skips the cases a model is too
// small for (the square has 4 segments, the triangle 3), names them, and runs the rest.
TEST(ReportSummary, ASweepSkipsTheCasesAModelIsTooSmallFor) {
  const std::string dir = temp_dir();
  // Run from the temporary folder: a --model outside the working folder is named by its absolute
  // path, as the messages below expect, from whatever folder the test binary was started.
  const fs::path started = fs::current_path();
  fs::current_path(dir);
  struct Back {
    fs::path to;
    ~Back() { fs::current_path(to); }
  } back{started};
  const auto run = run_cli({"sweep", "--model", dataset("triangle.xy"), "--model", dataset("square.xy"), "--model",
                            dataset("lshape.xy"), "--points", "4-6", "--quiet", "--output", dir + "/run"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "skipped, too few elements: " + dataset("triangle.xy") + ": m = 4, 5, 6 (3 elements)"))
      << run.err;
  EXPECT_TRUE(contains(run.err, "skipped, too few elements: " + dataset("square.xy") + ": m = 5, 6 (4 elements)"))
      << run.err;
  std::map<std::string, std::set<int>> ran;
  for (const auto& row : harness::read_run_log(dir + "/run").rows) ran[fs::path(row.model).filename()].insert(row.points);
  EXPECT_EQ(ran.count("triangle.xy"), 0u);
  EXPECT_EQ(ran["square.xy"], (std::set<int>{4}));
  EXPECT_EQ(ran["lshape.xy"], (std::set<int>{4, 5, 6}));
  const auto experiment = nlohmann::json::parse(read_text(dir + "/run/experiment.json"));
  ASSERT_EQ(experiment.at("skipped").size(), 2u);
  // No model can take m = 7: refused as before, naming the first.
  test::expect_usage_error({"sweep", "--model", dataset("triangle.xy"), "--model", dataset("square.xy"), "--points",
                            "7", "--quiet", "--output", dir + "/none"},
                           {"m = 7 exceeds the 3 elements"});
}

// A model whose every run failed (an open mesh swept without --allow-open) has no Q1 to show:
// its row says so with dashes, not with a 0 that would read as "not force closure".
TEST(ReportSummary, ACaseWhoseRunsAllFailedShowsNoQ1) {
  const std::string dir = temp_dir();
  const std::string open = dir + "/open.off";
  write_text(open, "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n");
  const auto run = run_cli({"sweep", "--model", dataset("square.xy"), "--model", open, "--points", "3", "--mu", "0.5",
                            "--solver", "exhaustive", "--quiet", "--output", dir + "/run"});
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(run_cli({"report", dir + "/run", "-o", dir + "/report", "--no-figures"}).status, 0);
  const std::string summary = read_text(dir + "/report/summary.md");
  EXPECT_TRUE(contains(summary, "| 3 | 0.5 | 0 (1 failed) | — | — | — |")) << summary;
  EXPECT_FALSE(contains(summary, "| 0 (1 failed) | 0 |")) << summary;
  // The failure itself, once, with its message.
  EXPECT_TRUE(contains(summary, "\n## Failed runs\n\n1 of the 2 runs failed (status `error`):")) << summary;
  EXPECT_TRUE(contains(summary, "| " + open + " | 1 | ")) << summary;
  EXPECT_TRUE(contains(summary, "--allow-open")) << summary;
}

namespace {

// Type 7 quantile of sorted values (R's default), written out here rather than taken from the report.
double type7(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

// A dataset of many objects: from kSpreadModels models on, the summary opens with the spread over
// the models of each case, recomputed here from table.csv (each model's best Q1); below it, none.
TEST(ReportSummary, ManyModelsGetTheirSpreadAcrossTheModels) {
  const std::string dir = temp_dir();
  std::vector<std::string> sweep = {"sweep", "--points", "3,4", "--mu", "0.2", "--solver", "exhaustive", "--quiet"};
  for (int i = 0; i < report::kSpreadModels; ++i) {
    // Ellipse-like polygons of 4 to 8 vertices, wider each time: Q1 differs from model to model.
    const int n = 4 + i % 5;
    std::string contour;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * k / n;
      contour += format_number((1 + 0.3 * i) * std::cos(t)) + " " + format_number(std::sin(t)) + "\n";
    }
    const std::string path = dir + "/polygon" + std::to_string(i) + ".xy";
    write_text(path, contour);
    if (i > 0) {  // the first model is left out of the smaller sweep
      sweep.push_back("--model");
      sweep.push_back(path);
    }
  }
  std::vector<std::string> fewer = sweep;
  for (const std::string arg : {std::string("--output"), dir + "/fewer"}) fewer.push_back(arg);
  ASSERT_EQ(run_cli(fewer).status, 0);
  ASSERT_EQ(run_cli({"report", dir + "/fewer", "-o", dir + "/fewer-report", "--no-figures"}).status, 0);
  EXPECT_FALSE(contains(read_text(dir + "/fewer-report/summary.md"), "## Across the models"));
  EXPECT_FALSE(fs::exists(dir + "/fewer-report/across_models.csv"));

  for (const std::string arg : {std::string("--model"), dir + "/polygon0.xy", std::string("--output"), dir + "/all"}) {
    sweep.push_back(arg);
  }
  ASSERT_EQ(run_cli(sweep).status, 0);
  ASSERT_EQ(run_cli({"report", dir + "/all", "-o", dir + "/report", "--no-figures"}).status, 0);
  const std::string summary = read_text(dir + "/report/summary.md");
  EXPECT_TRUE(contains(summary, "\n## Across the models\n")) << summary;
  EXPECT_LT(summary.find("## Across the models"), summary.find("## Q1 against m and mu"));

  std::map<int, std::vector<std::pair<double, std::string>>> best_of_m;  // m -> (best Q1, model) per model
  for (const auto& row : read_csv_rows(dir + "/report/table.csv")) {
    best_of_m[std::stoi(row.at("points"))].push_back({std::stod(row.at("q1_best")), row.at("model")});
  }
  const auto spread = read_csv_rows(dir + "/report/across_models.csv");
  ASSERT_EQ(spread.size(), 2u);
  for (const auto& row : spread) {
    auto models = best_of_m.at(std::stoi(row.at("points")));
    ASSERT_EQ(models.size(), static_cast<std::size_t>(report::kSpreadModels));
    std::stable_sort(models.begin(), models.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<double> sorted;
    int closure = 0;
    for (const auto& [q1, model] : models) {
      sorted.push_back(q1);
      closure += q1 > 0;
    }
    EXPECT_EQ(std::stoi(row.at("models")), report::kSpreadModels);
    EXPECT_EQ(std::stoi(row.at("force_closure")), closure);
    EXPECT_EQ(row.at("weakest_model"), models.front().second);
    EXPECT_NEAR(std::stod(row.at("q1_min")), sorted.front(), 1e-9 * sorted.back());
    EXPECT_NEAR(std::stod(row.at("q1_q25")), type7(sorted, 0.25), 1e-9 * sorted.back());
    EXPECT_NEAR(std::stod(row.at("q1_median")), type7(sorted, 0.5), 1e-9 * sorted.back());
    EXPECT_NEAR(std::stod(row.at("q1_q75")), type7(sorted, 0.75), 1e-9 * sorted.back());
    EXPECT_NEAR(std::stod(row.at("q1_max")), sorted.back(), 1e-9 * sorted.back());
    EXPECT_EQ(std::stod(row.at("gap_median")), 0.0);  // exhaustive: every run is its case's optimum
    EXPECT_GT(sorted.back(), sorted.front());
  }

  // Series apart in more than their model (two force norms) are spread apart, and said so.
  std::vector<std::string> norms = {"sweep", "--points", "3", "--mu", "0.2", "--force-norm", "l1,linf", "--solver",
                                    "exhaustive", "--quiet", "--output", dir + "/norms"};
  for (int i = 0; i < report::kSpreadModels; ++i) {
    norms.push_back("--model");
    norms.push_back(dir + "/polygon" + std::to_string(i) + ".xy");
  }
  ASSERT_EQ(run_cli(norms).status, 0);
  ASSERT_EQ(run_cli({"report", dir + "/norms", "-o", dir + "/norms-report", "--no-figures"}).status, 0);
  const auto by_norm = read_csv_rows(dir + "/norms-report/across_models.csv");
  ASSERT_EQ(by_norm.size(), 2u);
  EXPECT_EQ(by_norm[0].at("force_norm"), "l1");
  EXPECT_EQ(by_norm[1].at("force_norm"), "linf");
  for (const auto& row : by_norm) EXPECT_EQ(std::stoi(row.at("models")), report::kSpreadModels);
  EXPECT_LT(std::stod(by_norm[0].at("q1_median")), std::stod(by_norm[1].at("q1_median")));  // linf >= l1
  const std::string norms_summary = read_text(dir + "/norms-report/summary.md");
  EXPECT_TRUE(contains(norms_summary, "| 2D, unit-normal, linf |")) << norms_summary;
}
