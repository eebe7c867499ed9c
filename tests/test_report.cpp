// The report of a run log (src/report/run_report.h, holdfast report): the committed reports are
// what the command writes from their committed run logs, table for table; each finding's verdict
// is recomputed here from cases.csv with the documented criteria, written again independently;
// every figure is a well-formed SVG and a PNG (skipped without gnuplot); bad input is refused
// with one line and leaves no folder behind.
#include <gtest/gtest.h>
#include <harness/csv.h>
#include <report/run_report.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"
#include "test_xml.h"

using namespace holdfast;
using namespace holdfast::test;

namespace fs = std::filesystem;

namespace {

std::string source(const std::string& path) { return test::dataset("../" + path); }

const char* const kTables[] = {"cases.csv", "table.csv", "monotonicity.csv", "gaps.csv", "starts.csv", "time_to_target.csv",
                               "findings.csv"};

// --- The criteria of reports/README.md, recomputed from cases.csv ----------------------------

struct Recomputed {
  std::string verdict = "not tested";
  double measured = NAN;
};

using Line = std::map<int, double>;                        // m -> Q1
using Lines = std::map<std::string, std::map<double, Line>>;  // model -> mu -> line

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

double rise(double a, double b) { return b > 0 ? (b - a) / b : 0.0; }

// R^2 of the least-squares line, 0 when it does not rise (the criteria's convention).
double rising_r2(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - sx / n) * (x[i] - sx / n);
    sxy += (x[i] - sx / n) * (y[i] - sy / n);
    syy += (y[i] - sy / n) * (y[i] - sy / n);
  }
  if (!(sxy > 0)) return 0.0;
  return sxy * sxy / (sxx * syy);
}

std::map<std::string, Recomputed> recompute(const std::vector<std::map<std::string, std::string>>& cases) {
  Lines lines;
  std::map<std::string, int> dimension;
  for (const auto& c : cases) {
    lines[c.at("model")][std::stod(c.at("mu"))][std::stoi(c.at("points"))] = std::stod(c.at("q1"));
    dimension[c.at("model")] = std::stoi(c.at("dimension"));
  }
  std::map<std::string, Recomputed> out;
  auto worst_of = [](Recomputed& r, double value, bool larger_is_worse) {
    if (std::isnan(r.measured) || (larger_is_worse ? value > r.measured : value < r.measured)) r.measured = value;
  };
  // Monotonicity along m and along mu: the largest relative drop.
  for (const bool along_m : {true, false}) {
    Recomputed r;
    int steps = 0, drops = 0;
    double largest = 0;
    for (const auto& [model, by_mu] : lines) {
      std::map<double, std::map<double, double>> grid;  // fixed -> varying -> Q
      for (const auto& [mu, line] : by_mu) {
        for (const auto& [m, q] : line) along_m ? grid[mu][m] = q : grid[m][mu] = q;
      }
      for (const auto& [fixed, line] : grid) {
        for (auto a = line.begin(), b = std::next(a); a != line.end() && b != line.end(); ++a, ++b) {
          ++steps;
          if (a->second > 0 && b->second < a->second * (1 - 1e-9)) {
            ++drops;
            largest = std::max(largest, (a->second - b->second) / a->second);
          }
        }
      }
    }
    if (steps > 0) r = {drops == 0 ? "holds" : "does not hold", largest};
    out[along_m ? "grows-with-m" : "grows-with-mu"] = r;
  }
  // Little gain past 6 (2D, not an ellipse) and past 4 (ellipse).
  for (const bool ellipse : {false, true}) {
    const int past = ellipse ? 4 : 6;
    Recomputed r;
    for (const auto& [model, by_mu] : lines) {
      if (dimension[model] != 2 || (lower(model).find("ellipse") != std::string::npos) != ellipse) continue;
      for (const auto& [mu, line] : by_mu) {
        if (!line.count(past) || line.rbegin()->first <= past) continue;
        double best = -INFINITY;
        for (const auto& [m, q] : line) {
          if (m > past) best = std::max(best, q);
        }
        worst_of(r, rise(line.at(past), best), true);
      }
    }
    if (!std::isnan(r.measured)) r.verdict = r.measured <= 0.10 ? "holds" : "does not hold";
    out[ellipse ? "ellipse-little-gain-past-4" : "2d-little-gain-past-6"] = r;
  }
  auto named = [](const std::string& model, const char* word) { return lower(model).find(word) != std::string::npos; };
  {
    Recomputed r;
    for (const auto& [model, by_mu] : lines) {
      if (!named(model, "tetrahedron")) continue;
      for (const auto& [mu, line] : by_mu) {
        if (line.count(4) && line.count(6)) worst_of(r, rise(line.at(4), line.at(6)), true);
        if (line.count(8) && line.count(10)) worst_of(r, rise(line.at(8), line.at(10)), true);
      }
    }
    if (!std::isnan(r.measured)) r.verdict = r.measured <= 0.05 ? "holds" : "does not hold";
    out["tetrahedron-flat-4-6-and-8-10"] = r;
  }
  {
    Recomputed r;
    for (const auto& [model, by_mu] : lines) {
      if (!named(model, "dodecahedron")) continue;
      for (const auto& [mu, line] : by_mu) {
        if (line.count(5) && line.count(7)) worst_of(r, rise(line.at(5), line.at(7)), false);
      }
    }
    if (!std::isnan(r.measured)) r.verdict = r.measured >= 0.25 ? "holds" : "does not hold";
    out["dodecahedron-large-rise-5-7"] = r;
  }
  {
    Recomputed step, linear;
    for (const auto& [model, by_mu] : lines) {
      if (!named(model, "pawn") || by_mu.size() < 2) continue;
      const Line& low = by_mu.begin()->second;
      if (low.count(6) && low.count(7)) {
        std::vector<double> others;
        for (int m = 4; m < 9; ++m) {
          if (m != 6 && low.count(m) && low.count(m + 1)) others.push_back(low.at(m + 1) - low.at(m));
        }
        if (!others.empty()) {
          double mean = 0;
          for (double o : others) mean += o / static_cast<double>(others.size());
          const double s = low.at(7) - low.at(6);
          worst_of(step, mean > 0 ? s / mean : (s > 0 ? INFINITY : 0.0), false);
        }
      }
      const Line& high = by_mu.rbegin()->second;
      std::vector<double> x, y;
      for (const auto& [m, q] : high) {
        if (m >= 4 && m <= 9) {
          x.push_back(m);
          y.push_back(q);
        }
      }
      if (high.count(4) && high.count(9) && x.size() >= 3) worst_of(linear, rising_r2(x, y), false);
    }
    if (!std::isnan(step.measured)) step.verdict = step.measured >= 2 ? "holds" : "does not hold";
    if (!std::isnan(linear.measured)) linear.verdict = linear.measured >= 0.95 ? "holds" : "does not hold";
    out["pawn-step-6-7-low-friction"] = step;
    out["pawn-linear-4-9-high-friction"] = linear;
  }
  {
    Recomputed r;
    for (const auto& [model, by_mu] : lines) {
      std::map<int, std::pair<std::vector<double>, std::vector<double>>> by_m;
      for (const auto& [mu, line] : by_mu) {
        for (const auto& [m, q] : line) {
          by_m[m].first.push_back(mu);
          by_m[m].second.push_back(q);
        }
      }
      for (const auto& [m, xy] : by_m) {
        if (xy.first.size() >= 3) worst_of(r, rising_r2(xy.first, xy.second), false);
      }
    }
    if (!std::isnan(r.measured)) r.verdict = r.measured >= 0.95 ? "holds" : "does not hold";
    out["linear-in-mu"] = r;
  }
  return out;
}

