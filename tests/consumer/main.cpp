// Loads a model and evaluates a set through the installed holdfast::core.
#include <holdfast/model_io.h>
#include <holdfast/problem.h>

#include <cmath>
#include <cstdio>
#include <memory>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  auto model = std::make_shared<const holdfast::Model>(holdfast::load_model(argv[1]));
  holdfast::ContactSettings contact;
  contact.mu = 0.5;
  const holdfast::Problem problem(model, contact, 4);
  const holdfast::Quality quality = problem.report({0, 1, 2, 3});
  // The unit square held at its four edge midpoints with mu = 0.5: Q1 = sqrt(2) / 4.
  std::printf("q1 %.17g\n", quality.q1);
  return std::abs(quality.q1 - std::sqrt(2.0) / 4.0) < 1e-12 ? 0 : 1;
}
