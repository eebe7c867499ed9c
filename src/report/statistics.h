// The statistics of the report: medians and quantiles over seeds and runs (fit_line, the
// least-squares line, is declared in run_report.h).
#pragma once

#include <limits>
#include <optional>
#include <vector>

namespace holdfast::report {

// "Never": a seed that never reached a target, in the medians of time to target.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Median of values where infinity means "never": empty when the middle is infinite.
std::optional<double> median(std::vector<double> values);

// Quantile by linear interpolation between order statistics (R's type 7) of sorted values.
double quantile(const std::vector<double>& sorted, double p);

// The least, the quartiles (as quantile() gives them) and the largest of sorted values; all 0
// when there are none.
struct Quartiles {
  double min = 0, q25 = 0, median = 0, q75 = 0, max = 0;
};
Quartiles quartiles(const std::vector<double>& sorted);

}  // namespace holdfast::report
