#include "report/run_report.h"

#include <harness/csv.h>
#include <holdfast/errors.h>

#include <fmt/core.h>

#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace holdfast::report {
namespace {

namespace fs = std::filesystem;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// --- Numbers ----------------------------------------------------------------------------------

// CSV numbers: ten significant digits, the same text for the same input on every machine.
std::string number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{:.10g}", value + 0.0);
}
std::string number(const std::optional<double>& value) { return value ? number(*value) : ""; }
// What a person reads in the summary.
std::string short_number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", value + 0.0);
}
std::string short_number(const std::optional<double>& value) { return value ? short_number(*value) : "—"; }
std::string percent(double fraction) { return fmt::format("{:.3g} %", 100.0 * fraction + 0.0); }

// Median of values where infinity means "never": empty when the middle is infinite.
std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double middle = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  if (std::isinf(middle)) return std::nullopt;
  return middle;
}

// Quantile by linear interpolation between order statistics (R's type 7) of sorted values.
double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double position = p * static_cast<double>(sorted.size() - 1);
  const std::size_t low = static_cast<std::size_t>(std::floor(position));
  const std::size_t high = std::min(low + 1, sorted.size() - 1);
  const double f = position - static_cast<double>(low);
  return sorted[low] + f * (sorted[high] - sorted[low]);
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A file-name part: letters, digits and dots kept, anything else a dash.
std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.';
    if (keep) {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out.empty() ? "x" : out;
}

std::string basename_of(const std::string& path) { return fs::path(path).filename().string(); }

// --- Grouping ---------------------------------------------------------------------------------

SeriesKey series_of(const harness::RunRow& row) {
  return {row.model, row.refine, row.candidates, row.cone_edges, row.cone_norm};
}

auto tie_of(const SeriesKey& k) { return std::tie(k.model, k.refine, k.candidates, k.cone_edges, k.cone_norm); }

bool usable(const harness::RunRow& row) { return !row.failed() && row.status != "skipped"; }

// Labels in the order the run log first names them.
std::vector<std::string> label_order(const harness::RunLog& log) {
  std::vector<std::string> order;
  for (const auto& row : log.rows) {
    if (std::find(order.begin(), order.end(), row.label) == order.end()) order.push_back(row.label);
  }
  return order;
}

std::size_t label_rank(const std::vector<std::string>& order, const std::string& label) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), label) - order.begin());
}

// The rows `keep` accepts, grouped by case and label: (series, m, mu, the label's rank in the log).
using CaseAndLabel = std::tuple<SeriesKey, int, double, std::size_t>;
template <class Keep>
std::map<CaseAndLabel, std::vector<const harness::RunRow*>> by_case_and_label(const harness::RunLog& log, Keep&& keep) {
  const auto order = label_order(log);
  std::map<CaseAndLabel, std::vector<const harness::RunRow*>> groups;
  for (const auto& row : log.rows) {
    if (keep(row)) groups[{series_of(row), row.points, row.mu, label_rank(order, row.label)}].push_back(&row);
  }
  return groups;
}

// --- Findings ---------------------------------------------------------------------------------

// Q1 against m for each mu (a series' lines), and the same transposed: against mu for each m.
using ByMu = std::map<double, std::map<int, double>>;
using ByM = std::map<int, std::map<double, double>>;

ByM by_m_of(const ByMu& by_mu) {
  ByM by_m;
  for (const auto& [mu, line] : by_mu) {
    for (const auto& [m, q] : line) by_m[m][mu] = q;
  }
  return by_m;
}

// Every step along m (mu fixed) or along mu (m fixed) of a series' lines, in order, as
// step(m, mu, to, q_from, q_to): along m, from m to the next m `to` at mu; along mu, from mu to
// the next mu `to` at m.
template <class Step>
void for_each_step_along(const ByMu& by_mu, bool along_m, Step&& step) {
  if (along_m) {
    for (const auto& [mu, line] : by_mu) {
      for (auto it = line.begin(); it != line.end() && std::next(it) != line.end(); ++it) {
        step(it->first, mu, static_cast<double>(std::next(it)->first), it->second, std::next(it)->second);
      }
    }
  } else {
    for (const auto& [m, line] : by_m_of(by_mu)) {
      for (auto it = line.begin(); it != line.end() && std::next(it) != line.end(); ++it) {
        step(m, it->first, std::next(it)->first, it->second, std::next(it)->second);
      }
    }
  }
}

// Q by series, then mu, then m.
struct Lines {
  std::map<std::string, ByMu> q;  // series label -> mu -> m -> Q1
  std::map<std::string, int> dimension;
};

Lines lines_of(const std::vector<CaseRow>& cases) {
  Lines lines;
  for (const auto& c : cases) {
    lines.q[c.label][c.mu][c.points] = c.q1;
    lines.dimension[c.label] = c.dimension;
  }
  return lines;
}

bool names(const std::string& series, const char* word) { return lower(series).find(word) != std::string::npos; }

// Relative rise from a to b, of the larger end: (Q(b) - Q(a)) / Q(b); 0 when Q(b) is not positive.
double relative_rise(double a, double b) { return b > 0 ? (b - a) / b : 0.0; }

std::string where(const std::string& series, double mu) { return fmt::format("{}, mu = {}", series, short_number(mu)); }
std::string plural(int count, const char* noun) { return fmt::format("{} {}{}", count, noun, count == 1 ? "" : "s"); }

// The worst value a finding's criterion meets over the lines it tests (the largest, or the
// smallest where the threshold is a minimum), with the text that says where.
class Worst {
 public:
  explicit Worst(bool largest) : largest_(largest), value_(largest ? -kInfinity : kInfinity) {}
  // A strictly worse value replaces the worst so far: ties keep the first.
  void offer(double value, std::string where) {
    ++tested_;
    if (largest_ ? value > value_ : value < value_) {
      value_ = value;
      where_ = std::move(where);
    }
  }
  int tested() const { return tested_; }
  double value() const { return value_; }
  const std::string& where() const { return where_; }

 private:
  bool largest_;
  double value_;
  std::string where_;
  int tested_ = 0;
};

// A finding not yet tested: what it claims and how it is tested.
Finding make_finding(std::string id, std::string claim, std::string criterion, double threshold) {
  Finding f;
  f.id = std::move(id);
  f.claim = std::move(claim);
  f.criterion = std::move(criterion);
  f.threshold = threshold;
  return f;
}

// The finding's verdict from its worst value: `untested` is the detail when no line qualified.
Finding conclude(Finding f, const Worst& worst, bool holds, const std::string& detail, const std::string& untested) {
  if (worst.tested() == 0) {
    f.detail = untested;
    return f;
  }
  f.measured = worst.value();
  f.verdict = holds ? Verdict::holds : Verdict::does_not_hold;
  f.detail = detail;
  return f;
}

Finding monotone(const Lines& lines, bool along_m) {
  Finding f = make_finding(
      along_m ? "grows-with-m" : "grows-with-mu",
      along_m ? "quality grows with the number of points m" : "quality grows with the friction mu",
      fmt::format("for every model and {0}, the best Q1 of each case is at least that of the case with the next "
                  "smaller {1}, to {2} relative",
                  along_m ? "mu" : "m", along_m ? "m" : "mu", short_number(kDropTolerance)),
      kDropTolerance);
  int steps = 0, drops = 0;
  double worst = 0.0;
  std::string worst_text;
  for (const auto& series_lines : lines.q) {
    const std::string& series = series_lines.first;
    for_each_step_along(series_lines.second, along_m, [&](int m, double mu, double next, double from, double to) {
      ++steps;
      if (!(from > 0 && to < from * (1 - kDropTolerance))) return;
      ++drops;
      const double drop = (from - to) / from;
      if (drop <= worst) return;
      worst = drop;
      const std::string text =
          along_m ? fmt::format("{}, m {} -> {}", where(series, mu), m, static_cast<int>(next))
                  : fmt::format("{}, m = {}, mu {} -> {}", series, m, short_number(mu), short_number(next));
      worst_text = fmt::format("{}: Q1 {} -> {} ({} lower)", text, short_number(from), short_number(to), percent(drop));
    });
  }
  if (steps == 0) {
    f.detail = fmt::format("the run log has no model with two values of {}", along_m ? "m" : "mu");
    return f;
  }
  f.measured = worst;
  f.verdict = drops == 0 ? Verdict::holds : Verdict::does_not_hold;
  f.detail = drops == 0 ? fmt::format("no drop in {} steps", steps)
                        : fmt::format("{} of {} steps drop; the largest, {}", drops, steps, worst_text);
  return f;
}

