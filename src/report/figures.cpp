#include "report/figures.h"

#include "report/format.h"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace holdfast::report {
namespace {

namespace fs = std::filesystem;

// Colours of the lines, one per mu or per label (Okabe and Ito's colour-blind safe set).
const std::vector<std::string> kLineColours{"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00",
                                            "#56b4e9", "#000000", "#f0e442"};

// For a figure's title, which must fit its width: the label and the solver only.
std::string solver_phrase(const LabelRow& r) {
  return "solver " + r.label + (r.label != r.solver ? " (" + r.solver + ")" : "");
}

// Q1 against m, one line per mu; and the heat map over m and mu; for one series and label.
void q1_figures(const std::vector<const LabelRow*>& rows, std::vector<Figure>& figures) {
  const LabelRow& first = *rows.front();
  std::map<double, std::map<int, double>> by_mu;
  std::set<int> ms;
  for (const auto* r : rows) {
    if (r->runs == 0) continue;
    by_mu[r->mu][r->points] = r->q1_best;
    ms.insert(r->points);
  }
  if (by_mu.empty()) return;
  const std::string base = slug(first.model_label) + "-" + slug(first.label);
  const std::string seeds = fmt::format("best of {} run{} per point", first.runs + first.failed,
                                        first.runs + first.failed == 1 ? "" : "s");

  Figure lines{"q1-m-" + base, "", "", ""};
  lines.caption = fmt::format("{}: Q1 against m, one line per mu ({})", first.model_label, first.label);
  std::string plot;
  std::size_t index = 0;
  for (const auto& [mu, by_m] : by_mu) {
    add_line(lines, plot, index, fmt::format("# mu = {}\n# m q1\n", number(mu)), by_m, "pt 7 ps 0.9",
             line_colour(index), "mu = " + short_number(mu));
  }
  lines.script = preamble(fmt::format("{}: Q1 against m\n{}; {}", first.model_label, solver_phrase(first), seeds));
  lines.script += "set xlabel \"m, number of contact points\"\nset ylabel \"Q1 (dimensionless: torques scaled by "
                  "lambda)\"\nset key left top title \"friction\"\nset xtics 1\nset offsets 0.3, 0.3, graph 0.05, "
                  "graph 0.05\nset yrange [0:*]\n" +
                  plot + "\n";
  figures.push_back(std::move(lines));

  if (by_mu.size() < 2 || ms.size() < 2) return;  // a map of one row or column says nothing more
  Figure heat{"q1-map-" + base, "", "", ""};
  heat.caption = fmt::format("{}: Q1 over m and mu ({})", first.model_label, first.label);
  std::vector<int> m_values(ms.begin(), ms.end());
  std::vector<double> mu_values;
  for (const auto& [mu, by_m] : by_mu) mu_values.push_back(mu);
  heat.data = "# m_index mu_index q1 label (m and mu are the tics of the axes)\n";
  double largest = 0;
  for (std::size_t i = 0; i < m_values.size(); ++i) {
    for (std::size_t j = 0; j < mu_values.size(); ++j) {
      const auto& line = by_mu.at(mu_values[j]);
      const auto it = line.find(m_values[i]);
      if (it != line.end()) largest = std::max(largest, it->second);
      heat.data += it == line.end() ? fmt::format("{} {} NaN \"-\"\n", i, j)
                                    : fmt::format("{} {} {} \"{}\"\n", i, j, number(it->second), short_number(it->second));
    }
    heat.data += "\n";
  }
  std::string xtics, ytics;
  for (std::size_t i = 0; i < m_values.size(); ++i) xtics += fmt::format("{}\"{}\" {}", i ? ", " : "", m_values[i], i);
  for (std::size_t j = 0; j < mu_values.size(); ++j) {
    ytics += fmt::format("{}\"{}\" {}", j ? ", " : "", short_number(mu_values[j]), j);
  }
  heat.script = preamble(fmt::format("{}: Q1 over m and mu\n{}; {}", first.model_label, solver_phrase(first), seeds));
  heat.script += fmt::format(
      "set xlabel \"m, number of contact points\"\nset ylabel \"friction coefficient mu\"\nset cblabel \"Q1 "
      "(dimensionless)\"\nset xtics ({})\nset ytics ({})\nset xrange [-0.5:{}]\nset yrange [-0.5:{}]\nset cbrange "
      "[0:{}]\nset grid noxtics noytics\nunset key\nset tics out nomirror\nset palette defined (0 \"#440154\", 0.25 "
      "\"#3b528b\", 0.5 \"#21918c\", 0.75 \"#5ec962\", 1 \"#fde725\")\nset style textbox opaque noborder\n"
      "plot {} using 1:2:3 with image, '' using 1:2:4 with labels boxed font \",9\"\n",
      xtics, ytics, m_values.size() - 0.5, mu_values.size() - 0.5, number(largest > 0 ? largest : 1.0),
      quoted(heat.name + ".dat"));
  figures.push_back(std::move(heat));
}

Figure gap_figure(const std::vector<GapRow>& gaps) {
  Figure f{"gaps", "The gap to the best known Q1, per solver label: the fraction of runs within each gap", "", ""};
  std::string plot;
  double largest = 0;
  std::size_t index = 0;
  for (const auto& g : gaps) {
    if (g.sorted.empty()) continue;
    f.data += "# " + g.label + "\n# gap_percent fraction_of_runs_within\n";
    f.data += fmt::format("0 {}\n", number(0.0));
    for (std::size_t i = 0; i < g.sorted.size(); ++i) {
      f.data += fmt::format("{} {}\n", number(100 * g.sorted[i]), number(static_cast<double>(i + 1) / g.sorted.size()));
      largest = std::max(largest, 100 * g.sorted[i]);
    }
    f.data += "\n\n";
    plot += fmt::format("{}{} index {} using 1:2 with steps lw 2 lc rgb {} title {}", index ? ", \\\n     " : "plot ",
                        quoted("gaps.dat"), index, quoted(line_colour(index)),
                        quoted(fmt::format("{} ({} runs)", g.label, g.runs)));
    ++index;
  }
  if (index == 0) return {};
  f.script = preamble("Gap to the best known Q1 of each case, per solver\n(gap = 1 - Q1 / best known; 0 = as good as "
                      "the best run or the proved optimum)");
  // The key at the foot of the figure, under a margin kept for it: "set key below" drew it over
  // the x axis' label.
  f.script += fmt::format("set xlabel \"gap to the best known Q1 (%)\"\nset ylabel \"fraction of runs with at most "
                          "this gap\"\nset xrange [0:{}]\nset yrange [0:1.05]\nset key at screen 0.5, screen 0.015 center bottom "
                          "horizontal\nset bmargin 6\n",
                          number(std::max(1.0, 1.05 * largest)));
  f.script += plot + "\n";
  return f;
}

// Each solver label's best Q1 in each case, as a percentage of the case's best known Q1, one
// marker per label, side by side at each case: which solver wins where. Only with two labels or
// more, and only the cases with a positive best known Q1 (a percentage of 0 says nothing).
Figure solver_figure(const Report& report) {
  std::vector<std::string> labels;
  for (const auto& r : report.labels) {
    if (std::find(labels.begin(), labels.end(), r.label) == labels.end()) labels.push_back(r.label);
  }
  if (labels.size() < 2) return {};
  std::map<std::tuple<std::string, int, double>, std::size_t> index_of;  // (series label, m, mu) -> x
  std::vector<const CaseRow*> cases;
  for (const auto& c : report.cases) {
    if (std::max(c.q1, c.best_known_q1.value_or(0.0)) <= 0) continue;
    index_of[{c.label, c.points, c.mu}] = cases.size();
    cases.push_back(&c);
  }
  if (cases.empty()) return {};
  Figure f{"solvers", "Each solver's best Q1 in each case, as a percentage of the best known Q1 of the case", "", ""};
  f.width = 1080;
  f.height = 540;
  static const int kPointTypes[] = {7, 5, 9, 11, 13, 4, 6, 8};  // filled circle, square, triangles, ...
  const double spread = 0.6 / static_cast<double>(labels.size());
  std::string plot = "plot ";
  for (std::size_t k = 0; k < labels.size(); ++k) {
    f.data += "# " + labels[k] + "\n# case percent_of_best_known model m mu\n";
    for (const auto& r : report.labels) {
      const auto it = index_of.find({r.model_label, r.points, r.mu});
      if (r.label != labels[k] || r.runs == 0 || it == index_of.end()) continue;
      const CaseRow& c = *cases[it->second];
      const double best = std::max(c.q1, c.best_known_q1.value_or(0.0));
      const double x = static_cast<double>(it->second) + (static_cast<double>(k) - 0.5 * (labels.size() - 1)) * spread;
      f.data += fmt::format("{} {} {} {} {}\n", number(x), number(100 * r.q1_best / best), quoted(c.label), c.points,
                            number(c.mu));
    }
    f.data += "\n\n";
    plot += fmt::format("{}{} index {} using 1:2 with points pt {} ps 1.1 lc rgb {} title {}", k ? ", \\\n     " : "",
                        quoted("solvers.dat"), k, kPointTypes[k % std::size(kPointTypes)], quoted(line_colour(k)),
                        quoted(std::as_const(labels[k])));  // (not std::quoted, which ADL finds for a string)
  }
  // The cases along x: "m, mu" at each, the model's name where its cases begin, a line between models.
  std::string xtics, marks;
  const bool every_tic = cases.size() <= 48;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseRow& c = *cases[i];
    if (every_tic || i % ((cases.size() + 47) / 48) == 0) {
      xtics += fmt::format("{}\"{}, {}\" {}", xtics.empty() ? "" : ", ", c.points, short_number(c.mu), i);
    }
    if (i == 0 || cases[i - 1]->label != c.label) {
      if (i > 0) marks += fmt::format("set arrow from {0}, graph 0 to {0}, graph 1 nohead lc rgb \"#808080\"\n", i - 0.5);
      marks += fmt::format("set label {} at {}, graph 0.04 left rotate by 90 font \",9\" noenhanced\n",
                           quoted(c.label), i - 0.3);
    }
  }
  f.script = preamble("Each solver's best Q1 case by case, as a percentage of the best known Q1 of the case\n(the "
                      "markers of a case side by side; x: m, mu, the cases of cases.csv in its order)");
  f.script += fmt::format(
      "set xlabel \"case (m, mu)\" offset 0,-0.5\nset ylabel \"best Q1 (% of the best known)\"\nset xtics ({}) rotate by "
      "90 right font \",8\"\nset xrange [-0.6:{}]\nset yrange [0:110]\nset ytics 20\nset grid noxtics ytics\n"
      "set key outside right top vertical\n{}",
      xtics, number(cases.size() - 0.4), marks);
  f.script += plot + "\n";
  return f;
}

