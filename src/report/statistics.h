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

}  // namespace holdfast::report