Finding little_gain_past(const Lines& lines, bool ellipse) {
  const int past = ellipse ? 4 : 6;
  Finding f = make_finding(
      ellipse ? "ellipse-little-gain-past-4" : "2d-little-gain-past-6",
      ellipse ? "the ellipse gains little past 4 points" : "the 2D objects gain little past 6 points",
      fmt::format("for each {} and mu, (max Q1 over m > {} - Q1 at m = {}) / (that max) is at most {}",
                  ellipse ? "ellipse" : "2D model other than an ellipse", past, past, percent(kLittleGain)),
      kLittleGain);
  Worst worst(true);
  for (const auto& [series, by_mu] : lines.q) {
    if (lines.dimension.at(series) != 2 || names(series, "ellipse") != ellipse) continue;
    for (const auto& [mu, by_m] : by_mu) {
      const auto at = by_m.find(past);
      if (at == by_m.end() || std::next(at) == by_m.end()) continue;
      double best_after = -kInfinity;
      int best_m = past;
      for (auto it = std::next(at); it != by_m.end(); ++it) {
        if (it->second > best_after) {
          best_after = it->second;
          best_m = it->first;
        }
      }
      worst.offer(relative_rise(at->second, best_after),
                  fmt::format("{}: Q1 {} at m = {}, {} at m = {}", where(series, mu), short_number(at->second), past,
                              short_number(best_after), best_m));
    }
  }
  return conclude(std::move(f), worst, worst.value() <= kLittleGain,
                  fmt::format("largest gain {} over {} ({})", percent(worst.value()), plural(worst.tested(), "line"),
                              worst.where()),
                  fmt::format("the run log has no {} with m = {} and a larger m", ellipse ? "ellipse" : "2D model",
                              past));
}

Finding tetrahedron_flat(const Lines& lines) {
  Finding f = make_finding(
      "tetrahedron-flat-4-6-and-8-10", "the tetrahedron has flat steps between 4 and 6 and between 8 and 10 points",
      fmt::format("for each tetrahedron and mu, (Q1(6) - Q1(4)) / Q1(6) and (Q1(10) - Q1(8)) / Q1(10) are at most {} "
                  "(each where both m are in the log)",
                  percent(kFlatStep)),
      kFlatStep);
  Worst worst(true);
  for (const auto& [series, by_mu] : lines.q) {
    if (!names(series, "tetrahedron")) continue;
    for (const auto& [mu, by_m] : by_mu) {
      for (const auto& [a, b] : {std::pair{4, 6}, std::pair{8, 10}}) {
        if (!by_m.count(a) || !by_m.count(b)) continue;
        worst.offer(relative_rise(by_m.at(a), by_m.at(b)),
                    fmt::format("{}, m {} -> {}: Q1 {} -> {}", where(series, mu), a, b, short_number(by_m.at(a)),
                                short_number(by_m.at(b))));
      }
    }
  }
  return conclude(std::move(f), worst, worst.value() <= kFlatStep,
                  fmt::format("largest rise {} over {} ({})", percent(worst.value()), plural(worst.tested(), "step"),
                              worst.where()),
                  "the run log has no tetrahedron with m = 4 and 6, or 8 and 10");
}

Finding dodecahedron_rise(const Lines& lines) {
  Finding f = make_finding(
      "dodecahedron-large-rise-5-7", "the dodecahedron rises sharply from 5 to 7 points",
      fmt::format("for each dodecahedron and mu, (Q1(7) - Q1(5)) / Q1(7) is at least {}", percent(kLargeRise)),
      kLargeRise);
  Worst smallest(false);
  for (const auto& [series, by_mu] : lines.q) {
    if (!names(series, "dodecahedron")) continue;
    for (const auto& [mu, by_m] : by_mu) {
      if (!by_m.count(5) || !by_m.count(7)) continue;
      smallest.offer(relative_rise(by_m.at(5), by_m.at(7)), fmt::format("{}: Q1 {} -> {}", where(series, mu),
                                                                        short_number(by_m.at(5)), short_number(by_m.at(7))));
    }
  }
  return conclude(std::move(f), smallest, smallest.value() >= kLargeRise,
                  fmt::format("smallest rise {} over {} ({})", percent(smallest.value()),
                              plural(smallest.tested(), "line"), smallest.where()),
                  "the run log has no dodecahedron with m = 5 and 7");
}

// The pawn's line at its lowest (or highest) mu, for each pawn whose log has two or more mu.
template <class Visit>
void for_each_pawn_line(const Lines& lines, bool highest_mu, Visit&& visit) {
  for (const auto& [series, by_mu] : lines.q) {
    if (!names(series, "pawn") || by_mu.size() < 2) continue;
    const auto& [mu, by_m] = highest_mu ? *by_mu.rbegin() : *by_mu.begin();
    visit(series, mu, by_m);
  }
}

Finding pawn_step(const Lines& lines) {
  Finding f = make_finding(
      "pawn-step-6-7-low-friction", "the pawn has a step between 6 and 7 points at low friction",
      fmt::format("for each pawn, at the lowest mu of the log (of two or more), the rise Q1(7) - Q1(6) is at least {} "
                  "times the mean rise of the other steps m -> m + 1 within 4 to 9",
                  short_number(kStepFactor)),
      kStepFactor);
  Worst smallest(false);
  for_each_pawn_line(lines, false, [&](const std::string& series, double mu, const std::map<int, double>& by_m) {
    if (!by_m.count(6) || !by_m.count(7)) return;
    double others = 0.0;
    int count = 0;
    for (int m = 4; m < 9; ++m) {
      if (m == 6 || !by_m.count(m) || !by_m.count(m + 1)) continue;
      others += by_m.at(m + 1) - by_m.at(m);
      ++count;
    }
    if (count == 0) return;
    const double step = by_m.at(7) - by_m.at(6), mean = others / count;
    smallest.offer(mean > 0 ? step / mean : (step > 0 ? kInfinity : 0.0),
                   fmt::format("{}: rise 6 -> 7 of {}, mean of {} {}", where(series, mu), short_number(step),
                               plural(count, "other step"), short_number(mean)));
  });
  return conclude(std::move(f), smallest, smallest.value() >= kStepFactor,
                  fmt::format("the step is {} times the other steps' mean ({})", short_number(smallest.value()),
                              smallest.where()),
                  "the run log has no pawn with two values of mu, m = 6 and 7, and another step within 4 to 9");
}

// The criteria's score of a least-squares line: its R^2, 0 for a line that does not rise.
double rising_r2(const LineFit& fit) { return fit.slope > 0 ? fit.r2 : 0.0; }

Finding pawn_linear(const Lines& lines) {
  Finding f = make_finding(
      "pawn-linear-4-9-high-friction", "the pawn rises nearly linearly from 4 to 9 points at high friction",
      fmt::format("for each pawn, at the highest mu of the log (of two or more), the least-squares line of Q1 against "
                  "m over 4 to 9 (m = 4, m = 9 and at least 3 values) rises and has R^2 at least {}",
                  short_number(kNearlyLinear)),
      kNearlyLinear);
  Worst smallest(false);
  for_each_pawn_line(lines, true, [&](const std::string& series, double mu, const std::map<int, double>& by_m) {
    if (!by_m.count(4) || !by_m.count(9)) return;
    std::vector<double> x, y;
    for (const auto& [m, q] : by_m) {
      if (m >= 4 && m <= 9) {
        x.push_back(m);
        y.push_back(q);
      }
    }
    if (x.size() < 3) return;
    const LineFit fit = fit_line(x, y);
    smallest.offer(rising_r2(fit), fmt::format("{}: slope {} per point, R^2 {}", where(series, mu),
                                               short_number(fit.slope), short_number(fit.r2)));
  });
  return conclude(std::move(f), smallest, smallest.value() >= kNearlyLinear,
                  fmt::format("R^2 {} ({}; a line that does not rise counts as R^2 0)", short_number(smallest.value()),
                              smallest.where()),
                  "the run log has no pawn with two values of mu and m = 4 to 9");
}

Finding linear_in_mu(const Lines& lines) {
  Finding f = make_finding(
      "linear-in-mu", "quality grows nearly linearly with mu",
      fmt::format("for every model and m with 3 or more values of mu, the least-squares line of Q1 against mu rises "
                  "and has R^2 at least {}",
                  short_number(kNearlyLinear)),
      kNearlyLinear);
  Worst smallest(false);
  int failing = 0;
  for (const auto& [series, by_mu] : lines.q) {
    for (const auto& [m, line] : by_m_of(by_mu)) {
      if (line.size() < 3) continue;
      std::vector<double> x, y;
      for (const auto& [mu, q] : line) {
        x.push_back(mu);
        y.push_back(q);
      }
      const LineFit fit = fit_line(x, y);
      const double score = rising_r2(fit);
      failing += score < kNearlyLinear;
      smallest.offer(score, fmt::format("{}, m = {}: slope {}, R^2 {}", series, m, short_number(fit.slope),
                                        short_number(fit.r2)));
    }
  }
  return conclude(std::move(f), smallest, failing == 0,
                  fmt::format("{} of {} lines fall short; the lowest R^2 {} ({})", failing, smallest.tested(),
                              short_number(smallest.value()), smallest.where()),
                  "the run log has no model and m with three values of mu");
}