void expect_findings_recomputed(const std::string& report_dir) {
  const auto recomputed = recompute(read_csv_rows(report_dir + "/cases.csv"));
  const auto findings = read_csv_rows(report_dir + "/findings.csv");
  ASSERT_EQ(findings.size(), 9u);
  for (const auto& f : findings) {
    const std::string& id = f.at("id");
    ASSERT_TRUE(recomputed.count(id)) << id;
    const Recomputed& r = recomputed.at(id);
    EXPECT_EQ(f.at("verdict"), r.verdict) << report_dir << ": " << id;
    if (std::isnan(r.measured)) {
      EXPECT_EQ(f.at("measured"), "") << id;
    } else if (std::isinf(r.measured)) {
      EXPECT_EQ(f.at("measured"), "inf") << id;
    } else {
      EXPECT_NEAR(std::stod(f.at("measured")), r.measured, 1e-8 * std::max(1.0, std::abs(r.measured))) << id;
    }
  }
}

bool is_png(const std::string& path, int* width, int* height) {
  const std::string bytes = read_text(path);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0) {
    return false;
  }
  auto be32 = [&bytes](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  *width = be32(16);
  *height = be32(20);
  return bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
}

report::CaseRow case_row(const std::string& model, int dimension, int m, double mu, double q1) {
  report::CaseRow c;
  c.series.model = model;
  c.label = model;
  c.dimension = dimension;
  c.points = m;
  c.mu = mu;
  c.q1 = q1;
  return c;
}

const report::Finding& finding(const std::vector<report::Finding>& findings, const std::string& id) {
  for (const auto& f : findings) {
    if (f.id == id) return f;
  }
  throw std::runtime_error("no finding " + id);
}

}  // namespace

