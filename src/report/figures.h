// The report's figures: each a gnuplot script and its data (figures/NAME.gp, NAME.dat), drawn by
// render.gp. figures.cpp has the shared gnuplot text and the Q1, gap and baseline figures;
// trace_figures.cpp the figures of quality against time.
#pragma once

#include "report/run_report.h"

#include <harness/run_log.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace holdfast::report {

struct Figure {
  std::string name;     // file name without extension
  std::string caption;  // for the summary
  std::string data, script;
  int width = 720, height = 480;  // pixels of the PNG (and of the SVG)
};

// Figures of two columns of panels, each placed by its margins (so that a key can have a strip of
// its own across the figure): the columns in fractions of the width, the first from kPanelLeft to
// kLeftColumnEnd, the second from kRightColumn to kPanelRight.
inline constexpr double kPanelLeft = 0.07, kLeftColumnEnd = 0.4925, kRightColumn = 0.5625, kPanelRight = 0.985;

// A gnuplot string in double quotes.
std::string quoted(const std::string& text);

// The colour of the i-th line of a figure (one per mu or per label).
std::string line_colour(std::size_t i);

// What every figure script begins with (the terminal is set by render.gp).
std::string preamble(const std::string& title);
// One line of a line figure: its block of f's data (`header`, then "m value" rows) and its clause
// of `plot` ("with linespoints lw 2 <style> lc rgb <colour> title <title>"); `index` counts lines.
void add_line(Figure& f, std::string& plot, std::size_t& index, const std::string& header,
              const std::map<int, double>& line, const std::string& style, const std::string& colour,
              const std::string& title);

// Places the next plot of a multiplot at fixed pixels of a figure `height` pixels high: from
// `left` to `right` (fractions of the width), `top` to `bottom` pixels from the top.
std::string place_panel(double left, double right, int top, int bottom, int height);

// A key of its own across the figure, from `top` to `bottom` pixels from the top, of `entries`
// (what follows gnuplot's `keyentry`: "with lines ... title ..."). It unsets the axes: the last
// plot of a multiplot.
std::string key_strip(const std::vector<std::string>& entries, int top, int bottom, int height);

// One figure per series and m of the best Q1 so far against evaluations and time (trace_figures.cpp).
void trace_figures(const harness::RunLog& log, const SeriesNames& names, std::vector<Figure>& figures);

// Per model and solver label with runs under both force norms, Q1 against m under each
// (measure_figures.cpp): "q1-norms-MODEL-LABEL".
void norm_figures(const Report& report, const SeriesNames& names, std::vector<Figure>& figures);
// Per series and solver label whose runs have a task factor, the best of it against m, one line
// per mu (measure_figures.cpp): "task-m-MODEL-LABEL".
void task_figures(const Report& report, std::vector<Figure>& figures);

// Every figure of the report, in the summary's order.
std::vector<Figure> figures_of(const harness::RunLog& log, const Report& report, const ReportOptions& options,
                               const SeriesNames& names);

// render.gp: every figure as SVG and PNG, from the figures folder: `cd figures && gnuplot render.gp`.
std::string render_script(const std::vector<Figure>& figures);

}  // namespace holdfast::report