// --- Tables ---------------------------------------------------------------------------------

std::vector<CaseRow> cases_of(const harness::RunLog& log, bool name_cone_edges) {
  using Key = std::tuple<SeriesKey, int, double>;
  std::map<Key, CaseRow> cases;
  for (const auto& row : log.rows) {
    if (!usable(row)) continue;
    const Key key{series_of(row), row.points, row.mu};
    auto [it, fresh] = cases.try_emplace(key);
    CaseRow& c = it->second;
    if (fresh) {
      c.series = series_of(row);
      c.label = series_label(c.series, row.dimension, name_cone_edges);
      c.dimension = row.dimension;
      c.element_count = row.element_count;
      c.points = row.points;
      c.mu = row.mu;
      c.q1 = row.quality.q1;
      c.best_label = row.label;
      c.best_known_q1 = row.best_known_q1;
      c.best_known_source = row.best_known_source;
    } else if (row.quality.q1 > c.q1) {
      c.q1 = row.quality.q1;
      c.best_label = row.label;
    }
    ++c.runs;
    c.evaluations += row.evaluations;
    c.seconds += row.seconds;
  }
  std::vector<CaseRow> out;
  for (auto& [key, c] : cases) out.push_back(std::move(c));
  return out;
}

std::vector<LabelRow> labels_of(const harness::RunLog& log, bool name_cone_edges) {
  std::vector<LabelRow> out;
  for (const auto& [key, rows] : by_case_and_label(log, [](const harness::RunRow&) { return true; })) {
    LabelRow r;
    const auto& first = *rows.front();
    r.series = series_of(first);
    r.model_label = series_label(r.series, first.dimension, name_cone_edges);
    r.dimension = first.dimension;
    r.label = first.label;
    r.solver = first.solver;
    r.settings = harness::settings_text(first.settings);
    r.points = first.points;
    r.mu = first.mu;
    std::vector<double> q1, evaluations, seconds, gaps;
    for (const auto* row : rows) {
      if (!usable(*row)) {
        ++r.failed;
        continue;
      }
      ++r.runs;
      q1.push_back(row->quality.q1);
      evaluations.push_back(static_cast<double>(row->evaluations));
      seconds.push_back(row->seconds);
      r.seconds_total += row->seconds;
      if (row->gap) gaps.push_back(*row->gap);
      if (row->best_known_q1) r.best_known_q1 = row->best_known_q1;
    }
    if (r.runs > 0) {
      r.q1_best = *std::max_element(q1.begin(), q1.end());
      r.q1_worst = *std::min_element(q1.begin(), q1.end());
      r.q1_median = *median(q1);
      r.evaluations_median = *median(evaluations);
      r.seconds_median = *median(seconds);
      r.gap_median = median(gaps);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Drop> drops_of(const std::vector<LabelRow>& labels) {
  // A label's line: series label and solver label -> mu -> m -> best Q1.
  std::map<std::pair<std::string, std::string>, ByMu> lines;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : labels) {
    if (r.runs == 0) continue;
    const auto key = std::pair{r.model_label, r.label};
    if (!lines.count(key)) order.push_back(key);
    lines[key][r.mu][r.points] = r.q1_best;
  }
  std::vector<Drop> drops;
  for (const auto& key : order) {
    for (const bool along_m : {true, false}) {
      for_each_step_along(lines.at(key), along_m, [&](int m, double mu, double to, double q_from, double q_to) {
        if (q_from > 0 && q_to < q_from * (1 - kDropTolerance)) {
          drops.push_back({key.first, key.second, along_m ? "m" : "mu", m, mu, to, q_from, q_to});
        }
      });
    }
  }
  return drops;
}

std::vector<GapRow> gaps_of(const harness::RunLog& log) {
  std::vector<GapRow> out;
  for (const auto& label : label_order(log)) {
    GapRow g;
    g.label = label;
    for (const auto& row : log.rows) {
      if (row.label != label || !usable(row)) continue;
      g.solver = row.solver;
      if (row.gap) g.sorted.push_back(*row.gap);
    }
    std::sort(g.sorted.begin(), g.sorted.end());
    g.runs = static_cast<int>(g.sorted.size());
    if (g.runs > 0) {
      g.min = g.sorted.front();
      g.max = g.sorted.back();
      g.q25 = quantile(g.sorted, 0.25);
      g.median = quantile(g.sorted, 0.5);
      g.q75 = quantile(g.sorted, 0.75);
      double sum = 0;
      for (double gap : g.sorted) {
        sum += gap;
        g.at_best += gap <= 1e-9;
        g.within_1 += gap <= 0.01;
        g.within_5 += gap <= 0.05;
      }
      g.mean = sum / g.runs;
    }
    out.push_back(std::move(g));
  }
  return out;
}

// The trace of a run, ended by its last value at the run's end (so a line spans the whole run).
std::vector<TracePoint> full_trace(const harness::RunLog& log, const harness::RunRow& row) {
  std::vector<TracePoint> trace;
  const auto it = log.traces.find(row.run_id);
  if (it != log.traces.end()) trace = it->second;
  if (!trace.empty()) {
    TracePoint end = trace.back();
    end.seconds = std::max(end.seconds, row.seconds);
    end.evaluations = std::max(end.evaluations, row.evaluations);
    trace.push_back(end);
  }
  return trace;
}

// The first point of a trace within `fraction` of `best`: its seconds and evaluations.
std::optional<std::pair<double, double>> reached(const std::vector<TracePoint>& trace, double best, double fraction) {
  for (const auto& p : trace) {
    if (p.force_closure && p.value >= (1 - fraction) * best) return std::pair{p.seconds, static_cast<double>(p.evaluations)};
  }
  return std::nullopt;
}

// A run whose trace is measured against its case's best known Q1 (time to target, the traces'
// figures): a finished run of measure q1 whose case has a positive best known Q1.
bool has_target(const harness::RunRow& row) {
  return usable(row) && row.measure == "q1" && row.best_known_q1 && *row.best_known_q1 > 0;
}

std::vector<TargetRow> targets_of(const harness::RunLog& log, bool name_cone_edges) {
  std::vector<TargetRow> out;
  for (const auto& [key, rows] : by_case_and_label(log, has_target)) {
    TargetRow t;
    const auto& first = *rows.front();
    t.model_label = series_label(series_of(first), first.dimension, name_cone_edges);
    t.label = first.label;
    t.points = first.points;
    t.mu = first.mu;
    t.best_known_q1 = *first.best_known_q1;
    std::vector<double> s1, e1, s5, e5;
    for (const auto* row : rows) {
      ++t.runs;
      const auto trace = full_trace(log, *row);
      const auto one = reached(trace, t.best_known_q1, 0.01), five = reached(trace, t.best_known_q1, 0.05);
      t.reached_1 += one.has_value();
      t.reached_5 += five.has_value();
      s1.push_back(one ? one->first : kInfinity);
      e1.push_back(one ? one->second : kInfinity);
      s5.push_back(five ? five->first : kInfinity);
      e5.push_back(five ? five->second : kInfinity);
    }
    t.seconds_1 = median(s1);
    t.evaluations_1 = median(e1);
    t.seconds_5 = median(s5);
    t.evaluations_5 = median(e5);
    out.push_back(std::move(t));
  }
  return out;
}

bool several_cone_edges(const harness::RunLog& log) {
  std::set<int> values;
  for (const auto& row : log.rows) {
    if (row.dimension == 3) values.insert(row.cone_edges);
  }
  return values.size() > 1;
}

// --- Writing ----------------------------------------------------------------------------------

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::invalid_argument(fmt::format("{}: cannot write the file", path.string()));
}

std::string csv(const std::vector<std::string>& fields) { return harness::csv_line(fields); }

std::string cases_csv(const std::vector<CaseRow>& cases) {
  std::string text = csv({"model", "dimension", "element_count", "points", "mu", "runs", "q1", "best_label",
                          "best_known_q1", "best_known_source"});
  for (const auto& c : cases) {
    text += csv({c.label, std::to_string(c.dimension), std::to_string(c.element_count), std::to_string(c.points),
                 number(c.mu), std::to_string(c.runs), number(c.q1), c.best_label, number(c.best_known_q1),
                 c.best_known_source});
  }
  return text;
}

std::string labels_csv(const std::vector<LabelRow>& labels) {
  std::string text = csv({"model", "label", "solver", "points", "mu", "runs", "failed", "q1_best", "q1_median",
                          "q1_worst", "evaluations_median", "seconds_median", "seconds_total", "best_known_q1",
                          "gap_median", "settings"});
  for (const auto& r : labels) {
    const bool any = r.runs > 0;
    text += csv({r.model_label, r.label, r.solver, std::to_string(r.points), number(r.mu), std::to_string(r.runs),
                 std::to_string(r.failed), any ? number(r.q1_best) : "", any ? number(r.q1_median) : "",
                 any ? number(r.q1_worst) : "", any ? number(r.evaluations_median) : "",
                 any ? number(r.seconds_median) : "", number(r.seconds_total), number(r.best_known_q1),
                 number(r.gap_median), r.settings});
  }
  return text;
}

std::string drops_csv(const std::vector<Drop>& drops) {
  std::string text = csv({"model", "label", "along", "points", "mu", "to", "q1_from", "q1_to", "relative_drop"});
  for (const auto& d : drops) {
    text += csv({d.model_label, d.label, d.along, std::to_string(d.points), number(d.mu), number(d.to),
                 number(d.q1_from), number(d.q1_to), number(d.relative_drop())});
  }
  return text;
}

std::string gaps_csv(const std::vector<GapRow>& gaps) {
  std::string text = csv({"label", "solver", "runs", "min", "q25", "median", "q75", "max", "mean", "at_best",
                          "within_1_percent", "within_5_percent"});
  for (const auto& g : gaps) {
    text += csv({g.label, g.solver, std::to_string(g.runs), number(g.min), number(g.q25), number(g.median),
                 number(g.q75), number(g.max), number(g.mean), std::to_string(g.at_best), std::to_string(g.within_1),
                 std::to_string(g.within_5)});
  }
  return text;
}

std::vector<StartWins> starts_of(const harness::RunLog& log) {
  std::map<std::pair<std::string, std::string>, std::map<std::string, int>> wins;  // (label, solver) -> start -> wins
  for (const auto& row : log.rows) {
    if (row.status == "error" || row.start.empty()) continue;
    ++wins[{row.label, row.solver}][row.start];
  }
  std::vector<StartWins> table;
  for (const auto& [key, by_start] : wins) {
    int runs = 0;
    for (const auto& [start, count] : by_start) runs += count;
    for (const auto& [start, count] : by_start) table.push_back({key.first, key.second, start, count, runs});
  }
  return table;
}

std::string starts_csv(const std::vector<StartWins>& starts) {
  std::string text = csv({"label", "solver", "start", "wins", "runs", "share"});
  for (const auto& s : starts) {
    text += csv({s.label, s.solver, s.start, std::to_string(s.wins), std::to_string(s.runs),
                 number(static_cast<double>(s.wins) / s.runs)});
  }
  return text;
}

std::string targets_csv(const std::vector<TargetRow>& targets) {
  std::string text = csv({"model", "label", "points", "mu", "runs", "best_known_q1", "reached_1_percent",
                          "seconds_1_percent", "evaluations_1_percent", "reached_5_percent", "seconds_5_percent",
                          "evaluations_5_percent"});
  for (const auto& t : targets) {
    text += csv({t.model_label, t.label, std::to_string(t.points), number(t.mu), std::to_string(t.runs),
                 number(t.best_known_q1), std::to_string(t.reached_1), number(t.seconds_1), number(t.evaluations_1),
                 std::to_string(t.reached_5), number(t.seconds_5), number(t.evaluations_5)});
  }
  return text;
}

std::string baseline_csv(const std::vector<BaselineRow>& rows) {
  std::string text =
      csv({"model", "dimension", "points", "mu", "q1", "baseline_q1", "difference", "relative_difference", "runs",
           "baseline_runs", "evaluations", "baseline_evaluations", "seconds", "baseline_seconds"});
  for (const auto& r : rows) {
    const bool both = r.q1 && r.baseline_q1;
    text += csv({r.model_label, std::to_string(r.dimension), std::to_string(r.points), number(r.mu), number(r.q1),
                 number(r.baseline_q1), both ? number(*r.q1 - *r.baseline_q1) : "", number(r.relative_difference()),
                 std::to_string(r.runs), std::to_string(r.baseline_runs), r.runs ? std::to_string(r.evaluations) : "",
                 r.baseline_runs ? std::to_string(r.baseline_evaluations) : "", r.runs ? number(r.seconds) : "",
                 r.baseline_runs ? number(r.baseline_seconds) : ""});
  }
  return text;
}

std::string findings_csv(const std::vector<Finding>& findings) {
  std::string text = csv({"id", "verdict", "measured", "threshold", "claim", "criterion", "detail"});
  for (const auto& f : findings) {
    text += csv({f.id, to_string(f.verdict), number(f.measured), number(f.threshold), f.claim, f.criterion, f.detail});
  }
  return text;
}

// --- Figures ----------------------------------------------------------------------------------

// A gnuplot string in double quotes.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return out + "\"";
}