// The committed reports are what `holdfast report` writes from the committed run logs, with the
// command reports/README.md gives for each (reports/paper with the all-elements sweep as its
// baseline).
TEST(Report, CommittedReportsAreRegeneratedTableForTable) {
  struct Committed {
    std::string log, report, baseline;
  };
  for (const auto& [log, committed, baseline] :
       {Committed{"reports/examples/smoke", "reports/examples/smoke-report", ""},
        Committed{"reports/paper-run", "reports/paper", "reports/paper-all-elements-run"},
        Committed{"reports/paper-all-elements-run", "reports/paper-all-elements", ""},
        Committed{"reports/paper-warm-run", "reports/paper-warm", ""},
        Committed{"reports/optimum-run", "reports/optimum", ""}}) {
    if (!fs::exists(source(committed))) continue;
    const std::string out = temp_dir() + "/report";
    std::vector<std::string> args{"report", source(log), "-o", out, "--no-figures"};
    if (!baseline.empty()) args.insert(args.end(), {"--baseline", source(baseline)});
    const auto run = run_cli(args);
    ASSERT_EQ(run.status, 0) << run.err;
    std::vector<std::string> tables(std::begin(kTables), std::end(kTables));
    if (!baseline.empty()) tables.push_back("baseline.csv");
    for (const auto& table : tables) {
      EXPECT_EQ(read_text(out + "/" + table), read_text(source(committed) + "/" + table))
          << committed << "/" << table << " differs from what the report writes now; regenerate with holdfast report "
          << log << (baseline.empty() ? "" : " --baseline " + baseline) << " -o " << committed;
    }
    EXPECT_EQ(fs::exists(source(committed) + "/baseline.csv"), !baseline.empty()) << committed;
    // The same files: a table the report writes now (across_models.csv, say) would be one the
    // committed report lacks.
    EXPECT_EQ(list_dir(out), list_dir(source(committed))) << committed;
    // The same figures, drawn from the same data.
    const auto names = list_dir(out + "/figures");
    for (const auto& name : names) {
      if (name.size() > 4 && (name.substr(name.size() - 4) == ".dat" || name.substr(name.size() - 3) == ".gp")) {
        EXPECT_EQ(read_text(out + "/figures/" + name), read_text(source(committed) + "/figures/" + name)) << name;
      }
    }
    // And no figure left over from an earlier version of the report.
    for (const auto& name : list_dir(source(committed) + "/figures")) {
      const std::string stem = name.substr(0, name.rfind('.'));
      EXPECT_TRUE(std::find(names.begin(), names.end(), stem + ".gp") != names.end() || name == "render.gp")
          << committed << "/figures/" << name << " is not a figure of the report";
    }
    EXPECT_TRUE(contains(read_text(out + "/summary.md"), "The figures were not rendered here: --no-figures"));
  }
}

TEST(Report, EachVerdictFollowsFromTheTable) {
  expect_findings_recomputed(source("reports/examples/smoke-report"));
  if (fs::exists(source("reports/paper/cases.csv"))) expect_findings_recomputed(source("reports/paper"));
}

// The table the findings read is the best Q1 of each case over every run of the log.
TEST(Report, CasesAreTheBestRunOfEachCase) {
  const auto log = harness::read_run_log(source("reports/examples/smoke"));
  const auto report = report::analyse(log);
  std::map<std::tuple<std::string, int, double>, double> best;
  for (const auto& row : log.rows) {
    auto& b = best[{row.model, row.points, row.mu}];
    b = std::max(b, row.quality.q1);
  }
  ASSERT_EQ(report.cases.size(), best.size());
  for (const auto& c : report.cases) EXPECT_EQ(c.q1, (best[{c.series.model, c.points, c.mu}])) << c.label;
  for (const auto& g : report.gaps) {
    const auto runs = std::count_if(log.rows.begin(), log.rows.end(), [&](const auto& row) { return row.label == g.label; });
    EXPECT_EQ(g.runs, runs) << g.label;  // every run of the smoke sweep has a positive best known Q1
    EXPECT_LE(g.gap.min, g.gap.median);
    EXPECT_LE(g.gap.median, g.gap.max);
  }
}

