#include "holdfast/progress.h"

#include "holdfast/text_parsing.h"

#include <cmath>
#include <cstdio>

namespace holdfast {
namespace {

// Six significant digits: a progress line is read at a glance; results carry every digit.
std::string short_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string amount(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

}  // namespace

std::string progress_line(const Progress& progress) {
  std::string line = progress.solver + ": ";
  line += progress.total > 0.0 ? amount(progress.done) + " of " + amount(progress.total) + " " + progress.unit
                               : amount(progress.done) + " " + progress.unit;
  if (!progress.detail.empty()) line += ", " + progress.detail;
  line += ", " + std::to_string(progress.evaluations) + " evaluations";
  line += ", best " + (!progress.best ? std::string("none yet")
                                      : (progress.best_force_closure ? "Q1 " : "signed Q1 ") + short_value(*progress.best));
  line += ", " + amount(progress.seconds) + " s";
  // Before a tenth of the work the rate says little about the rest.
  const double fraction = progress.fraction();
  if (fraction >= 0.1 && fraction < 1.0) {
    line += ", about " + amount(std::ceil(progress.seconds * (1.0 - fraction) / fraction)) + " s left";
  }
  return line;
}

}  // namespace holdfast