// Colours of the lines, one per mu or per label (Okabe and Ito's colour-blind safe set).
const std::vector<std::string> kLineColours{"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00",
                                            "#56b4e9", "#000000", "#f0e442"};
std::string line_colour(std::size_t i) { return kLineColours[i % kLineColours.size()]; }

// What every figure script begins with (the terminal is set by render.gp).
std::string preamble(const std::string& title) {
  return "reset\nset encoding utf8\nset title " + quoted(title) +
         " noenhanced font \",12\"\nset grid lc rgb \"#d0d0d0\"\nset border lc rgb \"#404040\"\n"
         "set key noenhanced box lc rgb \"#c0c0c0\" opaque\n";
}

struct Figure {
  std::string name;     // file name without extension
  std::string caption;  // for the summary
  std::string data, script;
  int width = 720, height = 480;  // pixels of the PNG (and of the SVG)
};

// Figures of two columns of panels, each placed by its margins (so that a key can have a strip of
// its own across the figure): the columns in fractions of the width, the first from kPanelLeft to
// kLeftColumnEnd, the second from kRightColumn to kPanelRight.
constexpr double kPanelLeft = 0.07, kLeftColumnEnd = 0.4925, kRightColumn = 0.5625, kPanelRight = 0.985;
// The traces' figures: pixels of their title and key, of each row of panels, of the gap between
// rows (each row's titles), and of the x axes' label under the last row.
constexpr int kTraceTitleHeight = 110, kTracePanelHeight = 190, kTracePanelGap = 60, kTraceAxisHeight = 55;
constexpr int kTraceKeyTop = 46, kTraceKeyHeight = 30;  // the key's strip, under the title
constexpr int kTraceLonePanelHeight = 300;  // the panels' height when they are the only row
constexpr double kLeastSeconds = 1e-7;  // the traces' time axis begins here (a logarithmic axis has no 0)

std::string settings_phrase(const LabelRow& r) {
  return r.label + (r.label != r.solver ? " (" + r.solver + ")" : "") + (r.settings.empty() ? "" : ", " + r.settings);
}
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
    lines.data += fmt::format("# mu = {}\n# m q1\n", number(mu));
    for (const auto& [m, q] : by_m) lines.data += fmt::format("{} {}\n", m, number(q));
    lines.data += "\n\n";
    plot += fmt::format("{}{} index {} using 1:2 with linespoints lw 2 pt 7 ps 0.9 lc rgb {} title {}",
                        index ? ", \\\n     " : "plot ", quoted(lines.name + ".dat"), index, quoted(line_colour(index)),
                        quoted("mu = " + short_number(mu)));
    ++index;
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
  f.script += fmt::format("set xlabel \"gap to the best known Q1 (%)\"\nset ylabel \"fraction of runs with at most "
                          "this gap\"\nset xrange [0:{}]\nset yrange [0:1.05]\nset key below\n",
                          number(std::max(1.0, 1.05 * largest)));
  f.script += plot + "\n";
  return f;
}

// Places the next plot of a multiplot at fixed pixels of a figure `height` pixels high: from
// `left` to `right` (fractions of the width), `top` to `bottom` pixels from the top.
std::string place_panel(double left, double right, int top, int bottom, int height) {
  auto from_top = [height](int pixels) { return number(1.0 - static_cast<double>(pixels) / height); };
  return fmt::format(
      "set lmargin at screen {}\nset rmargin at screen {}\nset tmargin at screen {}\nset bmargin at "
      "screen {}\n",
      number(left), number(right), from_top(top), from_top(bottom));
}

// A key of its own across the figure, from `top` to `bottom` pixels from the top, of `entries`
// (what follows gnuplot's `keyentry`: "with lines ... title ..."). It unsets the axes: the last
// plot of a multiplot.
std::string key_strip(const std::vector<std::string>& entries, int top, int bottom, int height) {
  std::string text = place_panel(kPanelLeft, kPanelRight, top, bottom, height);
  text +=
      "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset logscale x\nset xrange [0:1]\n"
      "set yrange [0:1]\nset key center center horizontal samplen 3 width 2\n"
      "plot NaN notitle";  // (a plot of key entries alone trips an assertion of gnuplot 5.4)
  for (const auto& entry : entries) text += ", \\\n     keyentry " + entry;
  return text + "\n";
}

