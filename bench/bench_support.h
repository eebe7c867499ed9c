// What the benchmark files share: the datasets, loaded once, and the paper's reference objects.
#pragma once

#include <holdfast/model.h>
#include <holdfast/model_io.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::bench {

inline std::shared_ptr<const Model> model(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const Model>> cache;
  auto& slot = cache[name];
  if (!slot) slot = std::make_shared<const Model>(load_model(std::string(HOLDFAST_DATASETS_DIR) + "/" + name));
  return slot;
}

// The paper's five examples at the paper's sizes, as the benchmarks index them.
inline const std::vector<std::string>& reference_objects() {
  static const std::vector<std::string> objects = {"rectangle-3x1-256.xy", "ellipse-2x1-400.xy", "tetrahedron-256.off",
                                                   "dodecahedron-960.off", "pawn-1248.off"};
  return objects;
}

// The paper's visit cap per object: every element for the 2D objects and the tetrahedron, 200
// for the dodecahedron, 300 for the pawn (0 = no cap).
inline long long paper_visit_cap(const std::string& object) {
  if (object == "dodecahedron-960.off") return 200;
  if (object == "pawn-1248.off") return 300;
  return 0;
}

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace holdfast::bench
