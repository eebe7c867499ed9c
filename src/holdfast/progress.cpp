#include "holdfast/progress.h"

#include "holdfast/text_parsing.h"

#include <cmath>

namespace holdfast {

std::string progress_line(const Progress& progress) {
  std::string line = progress.solver + ": ";
  const auto whole = [](double value) { return significant(std::round(value), 15); };
  line += progress.total > 0.0 ? whole(progress.done) + " of " + whole(progress.total) + " " + progress.unit
                               : whole(progress.done) + " " + progress.unit;
  if (!progress.detail.empty()) line += ", " + progress.detail;
  line += ", " + std::to_string(progress.evaluations) + " evaluations";
  line += ", best " + (!progress.best ? std::string("none yet")
                                      : (progress.best_force_closure ? "Q1 " : "signed Q1 ") + significant(*progress.best, 6));
  line += ", " + whole(progress.seconds) + " s";
  // Before a tenth of the work the rate says little about the rest.
  const double fraction = progress.fraction();
  if (fraction >= 0.1 && fraction < 1.0) {
    line += ", about " + whole(std::ceil(progress.seconds * (1.0 - fraction) / fraction)) + " s left";
  }
  return line;
}

}  // namespace holdfast
