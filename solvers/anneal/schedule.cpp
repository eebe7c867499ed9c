#include "anneal/schedule.h"

#include <algorithm>
#include <cmath>

namespace holdfast {

const NameTable<Cooling>& cooling_names() {
  static const NameTable<Cooling> names("cooling schedule", {{Cooling::geometric, "geometric"}, {Cooling::ingber, "ingber"}});
  return names;
}

std::string to_string(Cooling cooling) { return cooling_names().to_string(cooling); }

double temperature_fraction(Cooling cooling, double progress, double final_ratio, int dimensions) {
  const double g = std::clamp(progress, 0.0, 1.0);
  const double exponent = cooling == Cooling::geometric ? g : std::pow(g, 1.0 / std::max(1, dimensions));
  return std::pow(final_ratio, exponent);
}

double ingber_step(double tau, double u) {
  // expm1/log1p keep the small-tau end exact, where (1 + 1/tau)^u - 1 is a difference of large numbers.
  return tau * std::expm1(u * std::log1p(1.0 / tau));
}

}  // namespace holdfast