// Best value so far against evaluations or seconds, median and range over seeds, as step-shaped
// lines: each change repeated at the old and the new value. x is at least 1 evaluation or 1e-7 s
// (the axes are logarithmic).
double trace_x(const TracePoint& p, bool by_seconds) {
  return by_seconds ? std::max(p.seconds, kLeastSeconds) : std::max(static_cast<double>(p.evaluations), 1.0);
}

std::string trace_block(const std::string& heading, const std::vector<std::vector<TracePoint>>& traces,
                        bool by_seconds) {
  std::set<double> grid;
  for (const auto& trace : traces) {
    for (const auto& p : trace) grid.insert(trace_x(p, by_seconds));
  }
  std::string block = fmt::format("# {}\n# {} median min max seeds\n", heading, by_seconds ? "seconds" : "evaluations");
  std::string previous;
  for (double x : grid) {
    std::vector<double> values;
    for (const auto& trace : traces) {
      std::optional<double> value;
      for (const auto& p : trace) {
        if (trace_x(p, by_seconds) <= x) value = p.value;
      }
      if (value) values.push_back(*value);
    }
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    const std::string now =
        fmt::format("{} {} {} {}", number(*median(values)), number(values.front()), number(values.back()), values.size());
    if (!previous.empty()) block += number(x) + " " + previous + "\n";
    block += number(x) + " " + now + "\n";
    previous = now;
  }
  return block + "\n\n";
}

// The decades that hold every x of the traces, for an axis shared by a column of panels.
std::pair<double, double> decades(const std::vector<std::vector<TracePoint>>& traces, bool by_seconds) {
  double low = kInfinity, high = 0;
  for (const auto& trace : traces) {
    for (const auto& p : trace) {
      low = std::min(low, trace_x(p, by_seconds));
      high = std::max(high, trace_x(p, by_seconds));
    }
  }
  if (high <= 0) return {1, 10};
  const double from = std::floor(std::log10(low) + 1e-9), to = std::ceil(std::log10(high) - 1e-9);
  return {std::pow(10.0, from), std::pow(10.0, std::max(to, from + 1))};
}

// One figure per series and m, one row of panels per mu (a single row, one line per mu, when the
// log has one label for it): each label's best value so far as a percentage of the best known
// Q1 of the case (model, m, mu), against evaluations (left) and time (right); the median over
// the label's seeds, shaded from the worst to the best seed.
void trace_figures(const harness::RunLog& log, bool name_cone_edges, std::vector<Figure>& figures) {
  std::map<std::tuple<SeriesKey, int>, std::map<double, std::map<std::size_t, std::vector<const harness::RunRow*>>>>
      cases;
  for (const auto& [key, rows] : by_case_and_label(log, has_target)) {
    const auto& [series, m, mu, rank] = key;
    cases[{series, m}][mu][rank] = rows;
  }
  for (const auto& [key, by_mu] : cases) {
    const auto& first = *by_mu.begin()->second.begin()->second.front();
    const std::string model = series_label(series_of(first), first.dimension, name_cone_edges);
    Figure f;
    f.name = fmt::format("trace-{}-m{}", slug(model), first.points);
    f.caption =
        fmt::format("{}, m = {}: best Q1 so far against evaluations and time, one row per mu", model, first.points);
    // Per mu: its best known Q1, and each label's data blocks (evaluations, then seconds) and seeds.
    struct Curve {
      std::string label;
      int seeds = 0;
      std::size_t block = 0;  // the evaluations block; the seconds block follows it
    };
    struct Row {
      double mu = 0, best_known = 0;
      std::string source;
      std::vector<Curve> curves;
    };
    std::vector<Row> panel_rows;
    std::vector<std::vector<TracePoint>> every_trace;
    std::size_t blocks = 0;
    std::vector<std::string> labels;             // in the log's order: the key's, and the colours'
    std::map<std::string, std::size_t> colour;   // by label
    std::map<std::string, std::set<int>> seeds;  // by label: its seeds per mu
    bool several_seeds = false;
    for (const auto& [mu, by_label] : by_mu) {
      Row row;
      row.mu = mu;
      for (const auto& [rank, rows] : by_label) {
        std::vector<std::vector<TracePoint>> traces;
        for (const auto* run : rows) {
          auto trace = full_trace(log, *run);
          for (auto& p : trace) p.value = 100.0 * p.value / *run->best_known_q1;
          if (!trace.empty()) traces.push_back(std::move(trace));
          row.best_known = *run->best_known_q1;
          row.source = run->best_known_source;
        }
        if (traces.empty()) continue;
        const std::string& label = rows.front()->label;
        const std::string heading = fmt::format("{}, mu = {}: best Q1 so far, percent of the best known Q1 {}", label,
                                                number(mu), number(row.best_known));
        f.data += trace_block(heading, traces, false) + trace_block(heading, traces, true);
        row.curves.push_back({label, static_cast<int>(traces.size()), blocks});
        if (colour.try_emplace(label, colour.size()).second) labels.push_back(label);
        seeds[label].insert(static_cast<int>(traces.size()));
        several_seeds = several_seeds || traces.size() > 1;
        blocks += 2;
        for (auto& trace : traces) every_trace.push_back(std::move(trace));
      }
      if (!row.curves.empty()) panel_rows.push_back(std::move(row));
    }
    if (panel_rows.empty()) continue;

    // Several labels: a row of panels per mu, one line per label (its colour). One label: a
    // single row of panels, one line per mu (its colour).
    // Pixels from the top: the title (two lines) and the key, then the rows of panels, each with
    // its titles above it, then the x axes' label under the last. Every panel is placed by its
    // margins, so that the key can have a strip of its own across the figure.
    const bool row_per_mu = labels.size() > 1;
    const int rows = row_per_mu ? static_cast<int>(panel_rows.size()) : 1;
    const int panel_height = row_per_mu ? kTracePanelHeight : kTraceLonePanelHeight;
    f.width = 1080;
    f.height = kTraceTitleHeight + rows * panel_height + (rows - 1) * kTracePanelGap + kTraceAxisHeight;
    auto place = [&f](double left, double right, int top, int bottom) {
      return place_panel(left, right, top, bottom, f.height);
    };
    const std::string file = quoted(f.name + ".dat");
    const std::string spread = several_seeds ? "the median over its seeds (in the key), shaded from the worst seed to "
                                               "the best"
                                             : "a single seed: no spread";
    f.script = preamble("");
    f.script += fmt::format(
        "unset title\nset multiplot title {} noenhanced font \",12\"\nset ylabel \"best Q1 so far (% of best known)\"\n"
        "set yrange [0:105]\nset ytics 20\nset logscale x\nset format x \"10^{{%L}}\"\n"
        "set style fill transparent solid 0.18 noborder\nunset key\n",
        quoted(fmt::format("{}, m = {}: best Q1 so far, as a percentage of the best known Q1 of the case\n{}", model,
                           first.points,
                           row_per_mu ? "each solver: " + spread
                                      : fmt::format("{}, one line per mu: {}", labels.front(), spread))));
    // A curve: the band from the worst seed to the best (none for a single seed: it would be the
    // line), and the median.
    auto curve = [&file](const Curve& c, bool by_seconds, const std::string& rgb, bool first_of_plot) {
      const std::size_t index = c.block + (by_seconds ? 1 : 0);
      std::string text = first_of_plot ? "plot " : ", \\\n     ";
      if (c.seeds > 1) {
        text += fmt::format("{} index {} using 1:3:4 with filledcurves lc rgb {} notitle, \\\n     ", file, index, rgb);
      }
      return text + fmt::format("{} index {} using 1:2 with lines lw 2 lc rgb {} notitle", file, index, rgb);
    };
    const auto evaluations = decades(every_trace, false), seconds = decades(every_trace, true);
    for (int r = 0; r < rows; ++r) {
      const int top = kTraceTitleHeight + r * (panel_height + kTracePanelGap);
      for (bool by_seconds : {false, true}) {
        const auto& range = by_seconds ? seconds : evaluations;
        f.script += by_seconds ? place(kRightColumn, kPanelRight, top, top + panel_height)
                               : place(kPanelLeft, kLeftColumnEnd, top, top + panel_height);
        f.script += fmt::format("set xrange [{}:{}]\n", number(range.first), number(range.second));
        const Row& row = panel_rows[r];
        const std::string title = !row_per_mu ? (by_seconds ? "against wall time" : "against quality evaluations")
                                  : by_seconds ? fmt::format("mu = {}", short_number(row.mu))
                                               : fmt::format("mu = {}: best known Q1 {} ({})", short_number(row.mu),
                                                             short_number(row.best_known),
                                                             row.source == "optimum" ? "the optimum" : "the best run");
        f.script += fmt::format("set title {} noenhanced font \",11\"\n", quoted(title));
        f.script += r + 1 == rows
                        ? fmt::format("set xlabel {}\n", quoted(by_seconds ? "wall time since the solve began (s)"
                                                                           : "quality evaluations"))
                        : "unset xlabel\n";
        std::string plot;
        if (row_per_mu) {
          for (const Curve& c : panel_rows[r].curves) {
            plot += curve(c, by_seconds, quoted(line_colour(colour.at(c.label))), plot.empty());
          }
        } else {
          for (std::size_t j = 0; j < panel_rows.size(); ++j) {
            plot += curve(panel_rows[j].curves.front(), by_seconds, quoted(line_colour(j)), plot.empty());
          }
        }
        f.script += plot + "\n";
      }
    }
    // The key, in a strip of its own under the title: every label, or every mu of the one label.
    std::vector<std::string> entries;
    if (row_per_mu) {
      for (const auto& label : labels) {
        const auto& counts = seeds.at(label);
        const std::string count = counts.size() == 1 ? plural(*counts.begin(), "seed")
                                                     : fmt::format("{} to {} seeds", *counts.begin(), *counts.rbegin());
        entries.push_back(fmt::format("with lines lw 2 lc rgb {} title {}", quoted(line_colour(colour.at(label))),
                                      quoted(fmt::format("{} ({})", label, count))));
      }
    } else {
      for (std::size_t j = 0; j < panel_rows.size(); ++j) {
        const Row& row = panel_rows[j];
        entries.push_back(fmt::format(
            "with lines lw 2 lc rgb {} title {}", quoted(line_colour(j)),
            quoted(several_seeds  // else the title says: a single seed
                       ? fmt::format("mu = {} ({})", short_number(row.mu), plural(row.curves.front().seeds, "seed"))
                       : "mu = " + short_number(row.mu))));
      }
    }
    f.script += key_strip(entries, kTraceKeyTop, kTraceKeyTop + kTraceKeyHeight, f.height) + "unset multiplot\n";
    figures.push_back(std::move(f));
  }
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

std::vector<Figure> figures_of(const harness::RunLog& log, const Report& report, const ReportOptions& options,
                               bool name_cone_edges) {
  std::vector<Figure> figures;
  std::map<std::pair<std::string, std::string>, std::vector<const LabelRow*>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : report.labels) {
    const auto key = std::pair{r.model_label, r.label};
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& key : order) q1_figures(groups.at(key), figures);
  Figure gaps = gap_figure(report.gaps);
  if (!gaps.name.empty()) figures.push_back(std::move(gaps));
  trace_figures(log, name_cone_edges, figures);
  baseline_figures(report.baseline, log_name(options.run_dir), log_name(options.baseline), figures);
  return figures;
}

