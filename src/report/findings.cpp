// The paper's findings, each tested against cases.csv: a criterion table, one entry per finding,
// keyed on the reference object the finding is about by the name the dataset declares it with.
#include "report/run_report.h"

#include "report/format.h"
#include "report/grouping.h"
#include "report/statistics.h"

#include <fmt/core.h>

#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace holdfast::report {
namespace {

// The paper's reference objects (datasets/README.md) by file name, each with the name
// datasets/generate.cpp declares its model with. A finding about "the pawn" is about the models
// of these files whose declared name is "pawn", whatever folder they are in, and about no other
// model whose file name happens to contain the word.
const std::map<std::string, std::string> kReferenceObjects = {
    {"rectangle-3x1.xy", "rectangle-3x1"},   {"rectangle-3x1-256.xy", "rectangle-3x1"},
    {"ellipse-2x1-400.xy", "ellipse-2x1"},   {"tetrahedron.off", "tetrahedron"},
    {"tetrahedron-256.off", "tetrahedron"},  {"dodecahedron-60.off", "dodecahedron"},
    {"dodecahedron-960.off", "dodecahedron"}, {"pawn-312.off", "pawn"},
    {"pawn-1248.off", "pawn"},
};

// Q by series, then mu, then m.
struct Lines {
  std::map<std::string, ByMu> q;  // series label -> mu -> m -> Q1
  std::map<std::string, int> dimension;
  std::map<std::string, std::string> object;  // series label -> reference_object(its model)
};

Lines lines_of(const std::vector<CaseRow>& cases) {
  Lines lines;
  for (const auto& c : cases) {
    lines.q[c.label][c.mu][c.points] = c.q1;
    lines.dimension[c.label] = c.dimension;
    lines.object[c.label] = reference_object(c.series.model);
  }
  return lines;
}

// Whether a series is of the reference object declared as `object`.
bool is(const Lines& lines, const std::string& series, const std::string& object) {
  return lines.object.at(series) == object;
}

// Relative rise from a to b, of the larger end: (Q(b) - Q(a)) / Q(b); 0 when Q(b) is not positive.
double relative_rise(double a, double b) { return b > 0 ? (b - a) / b : 0.0; }

std::string where(const std::string& series, double mu) { return fmt::format("{}, mu = {}", series, short_number(mu)); }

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

// Past 4 points on the ellipse (`ellipse`), or past 6 on every other 2D model.
Finding little_gain_past(const Lines& lines, const std::string& the_ellipse, bool ellipse) {
  const int past = ellipse ? 4 : 6;
  Finding f = make_finding(
      ellipse ? "ellipse-little-gain-past-4" : "2d-little-gain-past-6",
      ellipse ? "the ellipse gains little past 4 points" : "the 2D objects gain little past 6 points",
      fmt::format("for each {} and mu, (max Q1 over m > {} - Q1 at m = {}) / (that max) is at most {}",
                  ellipse ? "ellipse" : "2D model other than an ellipse", past, past, percent(kLittleGain)),
      kLittleGain);
  Worst worst(true);
  for (const auto& [series, by_mu] : lines.q) {
    if (lines.dimension.at(series) != 2 || is(lines, series, the_ellipse) != ellipse) continue;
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

Finding tetrahedron_flat(const Lines& lines, const std::string& object) {
  Finding f = make_finding(
      "tetrahedron-flat-4-6-and-8-10", "the tetrahedron has flat steps between 4 and 6 and between 8 and 10 points",
      fmt::format("for each tetrahedron and mu, (Q1(6) - Q1(4)) / Q1(6) and (Q1(10) - Q1(8)) / Q1(10) are at most {} "
                  "(each where both m are in the log)",
                  percent(kFlatStep)),
      kFlatStep);
  Worst worst(true);
  for (const auto& [series, by_mu] : lines.q) {
    if (!is(lines, series, object)) continue;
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

Finding dodecahedron_rise(const Lines& lines, const std::string& object) {
  Finding f = make_finding(
      "dodecahedron-large-rise-5-7", "the dodecahedron rises sharply from 5 to 7 points",
      fmt::format("for each dodecahedron and mu, (Q1(7) - Q1(5)) / Q1(7) is at least {}", percent(kLargeRise)),
      kLargeRise);
  Worst smallest(false);
  for (const auto& [series, by_mu] : lines.q) {
    if (!is(lines, series, object)) continue;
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
void for_each_pawn_line(const Lines& lines, const std::string& pawn, bool highest_mu, Visit&& visit) {
  for (const auto& [series, by_mu] : lines.q) {
    if (!is(lines, series, pawn) || by_mu.size() < 2) continue;
    const auto& [mu, by_m] = highest_mu ? *by_mu.rbegin() : *by_mu.begin();
    visit(series, mu, by_m);
  }
}

Finding pawn_step(const Lines& lines, const std::string& object) {
  Finding f = make_finding(
      "pawn-step-6-7-low-friction", "the pawn has a step between 6 and 7 points at low friction",
      fmt::format("for each pawn, at the lowest mu of the log (of two or more), the rise Q1(7) - Q1(6) is at least {} "
                  "times the mean rise of the other steps m -> m + 1 within 4 to 9",
                  short_number(kStepFactor)),
      kStepFactor);
  Worst smallest(false);
  for_each_pawn_line(lines, object, false, [&](const std::string& series, double mu, const std::map<int, double>& by_m) {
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

Finding pawn_linear(const Lines& lines, const std::string& object) {
  Finding f = make_finding(
      "pawn-linear-4-9-high-friction", "the pawn rises nearly linearly from 4 to 9 points at high friction",
      fmt::format("for each pawn, at the highest mu of the log (of two or more), the least-squares line of Q1 against "
                  "m over 4 to 9 (m = 4, m = 9 and at least 3 values) rises and has R^2 at least {}",
                  short_number(kNearlyLinear)),
      kNearlyLinear);
  Worst smallest(false);
  for_each_pawn_line(lines, object, true, [&](const std::string& series, double mu, const std::map<int, double>& by_m) {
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

// One entry per finding, in the order of findings.csv: the declared name of the reference object
// the finding is about (empty for a finding about every model) and its test, which is handed
// that name.
struct Criterion {
  const char* object;
  Finding (*assess)(const Lines& lines, const std::string& object);
};

const Criterion kCriteria[] = {
    {"", [](const Lines& lines, const std::string&) { return monotone(lines, true); }},
    {"", [](const Lines& lines, const std::string&) { return monotone(lines, false); }},
    // Every 2D model but the ellipse, then the ellipse.
    {"ellipse-2x1",
     [](const Lines& lines, const std::string& ellipse) { return little_gain_past(lines, ellipse, false); }},
    {"ellipse-2x1",
     [](const Lines& lines, const std::string& ellipse) { return little_gain_past(lines, ellipse, true); }},
    {"tetrahedron", tetrahedron_flat},
    {"dodecahedron", dodecahedron_rise},
    {"pawn", pawn_step},
    {"pawn", pawn_linear},
    {"", [](const Lines& lines, const std::string&) { return linear_in_mu(lines); }},
};

}  // namespace

std::string to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::holds: return "holds";
    case Verdict::does_not_hold: return "does not hold";
    case Verdict::not_tested: return "not tested";
  }
  return "?";
}

std::string reference_object(const std::string& model) {
  const auto it = kReferenceObjects.find(basename_of(model));
  return it == kReferenceObjects.end() ? "" : it->second;
}

std::vector<Finding> assess_findings(const std::vector<CaseRow>& cases) {
  const Lines lines = lines_of(cases);
  std::vector<Finding> findings;
  for (const auto& criterion : kCriteria) findings.push_back(criterion.assess(lines, criterion.object));
  return findings;
}

}  // namespace holdfast::report