TEST(Report, FindingsHoldAndFailByTheirThresholds) {
  std::vector<report::CaseRow> cases;
  // A pawn: a step 6 -> 7 at mu 0.1, a straight line at mu 0.5.
  const std::map<int, double> low{{4, 0.10}, {5, 0.11}, {6, 0.12}, {7, 0.20}, {8, 0.21}, {9, 0.22}};
  for (const auto& [m, q] : low) {
    cases.push_back(case_row("pawn-312.off", 3, m, 0.1, q));
    cases.push_back(case_row("pawn-312.off", 3, m, 0.5, 0.1 * m));
  }
  // A tetrahedron rising 10 % from 4 to 6.
  cases.push_back(case_row("tetrahedron.off", 3, 4, 0.1, 0.9));
  cases.push_back(case_row("tetrahedron.off", 3, 6, 0.1, 1.0));
  // A square gaining 5 % past 6, then dropping.
  cases.push_back(case_row("square.xy", 2, 6, 0.1, 0.95));
  cases.push_back(case_row("square.xy", 2, 7, 0.1, 1.0));
  cases.push_back(case_row("square.xy", 2, 8, 0.1, 0.9));
  const auto findings = report::assess_findings(cases);

  EXPECT_EQ(finding(findings, "pawn-step-6-7-low-friction").verdict, report::Verdict::holds);
  EXPECT_NEAR(*finding(findings, "pawn-step-6-7-low-friction").measured, 0.08 / 0.01, 1e-9);
  EXPECT_EQ(finding(findings, "pawn-linear-4-9-high-friction").verdict, report::Verdict::holds);
  EXPECT_NEAR(*finding(findings, "pawn-linear-4-9-high-friction").measured, 1.0, 1e-12);
  const auto& flat = finding(findings, "tetrahedron-flat-4-6-and-8-10");
  EXPECT_EQ(flat.verdict, report::Verdict::does_not_hold);
  EXPECT_NEAR(*flat.measured, 0.1, 1e-12);
  EXPECT_TRUE(contains(flat.detail, "10 %")) << flat.detail;
  EXPECT_EQ(finding(findings, "2d-little-gain-past-6").verdict, report::Verdict::holds);
  EXPECT_NEAR(*finding(findings, "2d-little-gain-past-6").measured, 0.05, 1e-12);
  const auto& grows = finding(findings, "grows-with-m");
  EXPECT_EQ(grows.verdict, report::Verdict::does_not_hold);
  EXPECT_NEAR(*grows.measured, 0.1, 1e-12);  // the square, 1.0 -> 0.9
  EXPECT_TRUE(contains(grows.detail, "square.xy")) << grows.detail;
  EXPECT_EQ(finding(findings, "dodecahedron-large-rise-5-7").verdict, report::Verdict::not_tested);
  EXPECT_FALSE(finding(findings, "dodecahedron-large-rise-5-7").measured.has_value());
  // Only the pawn has three values of mu... it has two: linearity in mu is untested.
  EXPECT_EQ(finding(findings, "linear-in-mu").verdict, report::Verdict::not_tested);

  // A pawn with a gentle 6 -> 7 and a bent high-friction line: both fail.
  std::vector<report::CaseRow> gentle;
  for (int m = 4; m <= 9; ++m) {
    gentle.push_back(case_row("pawn-1248.off", 3, m, 0.01, 0.01 * m));
    gentle.push_back(case_row("pawn-1248.off", 3, m, 0.25, m <= 6 ? 0.1 * m : 0.6));
  }
  const auto bent = report::assess_findings(gentle);
  EXPECT_EQ(finding(bent, "pawn-step-6-7-low-friction").verdict, report::Verdict::does_not_hold);
  EXPECT_NEAR(*finding(bent, "pawn-step-6-7-low-friction").measured, 1.0, 1e-9);
  EXPECT_EQ(finding(bent, "pawn-linear-4-9-high-friction").verdict, report::Verdict::does_not_hold);
  EXPECT_LT(*finding(bent, "pawn-linear-4-9-high-friction").measured, 0.95);
}

TEST(Report, FindingsAreAboutTheReferenceObjectsByTheirDeclaredNames) {
  EXPECT_EQ(report::reference_object("datasets/pawn-1248.off"), "pawn");
  EXPECT_EQ(report::reference_object("elsewhere/pawn-312.off"), "pawn");
  EXPECT_EQ(report::reference_object("tetrahedron-256.off"), "tetrahedron");
  EXPECT_EQ(report::reference_object("datasets/ellipse-2x1-400.xy"), "ellipse-2x1");
  EXPECT_EQ(report::reference_object("datasets/cube.off"), "");
  EXPECT_EQ(report::reference_object("my-pawn.off"), "");
  // Every reference object of the table is a file of datasets/.
  for (const char* file : {"rectangle-3x1.xy", "rectangle-3x1-256.xy", "ellipse-2x1-400.xy", "tetrahedron.off",
                           "tetrahedron-256.off", "dodecahedron-60.off", "dodecahedron-960.off", "pawn-312.off",
                           "pawn-1248.off"}) {
    EXPECT_TRUE(fs::exists(test::dataset(file))) << file;
    EXPECT_NE(report::reference_object(file), "") << file;
  }
  // A model whose file name merely contains "pawn" is not the pawn: the pawn's findings are
  // not tested on it.
  std::vector<report::CaseRow> cases;
  for (int m = 4; m <= 9; ++m) {
    cases.push_back(case_row("my-pawn.off", 3, m, 0.01, 0.01 * m));
    cases.push_back(case_row("my-pawn.off", 3, m, 0.25, 0.1 * m));
  }
  const auto findings = report::assess_findings(cases);
  EXPECT_EQ(finding(findings, "pawn-step-6-7-low-friction").verdict, report::Verdict::not_tested);
  EXPECT_EQ(finding(findings, "pawn-linear-4-9-high-friction").verdict, report::Verdict::not_tested);
}

