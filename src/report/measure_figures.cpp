// The figures of the measures beyond the paper's Q1: Q1 under both force norms, for a model and
// solver label whose log has runs under l1 and under linf (Q1 against m, one line per norm and
// mu: l1 solid, linf dashed, a colour per mu), and the task factor against m.
#include "report/figures.h"

#include "report/format.h"

#include <fmt/core.h>

#include <map>
#include <string>
#include <utility>

namespace holdfast::report {
namespace {

// The axes of a figure against m with a key of its lines at the top left.
std::string against_m_axes(const std::string& ylabel, const std::string& key_title) {
  return "set xlabel \"m, number of contact points\"\nset ylabel \"" + ylabel + "\"\nset key left top title \"" +
         key_title + "\"\nset xtics 1\nset offsets 0.3, 0.3, graph 0.05, graph 0.05\nset yrange [0:*]\n";
}

}  // namespace

void norm_figures(const Report& report, const SeriesNames& names, std::vector<Figure>& figures) {
  struct Lines {
    std::string model_label;  // without the norm
    std::map<std::string, std::map<double, std::map<int, double>>> by_norm;  // norm -> mu -> m -> best Q1
  };
  std::map<std::pair<SeriesKey, std::string>, Lines> groups;  // (series of both norms, label)
  std::vector<std::pair<SeriesKey, std::string>> order;
  for (const auto& r : report.labels) {
    if (r.runs == 0) continue;
    SeriesKey both = r.series;
    both.force_norm.clear();
    const auto key = std::pair{both, r.label};
    const auto [it, fresh] = groups.try_emplace(key);
    if (fresh) {
      order.push_back(key);
      it->second.model_label = series_label(both, r.dimension, names);
    }
    it->second.by_norm[r.series.force_norm][r.mu][r.points] = r.q1_best;
  }
  for (const auto& key : order) {
    const Lines& lines = groups.at(key);
    if (lines.by_norm.size() < 2) continue;
    Figure f{"q1-norms-" + slug(lines.model_label) + "-" + slug(key.second), "", "", ""};
    f.caption = fmt::format("{}: Q1 against m under both force norms, one line per norm and mu ({})",
                            lines.model_label, key.second);
    std::map<double, std::size_t> colour_of;  // one colour per mu, shared by both norms
    for (const auto& [norm, by_mu] : lines.by_norm) {
      for (const auto& [mu, line] : by_mu) colour_of.try_emplace(mu, colour_of.size());
    }
    std::string plot;
    std::size_t index = 0;
    for (const auto& [norm, by_mu] : lines.by_norm) {
      const bool l1 = norm == "l1";
      for (const auto& [mu, line] : by_mu) {
        add_line(f, plot, index, fmt::format("# force norm {}, mu = {}\n# m q1\n", norm, number(mu)), line,
                 l1 ? "dt 1 pt 7 ps 0.9" : "dt 2 pt 6 ps 0.9", line_colour(colour_of.at(mu)),
                 norm + ", mu = " + short_number(mu));
      }
    }
    f.script = preamble(fmt::format("{}: Q1 against m under both force norms\nsolver {}; l1: total normal force 1 "
                                    "(solid), linf: each contact's at most 1 (dashed)",
                                    lines.model_label, key.second));
    f.script += against_m_axes("Q1 (dimensionless: torques scaled by lambda)", "force norm, friction") + plot + "\n";
    figures.push_back(std::move(f));
  }
}

void task_figures(const Report& report, std::vector<Figure>& figures) {
  std::map<std::pair<std::string, std::string>, std::map<double, std::map<int, double>>> lines;  // (model, label)
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : report.labels) {
    if (r.runs == 0 || !r.task_factor_best) continue;
    const auto key = std::pair{r.model_label, r.label};
    if (!lines.count(key)) order.push_back(key);
    lines[key][r.mu][r.points] = *r.task_factor_best;
  }
  for (const auto& key : order) {
    Figure f{"task-m-" + slug(key.first) + "-" + slug(key.second), "", "", ""};
    f.caption = fmt::format("{}: the task factor against m, one line per mu ({})", key.first, key.second);
    std::string plot;
    std::size_t index = 0;
    for (const auto& [mu, line] : lines.at(key)) {
      add_line(f, plot, index, fmt::format("# mu = {}\n# m task_factor\n", number(mu)), line, "pt 7 ps 0.9",
               line_colour(index), "mu = " + short_number(mu));
    }
    f.script = preamble(fmt::format("{}: the task factor against m\nsolver {}; the largest s with s t in the wrench set "
                                    "for every task wrench t (best of the runs per point)",
                                    key.first, key.second));
    f.script += against_m_axes("task factor s (the contacts' force per unit of task is 1 / s)", "friction") + plot + "\n";
    figures.push_back(std::move(f));
  }
}

}  // namespace holdfast::report