// render.gp: every figure as SVG and PNG, from the figures folder: `cd figures && gnuplot render.gp`.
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

// Runs `program render.gp` in `dir`; its messages go to `log`. Returns the exit status.
int run_gnuplot(const std::string& program, const fs::path& dir, const fs::path& log) {
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("cannot start gnuplot (fork failed)");
  if (child == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    if (chdir(dir.c_str()) != 0) _exit(126);
    execlp(program.c_str(), program.c_str(), "render.gp", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("cannot wait for gnuplot");
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// --- The summary ------------------------------------------------------------------------------

std::string md_cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// A figure in the summary: its PNG, and a link to its SVG.
std::string figure_markdown(const Figure& f) {
  return fmt::format("![{}](figures/{}.png) ([SVG](figures/{}.svg))", f.caption, f.name, f.name);
}

// The section of the summary that sets this run log beside the baseline's, per model.
std::string baseline_markdown(const Report& r, const ReportOptions& options, const harness::RunLog& baseline_log,
                              const std::vector<Figure>& figures) {
  const auto& e = baseline_log.experiment;
  auto text_of = [&e](const char* key) {
    return e.is_object() && e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string("?");
  };
  std::string md = fmt::format(
      "\n## Against the baseline\n\nThe best Q1 of each case (model, m, mu) in this run log against the same case in "
      "the baseline run log `{}` ({} rows; sweep `{}` of {} at commit {}): relative difference = (Q1 - baseline Q1) / "
      "baseline Q1, negative where this run found less, equal within {} relative. Evaluations and seconds are the "
      "totals over each case's runs (seconds are wall time, which the machine's load moves; evaluations do not "
      "move). Every case is in `baseline.csv`.\n\n",
      options.baseline, baseline_log.rows.size(), text_of("name"), text_of("date"), text_of("git_commit").substr(0, 12),
      short_number(kDropTolerance));
  auto at = [](const BaselineRow* row, bool model) {
    if (!row) return std::string("—");
    return fmt::format("{} ({}m = {}, mu = {})", percent(row->relative_difference().value_or(0.0)),
                       model ? row->model_label + ", " : "", row->points, short_number(row->mu));
  };
  std::vector<std::string> order;
  std::map<std::string, BaselineTally> models;
  BaselineTally all;
  for (const auto& row : r.baseline) {
    if (!models.count(row.model_label)) order.push_back(row.model_label);
    models[row.model_label].add(row);
    all.add(row);
  }
  md +=
      "| model | cases in both | lower | equal | higher | mean relative difference | largest drop | largest rise | "
      "evaluations | baseline evaluations | seconds | baseline seconds "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& model : order) {
    const BaselineTally& s = models.at(model);
    if (s.both == 0) continue;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(model), s.both,
                      s.lower, s.equal, s.higher, percent(s.sum / s.both), at(s.drop, false), at(s.rise, false),
                      s.evaluations, s.baseline_evaluations, short_number(s.seconds), short_number(s.baseline_seconds));
  }
  if (all.both > 0) {
    md += fmt::format(
        "\nOver the {} cases in both: {} lower, {} equal, {} higher; mean relative difference {}; the largest "
        "drop {}, the largest rise {}; {} evaluations and {} s here against {} and {} s in the baseline.\n",
        all.both, all.lower, all.equal, all.higher, percent(all.sum / all.both), at(all.drop, true), at(all.rise, true),
        all.evaluations, short_number(all.seconds), all.baseline_evaluations, short_number(all.baseline_seconds));
  } else {
    md += "\nThe two run logs have no case in common.\n";
  }
  if (all.only_here > 0 || all.only_baseline > 0) {
    md += fmt::format("\n{} only in this run log, {} only in the baseline (left out of the numbers above).\n",
                      plural(all.only_here, "case"), plural(all.only_baseline, "case"));
  }
  md += "\n";
  for (const auto& f : figures) {
    if (f.name.rfind("baseline-", 0) == 0) md += figure_markdown(f) + "\n";
  }
  return md;
}

}  // namespace

std::string incomplete_note(const harness::RunLog& log, const ReportOutcome& outcome) {
  const auto& e = log.experiment;
  const nlohmann::json none;
  const auto& shard = e.is_object() && e.contains("shard") ? e["shard"] : none;
  std::string why;
  if (shard.is_object() && shard.value("count", 1) > 1) {
    why = fmt::format("shard {} of {}: merge the shards with holdfast sweep merge", shard.value("index", 0),
                      shard.value("count", 0));
  } else if (e.is_object() && e.value("status", "") == "incomplete") {
    why = "a merge of part of the sweep's shards";
  } else if (e.is_object() && (e.value("status", "") == "interrupted" || e.value("status", "") == "running")) {
    why = "the sweep was interrupted: holdfast sweep --resume continues it";
  } else {
    why = "runs are missing";
  }
  return fmt::format("Incomplete run log: {} of the sweep's {} planned runs are recorded ({}); the findings are on "
                     "partial data",
                     outcome.recorded, outcome.planned, why);
}