TEST(Report, EveryFigureIsAValidSvgAndPng) {
  if (report::find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string out = temp_dir() + "/report";
  const auto run = run_cli({"report", source("reports/examples/smoke"), "-o", out});
  ASSERT_EQ(run.status, 0) << run.err;
  int figures = 0;
  const std::string summary = read_text(out + "/summary.md");
  for (const auto& name : list_dir(out + "/figures")) {
    if (name.size() < 4 || name.substr(name.size() - 3) != ".gp" || name == "render.gp") continue;
    const std::string base = out + "/figures/" + name.substr(0, name.size() - 3);
    ++figures;
    const auto root = test::xml::parse_xml(read_text(base + ".svg"));
    EXPECT_EQ(root.name, "svg") << base;
    EXPECT_FALSE(test::xml::all_text(root).empty()) << base;  // titles, labels, the key
    int width = 0, height = 0;
    EXPECT_TRUE(is_png(base + ".png", &width, &height)) << base;
    EXPECT_TRUE(width == 720 || width == 1080) << base << " " << width;
    EXPECT_GE(height, 400) << base;
    const std::string file = fs::path(base).filename().string();
    EXPECT_TRUE(contains(summary, "figures/" + file + ".png")) << file << " is not shown in the summary";
  }
  EXPECT_EQ(figures, 26);  // 4 models x 3 labels x Q1 against m, 2 heat maps, the gaps, the solvers, 6 traces
  const auto q1 = test::xml::parse_xml(read_text(out + "/figures/q1-m-lshape.xy-swap.svg"));
  const std::string text = test::xml::all_text(q1);
  EXPECT_TRUE(contains(text, "lshape.xy: Q1 against m")) << text;
  EXPECT_TRUE(contains(text, "mu = 0.5")) << text;
  EXPECT_TRUE(contains(text, "m, number of contact points")) << text;
}

// A trace figure's data: per mu and label, the median, minimum and maximum over the seeds only
// (not over other values of mu), recomputed here from the run log's traces as reports/README.md
// describes them.
TEST(Report, TraceFiguresSpreadOverSeedsOnly) {
  const std::string log_dir = source("reports/optimum-run");
  if (!fs::exists(log_dir)) GTEST_SKIP() << "no optimum run log";
  const auto log = harness::read_run_log(log_dir);
  const std::string out = temp_dir() + "/report";
  ASSERT_EQ(run_cli({"report", log_dir, "-o", out, "--no-figures"}).status, 0);
  const std::string model = "datasets/pawn-312.off";
  const int m = 5;
  const std::string dat = read_text(out + "/figures/trace-pawn-312.off-candidates-0-311-12-m5.dat");
  ASSERT_FALSE(dat.empty());

  // The blocks: "# LABEL, mu = MU: ...", "# evaluations|seconds median min max seeds", rows.
  struct Block {
    std::string label, axis;
    double mu = 0;
    std::map<double, std::vector<double>> last_row_at;  // x -> median min max seeds (the last row at x)
  };
  std::vector<Block> blocks;
  std::istringstream lines(dat);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("# ", 0) == 0 && line.find(", mu = ") != std::string::npos) {
      Block b;
      b.label = line.substr(2, line.find(", mu = ") - 2);
      b.mu = std::stod(line.substr(line.find(", mu = ") + 7));
      blocks.push_back(b);
    } else if (line.rfind("# ", 0) == 0) {
      ASSERT_FALSE(blocks.empty()) << line;
      blocks.back().axis = line.substr(2, line.find(' ', 2) - 2);
    } else if (!line.empty()) {
      std::istringstream fields(line);
      double x = 0;
      std::vector<double> values(4);
      fields >> x >> values[0] >> values[1] >> values[2] >> values[3];
      blocks.back().last_row_at[x] = values;
    }
  }
  ASSERT_EQ(blocks.size(), 2u * 3 * 3);  // (evaluations, seconds) x 3 labels x mu 0.05, 0.1, 0.2

  for (const auto& b : blocks) {
    SCOPED_TRACE(b.label + " mu " + std::to_string(b.mu) + " " + b.axis);
    const bool by_seconds = b.axis == "seconds";
    ASSERT_TRUE(by_seconds || b.axis == "evaluations");
    // Each seed's best value so far, in percent of the case's best known Q1, to the run's end.
    std::vector<std::vector<std::pair<double, double>>> seeds;
    for (const auto& row : log.rows) {
      if (row.model != model || row.points != m || row.label != b.label || std::abs(row.mu - b.mu) > 1e-12) continue;
      std::vector<std::pair<double, double>> trace;
      const auto traced = log.traces.find(row.run_id);
      if (traced == log.traces.end() || traced->second.empty()) continue;  // drawn from traces only
      for (const auto& p : traced->second) {
        const double x = by_seconds ? p.seconds : static_cast<double>(p.evaluations);
        trace.emplace_back(x, 100 * p.value / *row.best_known_q1);
      }
      const double end = by_seconds ? row.seconds : static_cast<double>(row.evaluations);
      trace.emplace_back(std::max(trace.back().first, end), trace.back().second);
      for (auto& point : trace) point.first = std::max(point.first, by_seconds ? 1e-7 : 1.0);
      seeds.push_back(trace);
    }
    ASSERT_EQ(seeds.size(), b.label == "exhaustive" ? 1u : 3u);  // the seeds of this mu alone
    std::set<double> xs;
    for (const auto& trace : seeds) {
      for (const auto& point : trace) xs.insert(point.first);
    }
    ASSERT_EQ(b.last_row_at.size(), xs.size());
    for (double x : xs) {
      std::vector<double> values;
      for (const auto& trace : seeds) {
        std::optional<double> value;
        for (const auto& point : trace) {
          if (point.first <= x) value = point.second;
        }
        if (value) values.push_back(*value);
      }
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size();
      const double median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
      const auto it = std::find_if(b.last_row_at.begin(), b.last_row_at.end(),
                                   [x](const auto& entry) { return std::abs(entry.first - x) <= 1e-9 * x; });
      ASSERT_NE(it, b.last_row_at.end()) << x;
      const auto& row = it->second;
      auto near = [](double value) { return 1e-9 * std::max(1.0, std::abs(value)); };  // 10 digits written
      EXPECT_NEAR(row[0], median, near(median)) << x;
      EXPECT_NEAR(row[1], values.front(), near(values.front())) << x;
      EXPECT_NEAR(row[2], values.back(), near(values.back())) << x;
      EXPECT_EQ(row[3], static_cast<double>(n)) << x;
    }
  }
}

