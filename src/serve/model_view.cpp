#include "serve/model_view.h"

#include <holdfast/case_settings.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace holdfast::serve {
namespace {

// x, y (2D) or x, y, z (3D) of each point, one flat array.
template <typename Points>
nlohmann::json flat(const Points& points, int dimension) {
  std::vector<float> values;
  values.reserve(points.size() * static_cast<std::size_t>(dimension));
  for (const auto& point : points) {
    for (int i = 0; i < dimension; ++i) values.push_back(static_cast<float>(point[i]));
  }
  return values;
}

// The contact settings this model refuses even at their defaults (cone-edges on a contour, whose
// cones have their 2 edges): asked of the declarations and the checks every front end runs, one
// setting at a time, so that the page need not know which they are.
std::vector<std::string> inapplicable_settings(const Model& model) {
  std::vector<std::string> refused;
  for (const auto& setting : CaseSettings::contact_declaration().settings()) {
    ParamMap given{{setting.name, setting.default_setting().text()}};
    try {
      (void)CaseSettings::take(given, /*search=*/false).contact(model);
    } catch (const std::invalid_argument&) {
      refused.push_back(setting.name);
    }
  }
  return refused;
}

}  // namespace

nlohmann::json model_view(const api::ModelSource& source) {
  const Model& model = *source.model;
  const int d = model.dimension();
  std::vector<Eigen::Vector3d> centres, normals;
  centres.reserve(model.element_count());
  normals.reserve(model.element_count());
  for (int e = 0; e < model.element_count(); ++e) {
    centres.push_back(model.centre(e));
    normals.push_back(model.inward_normal(e));
  }
  nlohmann::json view = api::info(source);
  view["name"] = source.name;
  view["refine"] = source.refine;
  view["dimension"] = d;
  view["element_count"] = model.element_count();
  view["vertices"] = flat(model.vertices(), d);  // 2D: the contour, segment i from vertex i to i + 1
  if (d == 3) {
    std::vector<int> faces;
    faces.reserve(model.triangles().size() * 3);
    for (const auto& triangle : model.triangles()) faces.insert(faces.end(), triangle.begin(), triangle.end());
    view["faces"] = faces;
  }
  view["centres"] = flat(centres, d);
  view["normals"] = flat(normals, d);
  view["centroid"] = std::vector<double>(model.centroid().data(), model.centroid().data() + d);
  view["rho"] = model.radius_about(model.centroid());
  view["inapplicable_settings"] = inapplicable_settings(model);
  return view;
}

}  // namespace holdfast::serve