// A run log's name in figures and the summary: its folder's name (two sweeps of one config
// share the config's name).
std::string log_name(const std::string& dir) {
  const fs::path path = fs::path(dir).lexically_normal();
  const std::string name = (path.has_filename() ? path : path.parent_path()).filename().string();
  return name.empty() ? dir : name;
}

// Per model in both logs: Q1 against m, one colour per mu, this run solid and the baseline dashed
// (left); Q1 relative to the baseline, in percent (right).
void baseline_figures(const std::vector<BaselineRow>& rows, const std::string& run, const std::string& baseline,
                      std::vector<Figure>& figures) {
  std::map<SeriesKey, std::map<double, std::vector<const BaselineRow*>>> by_series;
  for (const auto& r : rows) by_series[r.series][r.mu].push_back(&r);
  for (const auto& [series, by_mu] : by_series) {
    bool here = false, there = false;
    double low = 0, high = 0;
    for (const auto& [mu, line] : by_mu) {
      for (const auto* r : line) {
        here = here || r->q1.has_value();
        there = there || r->baseline_q1.has_value();
        if (const auto d = r->relative_difference()) {
          low = std::min(low, 100 * *d);
          high = std::max(high, 100 * *d);
        }
      }
    }
    if (!here || !there) continue;  // a model of one log only: nothing to set side by side
    const std::string& model = by_mu.begin()->second.front()->model_label;
    Figure f;
    f.name = "baseline-" + slug(model);
    f.caption = fmt::format("{}: Q1 against m, {} (solid) and the baseline {} (dashed)", model, run, baseline);
    f.width = 1080;
    f.height = 540;
    // Pixels from the top: the title, the key's strip (two lines at most), the panels' titles,
    // the panels, the x axes' label.
    const int key_top = 36, key_bottom = 84, top = 118, bottom = f.height - 58;
    std::string left = "plot ", right = "plot 0 with lines lc rgb \"#808080\" notitle";
    std::vector<std::string> key;
    std::size_t index = 0;
    int m_low = std::numeric_limits<int>::max(), m_high = 0;
    for (const auto& [mu, line] : by_mu) {
      f.data += fmt::format("# mu = {}\n# m q1 baseline_q1 relative_difference_percent\n", number(mu));
      for (const auto* r : line) {
        const auto d = r->relative_difference();
        f.data += fmt::format("{} {} {} {}\n", r->points, r->q1 ? number(*r->q1) : "NaN",
                              r->baseline_q1 ? number(*r->baseline_q1) : "NaN", d ? number(100 * *d) : "NaN");
        m_low = std::min(m_low, r->points);
        m_high = std::max(m_high, r->points);
      }
      f.data += "\n\n";
      const std::string file = quoted(f.name + ".dat"), rgb = quoted(line_colour(index));
      left += fmt::format(
          "{}{} index {} using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb {} notitle, \\\n     {} "
          "index {} using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb {} notitle",
          index ? ", \\\n     " : "", file, index, rgb, file, index, rgb);
      right += fmt::format(", \\\n     {} index {} using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb {} notitle", file,
                           index, rgb);
      key.push_back(
          fmt::format("with linespoints lw 2 pt 7 ps 0.8 lc rgb {} title {}", rgb, quoted("mu = " + short_number(mu))));
      ++index;
    }
    key.push_back(fmt::format("with lines lw 2 lc rgb \"#404040\" title {}", quoted(run)));
    key.push_back(fmt::format("with lines lw 2 dt 2 lc rgb \"#404040\" title {}", quoted(baseline)));
    const double margin = std::max(1.0, 0.08 * (high - low));
    f.script = preamble("");
    f.script += fmt::format(
        "unset title\nset multiplot title {} noenhanced font \",12\"\nunset key\n"
        "set xlabel \"m, number of contact points\"\nset xtics 1\nset xrange [{}:{}]\n",
        quoted(fmt::format("{}: the best Q1 of each case, {} (solid) against the baseline {} (dashed)", model, run,
                           baseline)),
        m_low - 0.5, m_high + 0.5);
    f.script += place_panel(kPanelLeft, kLeftColumnEnd, top, bottom, f.height);
    f.script +=
        "set title \"Q1 against m\" font \",11\"\nset ylabel \"Q1 (dimensionless: torques scaled by lambda)\"\n"
        "set yrange [0:*]\n" +
        left + "\n";
    f.script += place_panel(kRightColumn, kPanelRight, top, bottom, f.height);
    f.script += fmt::format(
        "set title \"Q1 relative to the baseline: (Q1 - baseline Q1) / baseline Q1\" font \",11\"\n"
        "set ylabel \"relative difference (%)\"\nset yrange [{}:{}]\n{}\n",
        number(low - margin), number(high + margin), right);
    f.script += key_strip(key, key_top, key_bottom, f.height) + "unset multiplot\n";
    figures.push_back(std::move(f));
  }
}

}  // namespace

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return out + "\"";
}