// --baseline: baseline.csv sets each case's best Q1 beside the baseline's, recomputed here from
// the runs.csv of both run logs; the summary's per-model line follows from it.
TEST(Report, BaselineTableIsRecomputedFromBothRunLogs) {
  const std::string run_dir = source("reports/paper-run"), baseline_dir = source("reports/paper-all-elements-run");
  if (!fs::exists(run_dir) || !fs::exists(baseline_dir)) GTEST_SKIP() << "no paper run logs";
  const std::string out = temp_dir() + "/report";
  const auto run = run_cli({"report", run_dir, "--baseline", baseline_dir, "-o", out, "--no-figures"});
  ASSERT_EQ(run.status, 0) << run.err;

  struct Case {
    double q1 = -INFINITY;
    int runs = 0;
    long long evaluations = 0;
    double seconds = 0;
  };
  using Key = std::tuple<std::string, int, double>;  // model file, m, mu
  auto cases_of = [](const std::string& dir) {
    std::map<Key, Case> cases;
    for (const auto& row : read_csv_rows(dir + "/runs.csv")) {
      EXPECT_TRUE(row.at("refine") == "0" && row.at("candidates").empty());  // the model's name is its file's
      if (row.at("status") == "error" || row.at("status") == "skipped") continue;
      const Key key{fs::path(row.at("model")).filename().string(), std::stoi(row.at("points")),
                    std::stod(row.at("mu"))};
      Case& c = cases[key];
      c.q1 = std::max(c.q1, std::stod(row.at("q1")));
      ++c.runs;
      c.evaluations += std::stoll(row.at("evaluations"));
      c.seconds += std::stod(row.at("seconds"));
    }
    return cases;
  };
  const auto here = cases_of(run_dir), there = cases_of(baseline_dir);
  const auto table = read_csv_rows(out + "/baseline.csv");
  std::set<Key> keys;
  for (const auto& [key, c] : here) keys.insert(key);
  for (const auto& [key, c] : there) keys.insert(key);
  ASSERT_EQ(table.size(), keys.size());
  auto near = [](double value) { return 1e-9 * std::max(1e-12, std::abs(value)); };  // 10 digits written
  std::map<std::string, std::vector<double>> by_model;                               // relative differences
  for (const auto& row : table) {
    const Key key{row.at("model"), std::stoi(row.at("points")), std::stod(row.at("mu"))};
    SCOPED_TRACE(row.at("model") + " m " + row.at("points") + " mu " + row.at("mu"));
    ASSERT_TRUE(here.count(key) && there.count(key));  // the two sweeps have the same cases
    const Case& a = here.at(key);
    const Case& b = there.at(key);
    EXPECT_NEAR(std::stod(row.at("q1")), a.q1, near(a.q1));
    EXPECT_NEAR(std::stod(row.at("baseline_q1")), b.q1, near(b.q1));
    EXPECT_NEAR(std::stod(row.at("difference")), a.q1 - b.q1, 1e-9 * std::max(a.q1, b.q1));
    const double relative = (a.q1 - b.q1) / b.q1;
    EXPECT_NEAR(std::stod(row.at("relative_difference")), relative, 1e-9 * std::max(1.0, std::abs(relative)));
    EXPECT_EQ(std::stoi(row.at("runs")), a.runs);
    EXPECT_EQ(std::stoi(row.at("baseline_runs")), b.runs);
    EXPECT_EQ(std::stoll(row.at("evaluations")), a.evaluations);
    EXPECT_EQ(std::stoll(row.at("baseline_evaluations")), b.evaluations);
    EXPECT_NEAR(std::stod(row.at("seconds")), a.seconds, near(a.seconds));
    EXPECT_NEAR(std::stod(row.at("baseline_seconds")), b.seconds, near(b.seconds));
    by_model[row.at("model")].push_back(relative);
  }
  // The summary: per model, the cases in both, lower, equal, higher and the mean difference.
  const std::string summary = read_text(out + "/summary.md");
  EXPECT_TRUE(contains(summary, "## Against the baseline")) << summary;
  for (const auto& [model, differences] : by_model) {
    int lower = 0, equal = 0, higher = 0;
    double sum = 0;
    for (double d : differences) {
      lower += d < -1e-9;
      higher += d > 1e-9;
      equal += std::abs(d) <= 1e-9;
      sum += d;
    }
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.3g %%", 100 * sum / differences.size() + 0.0);
    const std::string line = "| " + model + " | " + std::to_string(differences.size()) + " | " + std::to_string(lower) +
                             " | " + std::to_string(equal) + " | " + std::to_string(higher) + " | " + mean + " |";
    EXPECT_TRUE(contains(summary, line)) << line;
  }
  // The visit caps cost quality on the dodecahedron and the pawn only, and never gain.
  for (const auto& [model, differences] : by_model) {
    const bool capped = contains(model, "dodecahedron") || contains(model, "pawn");
    EXPECT_EQ(*std::min_element(differences.begin(), differences.end()) < -1e-9, capped) << model;
    EXPECT_LE(*std::max_element(differences.begin(), differences.end()), 1e-9) << model;
  }
}