namespace {

std::string summary_markdown(const harness::RunLog& log, const harness::RunLog* baseline_log,
                             const ReportOptions& options, const ReportOutcome& outcome,
                             const std::vector<Figure>& figures) {
  const Report& r = outcome.report;
  const auto& e = log.experiment;
  auto text_of = [&e](const char* key) {
    return e.is_object() && e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string("?");
  };
  std::string md = "<!-- holdfast report: written by `holdfast report`; regenerate rather than edit -->\n";
  md += fmt::format("# Report: {}\n\n", text_of("name"));
  // First, so that nobody reads the findings of part of a sweep as those of the whole.
  if (outcome.partial()) md += "**" + incomplete_note(log, outcome) + ".**\n\n";
  md += fmt::format("From the run log `{}` ({} rows; sweep of {} by holdfast {} at commit {}, {} build, on {}). "
                    "Regenerate with\n\n```\n{}\n```\n\n",
                    options.run_dir, log.rows.size(), text_of("date"), text_of("version"),
                    text_of("git_commit").substr(0, 12), text_of("build_type"), text_of("cpu_model"),
                    options.command_line.empty() ? "holdfast report " + options.run_dir + " -o " + options.output
                                                 : options.command_line);
  md += "The tables are CSV files beside this summary (columns in reports/README.md); the figures are drawn by gnuplot "
        "from the data and scripts in `figures/` (`cd figures && gnuplot render.gp`).";
  if (!outcome.rendered) md += " **The figures were not rendered here: " + outcome.not_rendered_reason + ".**";
  md += "\n\n";

  md += "## The paper's findings\n\nEach finding is tested on `cases.csv` (the best Q1 of any run of each model, m "
        "and mu) with the criterion given; reports/README.md explains the thresholds.\n\n";
  if (outcome.partial()) {
    md += fmt::format("**On partial data**: {} of the {} planned runs; a verdict may change once the sweep is "
                      "complete.\n\n",
                      outcome.recorded, outcome.planned);
  }
  md += "| finding | verdict | measured | threshold | criterion and detail |\n|---|---|---|---|---|\n";
  for (const auto& f : r.findings) {
    md += fmt::format("| {} | **{}**{} | {} | {} | {}. {} |\n", md_cell(f.claim), to_string(f.verdict),
                      outcome.partial() ? " (partial data)" : "",
                      short_number(f.measured), short_number(f.threshold), md_cell(f.criterion), md_cell(f.detail));
  }

  if (baseline_log) md += baseline_markdown(r, options, *baseline_log, figures);

  md += "\n## Q1 against m and mu\n\n";
  std::string current;
  for (const auto& row : r.labels) {
    if (row.model_label + "/" + row.label != current) {
      current = row.model_label + "/" + row.label;
      md += fmt::format("\n### {} — {}\n\n", md_cell(row.model_label), md_cell(settings_phrase(row)));
      const std::string base = slug(row.model_label) + "-" + slug(row.label);
      for (const auto& f : figures) {
        if (f.name == "q1-m-" + base || f.name == "q1-map-" + base) {
          md += figure_markdown(f) + "\n\n";
        }
      }
      md += "| m | mu | runs | best Q1 | median Q1 | worst Q1 | best known | median gap | median evaluations | median "
            "seconds |\n|---|---|---|---|---|---|---|---|---|---|\n";
    }
    md += fmt::format("| {} | {} | {}{} | {} | {} | {} | {} | {} | {} | {} |\n", row.points, short_number(row.mu),
                      row.runs, row.failed ? fmt::format(" ({} failed)", row.failed) : "", short_number(row.q1_best),
                      short_number(row.q1_median), short_number(row.q1_worst), short_number(row.best_known_q1),
                      row.gap_median ? percent(*row.gap_median) : "—", short_number(row.evaluations_median),
                      short_number(row.seconds_median));
  }

  md += "\n## Monotonicity\n\nThe optimum can only grow with m and with mu; a heuristic's best Q1 (over its seeds) "
        "need not. Every drop (`monotonicity.csv`):\n\n";
  if (r.drops.empty()) {
    md += "No drop: every label's best Q1 grows (or stays) as m or mu grows.\n";
  } else {
    md += "| model | label | along | at | from | to | Q1 from | Q1 to | drop |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& d : r.drops) {
      const bool m = d.along == "m";
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(d.model_label), md_cell(d.label),
                        d.along, m ? "mu = " + short_number(d.mu) : fmt::format("m = {}", d.points),
                        m ? std::to_string(d.points) : short_number(d.mu), short_number(d.to), short_number(d.q1_from),
                        short_number(d.q1_to), percent(d.relative_drop()));
    }
  }

  md += "\n## Gap to the best known Q1, per solver\n\ngap = 1 - Q1 / best known Q1 of the case (an exhaustive optimum "
        "where the sweep proved one, else the best of any run). `gaps.csv`:\n\n";
  for (const auto& f : figures) {
    if (f.name == "gaps") md += figure_markdown(f) + "\n\n";
  }
  md += "| label | solver | runs | min | 25 % | median | 75 % | max | mean | at the best | within 1 % | within 5 % "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : r.gaps) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(g.label), g.solver,
                      g.runs, percent(g.min), percent(g.q25), percent(g.median), percent(g.q75), percent(g.max),
                      percent(g.mean), g.at_best, g.within_1, g.within_5);
  }

  if (!r.starts.empty()) {
    md += "\n## Which start wins\n\nFor each multi-start solver, how often the kept result came from each start "
          "(ties go to the earlier start, as the solver keeps them). `starts.csv`:\n\n| label | solver | start | wins "
          "| of runs | share |\n|---|---|---|---|---|---|\n";
    for (const auto& s : r.starts) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", md_cell(s.label), s.solver, s.start, s.wins, s.runs,
                        percent(static_cast<double>(s.wins) / s.runs));
    }
  }

  md +=
      "\n## Quality against time\n\nFrom `traces.jsonl`: each run's best Q1 so far, as a percentage of the best "
      "known Q1 of its case. One figure per model and m, one row of panels per mu, against quality evaluations "
      "(left) and wall time (right), every solver label in each panel: the median over the label's seeds, shaded "
      "from the worst to the best seed. Time to come within 1 % and 5 % of the best known Q1 (median over seeds, "
      "a seed that never did counting as infinitely slow: — when half or more never did). "
      "`time_to_target.csv`:\n\n";
  md += "| model | m | mu | label | runs | within 1 %: runs | seconds | evaluations | within 5 %: runs | seconds | "
        "evaluations |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : r.targets) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(t.model_label), t.points,
                      short_number(t.mu), md_cell(t.label), t.runs, t.reached_1, short_number(t.seconds_1),
                      short_number(t.evaluations_1), t.reached_5, short_number(t.seconds_5),
                      short_number(t.evaluations_5));
  }
  md += "\n";
  for (const auto& f : figures) {
    if (f.name.rfind("trace-", 0) == 0) {
      md += figure_markdown(f) + "\n";
    }
  }
  return md;
}

// A run log's folder, read. `flag` comes before the folder in messages ("--baseline ").
harness::RunLog read_log_folder(const std::string& dir, const std::string& flag) {
  std::error_code error;
  if (!fs::exists(dir, error)) throw std::invalid_argument(fmt::format("{}{}: no such folder", flag, dir));
  if (!fs::is_directory(dir, error)) {
    throw std::invalid_argument(fmt::format("{}{}: is a file, not the folder of a run log", flag, dir));
  }
  if (!fs::exists(fs::path(dir) / "runs.jsonl", error)) {
    throw std::invalid_argument(fmt::format(
        "{}{}: not a run log (no runs.jsonl; give a folder written by holdfast sweep --output)", flag, dir));
  }
  harness::RunLog log = harness::read_run_log(dir);
  if (log.rows.empty()) {
    throw std::invalid_argument(fmt::format("{}{}: the run log has no runs (runs.jsonl is empty)", flag, dir));
  }
  return log;
}

// The report goes to a temporary folder beside `output`, which then takes the place of `output`.
// An existing `output` is replaced only when it is empty or an earlier report (its summary.md
// begins with the report's marker): a mistyped -o never wipes a folder of other files.
void refuse_foreign_output(const fs::path& output) {
  std::error_code error;
  if (!fs::exists(output, error)) return;
  if (!fs::is_directory(output, error)) {
    throw std::invalid_argument(fmt::format("-o {}: exists and is not a folder", output.string()));
  }
  if (fs::is_empty(output, error)) return;
  const std::string summary = read_text(output / "summary.md");
  if (summary.rfind("<!-- holdfast report", 0) != 0) {
    throw std::invalid_argument(fmt::format(
        "-o {}: the folder holds other files and no earlier report (summary.md); give a new or empty folder",
        output.string()));
  }
}

void put_in_place(const fs::path& staged, const fs::path& output) {
  std::error_code error;
  const fs::path old = output.string() + ".old-" + std::to_string(getpid());
  const bool existed = fs::exists(output, error);
  if (existed) {
    fs::rename(output, old, error);
    if (error) throw std::invalid_argument(fmt::format("-o {}: cannot replace the folder: {}", output.string(), error.message()));
  }
  fs::rename(staged, output, error);
  if (error) {
    if (existed) fs::rename(old, output, error);
    throw std::invalid_argument(fmt::format("-o {}: cannot write the folder: {}", output.string(), error.message()));
  }
  if (existed) fs::remove_all(old, error);
}

}  // namespace

bool SeriesKey::operator<(const SeriesKey& other) const { return tie_of(*this) < tie_of(other); }
bool SeriesKey::operator==(const SeriesKey& other) const { return tie_of(*this) == tie_of(other); }