std::string line_colour(std::size_t i) { return kLineColours[i % kLineColours.size()]; }

void add_line(Figure& f, std::string& plot, std::size_t& index, const std::string& header,
              const std::map<int, double>& line, const std::string& style, const std::string& colour,
              const std::string& title) {
  f.data += header;
  for (const auto& [m, value] : line) f.data += fmt::format("{} {}\n", m, number(value));
  f.data += "\n\n";
  plot += fmt::format("{}{} index {} using 1:2 with linespoints lw 2 {} lc rgb {} title {}", index ? ", \\\n     " : "plot ",
                      quoted(f.name + ".dat"), index, style, quoted(colour), quoted(title));
  ++index;
}

std::string preamble(const std::string& title) {
  return "reset\nset encoding utf8\nset title " + quoted(title) +
         " noenhanced font \",12\"\nset grid lc rgb \"#d0d0d0\"\nset border lc rgb \"#404040\"\n"
         "set key noenhanced box lc rgb \"#c0c0c0\" opaque\n";
}

std::string place_panel(double left, double right, int top, int bottom, int height) {
  auto from_top = [height](int pixels) { return number(1.0 - static_cast<double>(pixels) / height); };
  return fmt::format(
      "set lmargin at screen {}\nset rmargin at screen {}\nset tmargin at screen {}\nset bmargin at "
      "screen {}\n",
      number(left), number(right), from_top(top), from_top(bottom));
}