// The baseline's figures, one per model: committed for reports/paper, and drawn now for a log
// against itself.
TEST(Report, BaselineFiguresAreValidSvgAndPng) {
  const std::string committed = source("reports/paper");
  if (fs::exists(committed + "/baseline.csv")) {
    std::set<std::string> models;
    for (const auto& row : read_csv_rows(committed + "/baseline.csv")) models.insert(row.at("model"));
    const std::string summary = read_text(committed + "/summary.md");
    for (const auto& model : models) {
      const std::string base = committed + "/figures/baseline-" + model;  // the slug of these names
      const auto root = test::xml::parse_xml(read_text(base + ".svg"));
      EXPECT_EQ(root.name, "svg") << base;
      const std::string text = test::xml::all_text(root);
      EXPECT_TRUE(contains(text, model + ": the best Q1 of each case")) << text;
      EXPECT_TRUE(contains(text, "m, number of contact points")) << text;
      EXPECT_TRUE(contains(text, "relative difference (%)")) << text;
      EXPECT_TRUE(contains(text, "paper-all-elements-run")) << text;
      int width = 0, height = 0;
      EXPECT_TRUE(is_png(base + ".png", &width, &height)) << base;
      EXPECT_EQ(width, 1080) << base;
      EXPECT_TRUE(contains(summary, "figures/baseline-" + model + ".png")) << model;
    }
  }
  if (report::find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string smoke = source("reports/examples/smoke");
  const std::string out = temp_dir() + "/report";
  const auto run = run_cli({"report", smoke, "--baseline", smoke, "-o", out});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "baseline     ")) << run.out;
  int figures = 0;
  for (const auto& name : list_dir(out + "/figures")) {
    if (name.rfind("baseline-", 0) != 0 || name.substr(name.size() - 3) != ".gp") continue;
    ++figures;
    const std::string base = out + "/figures/" + name.substr(0, name.size() - 3);
    EXPECT_EQ(test::xml::parse_xml(read_text(base + ".svg")).name, "svg") << base;
    int width = 0, height = 0;
    EXPECT_TRUE(is_png(base + ".png", &width, &height)) << base;
  }
  EXPECT_EQ(figures, 4);  // the smoke sweep's four models
  for (const auto& row : read_csv_rows(out + "/baseline.csv"))
    EXPECT_EQ(row.at("relative_difference"), "0") << row.at("model");
}