std::string series_label(const SeriesKey& key, int dimension, bool name_cone_edges) {
  std::string label = basename_of(key.model);
  if (key.refine > 0) label += fmt::format(" refined {} time{}", key.refine, key.refine == 1 ? "" : "s");
  if (!key.candidates.empty()) label += " candidates " + key.candidates;
  if (dimension == 3 && name_cone_edges) label += fmt::format(", {} cone edges", key.cone_edges);
  return label;
}

std::string to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::holds: return "holds";
    case Verdict::does_not_hold: return "does not hold";
    case Verdict::not_tested: return "not tested";
  }
  return "?";
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  LineFit fit;
  fit.slope = sxx > 0 ? sxy / sxx : 0.0;
  fit.r2 = syy > 0 && sxx > 0 ? (sxy * sxy) / (sxx * syy) : 1.0;  // points on a level line lie on it exactly
  return fit;
}

std::vector<Finding> assess_findings(const std::vector<CaseRow>& cases) {
  const Lines lines = lines_of(cases);
  return {monotone(lines, true),       monotone(lines, false),   little_gain_past(lines, false),
          little_gain_past(lines, true), tetrahedron_flat(lines), dodecahedron_rise(lines),
          pawn_step(lines),            pawn_linear(lines),       linear_in_mu(lines)};
}

void BaselineTally::add(const BaselineRow& row) {
  if (!row.q1 || !row.baseline_q1) {
    only_here += row.q1.has_value();
    only_baseline += row.baseline_q1.has_value();
    return;
  }
  ++both;
  seconds += row.seconds;
  baseline_seconds += row.baseline_seconds;
  evaluations += row.evaluations;
  baseline_evaluations += row.baseline_evaluations;
  const double d = row.relative_difference().value_or(0.0);
  sum += d;
  lower += d < -kDropTolerance;
  higher += d > kDropTolerance;
  equal += std::abs(d) <= kDropTolerance;
  if (d < -kDropTolerance && (!drop || d < drop->relative_difference().value_or(0.0))) drop = &row;
  if (d > kDropTolerance && (!rise || d > rise->relative_difference().value_or(0.0))) rise = &row;
}

std::optional<double> BaselineRow::relative_difference() const {
  if (!q1 || !baseline_q1 || *baseline_q1 == 0) return std::nullopt;
  return (*q1 - *baseline_q1) / *baseline_q1;
}

std::vector<BaselineRow> compare_cases(const std::vector<CaseRow>& cases, const std::vector<CaseRow>& baseline) {
  std::map<std::tuple<SeriesKey, int, double>, BaselineRow> rows;
  auto row_of = [&rows](const CaseRow& c) -> BaselineRow& {
    auto [it, fresh] = rows.try_emplace({c.series, c.points, c.mu});
    if (fresh) {
      it->second.series = c.series;
      it->second.model_label = c.label;
      it->second.dimension = c.dimension;
      it->second.points = c.points;
      it->second.mu = c.mu;
    }
    return it->second;
  };
  for (const auto& c : cases) {
    BaselineRow& r = row_of(c);
    r.q1 = c.q1;
    r.runs = c.runs;
    r.evaluations = c.evaluations;
    r.seconds = c.seconds;
  }
  for (const auto& c : baseline) {
    BaselineRow& r = row_of(c);
    r.baseline_q1 = c.q1;
    r.baseline_runs = c.runs;
    r.baseline_evaluations = c.evaluations;
    r.baseline_seconds = c.seconds;
  }
  std::vector<BaselineRow> out;
  for (auto& [key, row] : rows) out.push_back(std::move(row));
  return out;
}

Report analyse(const harness::RunLog& log) {
  const bool cone_edges = several_cone_edges(log);
  Report report;
  report.cases = cases_of(log, cone_edges);
  report.labels = labels_of(log, cone_edges);
  report.drops = drops_of(report.labels);
  report.gaps = gaps_of(log);
  report.starts = starts_of(log);
  report.targets = targets_of(log, cone_edges);
  report.findings = assess_findings(report.cases);
  return report;
}

std::string find_program(const std::string& wanted) {
  const std::string name = wanted.empty() ? "gnuplot" : wanted;
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

ReportOutcome write_report(const ReportOptions& options) {
  const harness::RunLog log = read_log_folder(options.run_dir, "");
  std::optional<harness::RunLog> baseline_log;
  if (!options.baseline.empty()) baseline_log = read_log_folder(options.baseline, "--baseline ");
  const fs::path output = fs::path(options.output).lexically_normal();
  if (output.empty() || output.filename() == "." || output.filename() == "..") {
    throw std::invalid_argument(fmt::format("-o {}: name a folder for the report", options.output));
  }
  std::error_code error;
  if (fs::exists(output, error) && fs::equivalent(output, options.run_dir, error)) {
    throw std::invalid_argument(fmt::format("-o {}: is the run log's own folder", options.output));
  }
  refuse_foreign_output(output);
  // A program the user named is looked for before any work: a mistyped path is bad usage, not the
  // "gnuplot is not installed" of a machine without the default one.
  if (options.figures && !options.gnuplot.empty() && find_program(options.gnuplot).empty()) {
    throw std::invalid_argument(fmt::format("--gnuplot {}: {}", options.gnuplot,
                                            options.gnuplot.find('/') != std::string::npos
                                                ? "no such program (or not executable)"
                                                : "no such program on PATH"));
  }

  ReportOutcome outcome;
  outcome.recorded = log.rows.size();
  if (log.experiment.is_object() && log.experiment.contains("plan_runs") &&
      log.experiment["plan_runs"].is_number_unsigned()) {
    outcome.planned = log.experiment["plan_runs"].get<std::size_t>();
  }
  outcome.report = analyse(log);
  if (baseline_log) outcome.report.baseline = compare_cases(outcome.report.cases, analyse(*baseline_log).cases);
  const auto figures = figures_of(log, outcome.report, options, several_cone_edges(log));

  const fs::path staged = output.string() + ".tmp-" + std::to_string(getpid());
  fs::remove_all(staged, error);
  fs::create_directories(staged / "figures", error);
  if (error) throw std::invalid_argument(fmt::format("-o {}: cannot create the folder: {}", options.output, error.message()));
  try {
    write_text(staged / "cases.csv", cases_csv(outcome.report.cases));
    write_text(staged / "table.csv", labels_csv(outcome.report.labels));
    write_text(staged / "monotonicity.csv", drops_csv(outcome.report.drops));
    write_text(staged / "gaps.csv", gaps_csv(outcome.report.gaps));
    write_text(staged / "starts.csv", starts_csv(outcome.report.starts));
    write_text(staged / "time_to_target.csv", targets_csv(outcome.report.targets));
    write_text(staged / "findings.csv", findings_csv(outcome.report.findings));
    if (baseline_log) write_text(staged / "baseline.csv", baseline_csv(outcome.report.baseline));
    for (const auto& f : figures) {
      if (!f.data.empty()) write_text(staged / "figures" / (f.name + ".dat"), f.data);
      if (!f.script.empty()) {
        write_text(staged / "figures" / (f.name + ".gp"), f.script);
        outcome.figures.push_back(f.name);
      }
    }
    write_text(staged / "figures" / "render.gp", render_script(figures));

    const std::string gnuplot = options.figures ? find_program(options.gnuplot) : "";
    if (!options.figures) {
      outcome.not_rendered_reason = "--no-figures was given";
    } else if (gnuplot.empty()) {
      outcome.not_rendered_reason = fmt::format("{} was not found (apt-get install gnuplot-nox)",
                                                options.gnuplot.empty() ? "gnuplot" : options.gnuplot);
    } else {
      const fs::path log_file = staged / "gnuplot.log";
      const int status = run_gnuplot(gnuplot, staged / "figures", log_file);
      const std::string messages = read_text(log_file);
      fs::remove(log_file, error);
      if (status != 0) {
        const std::string first = messages.substr(0, messages.find_first_of('\n', messages.find_first_not_of("\n ")));
        throw std::runtime_error(fmt::format("gnuplot failed (exit status {}) drawing the figures: {}", status, first));
      }
      for (const auto& name : outcome.figures) {
        for (const char* ext : {".svg", ".png"}) {
          if (fs::file_size(staged / "figures" / (name + ext), error) == 0 || error) {
            throw std::runtime_error(fmt::format("gnuplot did not draw figures/{}{}", name, ext));
          }
        }
      }
      outcome.rendered = true;
    }
    write_text(staged / "summary.md",
               summary_markdown(log, baseline_log ? &*baseline_log : nullptr, options, outcome, figures));
    put_in_place(staged, output);
  } catch (...) {
    fs::remove_all(staged, error);
    throw;
  }
  return outcome;
}

}  // namespace holdfast::report