std::string key_strip(const std::vector<std::string>& entries, int top, int bottom, int height) {
  std::string text = place_panel(kPanelLeft, kPanelRight, top, bottom, height);
  text +=
      "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset logscale x\nset xrange [0:1]\n"
      "set yrange [0:1]\nset key center center horizontal samplen 3 width 2\n"
      "plot NaN notitle";  // (a plot of key entries alone trips an assertion of gnuplot 5.4)
  for (const auto& entry : entries) text += ", \\\n     keyentry " + entry;
  return text + "\n";
}

std::vector<Figure> figures_of(const harness::RunLog& log, const Report& report, const ReportOptions& options,
                               const SeriesNames& names) {
  std::vector<Figure> figures;
  std::map<std::pair<std::string, std::string>, std::vector<const LabelRow*>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : report.labels) {
    const auto key = std::pair{r.model_label, r.label};
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& key : order) q1_figures(groups.at(key), figures);
  norm_figures(report, names, figures);
  task_figures(report, figures);
  Figure gaps = gap_figure(report.gaps);
  if (!gaps.name.empty()) figures.push_back(std::move(gaps));
  Figure solvers = solver_figure(report);
  if (!solvers.name.empty()) figures.push_back(std::move(solvers));
  trace_figures(log, names, figures);
  baseline_figures(report.baseline, log_name(options.run_dir), log_name(options.baseline), figures);
  return figures;
}

std::string render_script(const std::vector<Figure>& figures) {
  std::string text =
      "# Draws every figure of the report as SVG and PNG (gnuplot 5.4 with its cairo terminals):\n"
      "#   cd figures && gnuplot render.gp\n";
  for (const auto& f : figures) {
    if (f.script.empty()) continue;
    const std::string size = fmt::format("{},{}", f.width, f.height);
    text += fmt::format(
        "set terminal svg size {3} dynamic font \"DejaVu Sans,12\" background rgb \"white\"\n"
        "set output {0}\nload {1}\nset output\n"
        "set terminal pngcairo size {3} font \"DejaVu Sans,10\" background rgb \"white\"\n"
        "set output {2}\nload {1}\nset output\n",
        quoted(f.name + ".svg"), quoted(f.name + ".gp"), quoted(f.name + ".png"), size);
  }
  return text;
}

}  // namespace holdfast::report