// Issue 22.2: a sweep stopped at 20 of its 60 runs is reported, but the summary says first that
// the log is incomplete, and every finding is marked as resting on partial data.
TEST(Report, AnIncompleteLogSaysSoFirst) {
  const std::string dir = temp_dir();
  const std::string smoke = source("reports/examples/smoke");
  fs::create_directory(dir + "/cut");
  std::istringstream rows(read_text(smoke + "/runs.jsonl"));
  std::string line, kept;
  for (int i = 0; i < 20 && std::getline(rows, line); ++i) kept += line + "\n";
  test::write_text(dir + "/cut/runs.jsonl", kept);
  fs::copy_file(smoke + "/traces.jsonl", dir + "/cut/traces.jsonl");
  auto experiment = nlohmann::json::parse(read_text(smoke + "/experiment.json"));
  ASSERT_EQ(experiment.at("plan_runs"), 60);
  experiment["status"] = "interrupted";
  test::write_text(dir + "/cut/experiment.json", experiment.dump(2));

  const auto run = run_cli({"report", dir + "/cut", "-o", dir + "/report", "--no-figures"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("incomplete   20 of the sweep's 60 planned runs recorded: the findings are on partial data\n", 0),
            0u)
      << run.out;
  EXPECT_TRUE(contains(run.out, "(partial data)\n")) << run.out;
  const std::string summary = read_text(dir + "/report/summary.md");
  EXPECT_EQ(summary.find("# Report: smoke\n\n**Incomplete run log: 20 of the sweep's 60 planned runs are recorded (the "
                         "sweep was interrupted: holdfast sweep --resume continues it); the findings are on partial "
                         "data.**\n\nFrom the run log"),
            summary.find("# Report: "))
      << summary;
  const auto findings = read_csv_rows(dir + "/report/findings.csv");
  std::size_t marked = 0;
  for (const auto& row : findings) marked += contains(summary, "**" + row.at("verdict") + "** (partial data) |");
  EXPECT_GT(marked, 0u) << summary;

  // The complete log's report says nothing of the kind.
  const auto whole = run_cli({"report", smoke, "-o", dir + "/whole", "--no-figures"});
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_FALSE(contains(whole.out, "partial")) << whole.out;
  EXPECT_FALSE(contains(read_text(dir + "/whole/summary.md"), "partial data"));
  EXPECT_FALSE(contains(read_text(dir + "/whole/summary.md"), "Incomplete run log"));
}

TEST(Report, BadInputIsRefusedWithOneLine) {
  const std::string dir = temp_dir();
  fs::create_directory(dir + "/empty-log");
  test::write_text(dir + "/empty-log/runs.jsonl", "");
  fs::create_directory(dir + "/other");
  test::write_text(dir + "/other/notes.txt", "keep me");
  const std::string smoke = source("reports/examples/smoke");
  struct Case {
    std::vector<std::string> args;
    std::string part;
  };
  const std::vector<Case> cases{
      {{"report", dir + "/no-such-log", "-o", dir + "/r1"}, "no-such-log"},
      {{"report", dir + "/empty-log", "-o", dir + "/r2"}, "empty-log"},
      {{"report", smoke, "-o", dir + "/other"}, "other"},
      {{"report", smoke, "-o", dir + "/other/notes.txt"}, "not a folder"},
      {{"report", smoke}, "--output"},
      // A baseline that is not a run log: missing, a file, a folder of other files, no runs.
      {{"report", smoke, "--baseline", dir + "/no-such-log", "-o", dir + "/r3"},
       "--baseline " + dir + "/no-such-log: no such folder"},
      {{"report", smoke, "--baseline", dir + "/other/notes.txt", "-o", dir + "/r4"},
       "--baseline " + dir + "/other/notes.txt: is a file"},
      {{"report", smoke, "--baseline", dir + "/other", "-o", dir + "/r5"},
       "--baseline " + dir + "/other: not a run log"},
      {{"report", smoke, "--baseline", dir + "/empty-log", "-o", dir + "/r6"},
       "--baseline " + dir + "/empty-log: the run log has no runs"},
      // A gnuplot the user named that does not exist is a mistake, not a missing installation.
      {{"report", smoke, "-o", dir + "/r7", "--gnuplot", dir + "/no-gnuplot"},
       "--gnuplot " + dir + "/no-gnuplot: no such program (or not executable)"},
      {{"report", smoke, "-o", dir + "/r8", "--gnuplot", "no-such-gnuplot-here"},
       "--gnuplot no-such-gnuplot-here: no such program on PATH"},
  };
  for (const auto& c : cases) {
    const auto run = run_cli(c.args);
    EXPECT_EQ(run.status, 2) << c.part << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(contains(run.err, c.part)) << run.err;
  }
  EXPECT_EQ(read_text(dir + "/other/notes.txt"), "keep me");
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"empty-log", "other"}));

  // An earlier report is replaced whole; without gnuplot on PATH (no --gnuplot) the data and
  // scripts are still there, with a note.
  const char* path = std::getenv("PATH");
  const std::string saved_path = path ? path : "";
  setenv("PATH", (dir + "/other").c_str(), 1);  // a folder without gnuplot
  const auto first = run_cli({"report", smoke, "-o", dir + "/r"});
  setenv("PATH", saved_path.c_str(), 1);
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.err, "holdfast report: figures not drawn: gnuplot was not found (apt-get install gnuplot-nox)\n");
  EXPECT_TRUE(contains(first.err, "figures not drawn")) << first.err;
  EXPECT_TRUE(fs::exists(dir + "/r/figures/q1-m-square.xy-swap.gp"));
  EXPECT_FALSE(fs::exists(dir + "/r/figures/q1-m-square.xy-swap.svg"));
  test::write_text(dir + "/r/stale.txt", "from before");
  ASSERT_EQ(run_cli({"report", smoke, "-o", dir + "/r", "--no-figures"}).status, 0);
  EXPECT_FALSE(fs::exists(dir + "/r/stale.txt"));
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"empty-log", "other", "r"}));
}
