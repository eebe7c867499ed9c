#include "api/output.h"

#include "api/evaluation_fields.h"

#include <holdfast/search_memory.h>

#include <fmt/core.h>

#include <cmath>

namespace holdfast::api {

nlohmann::json point_json(const Eigen::Vector3d& point, int dimension) {
  nlohmann::json json = nlohmann::json::array({point.x(), point.y()});
  if (dimension == 3) json.push_back(point.z());
  return json;
}

nlohmann::json model_json(const Model& model, int refine) {
  const bool two_d = model.dimension() == 2;
  double smallest = model.element_size(0), largest = smallest, total = 0.0;
  for (int e = 0; e < model.element_count(); ++e) {
    smallest = std::min(smallest, model.element_size(e));
    largest = std::max(largest, model.element_size(e));
    total += model.element_size(e);
  }
  Eigen::Vector3d lo = model.vertices().front(), hi = lo;
  for (const auto& v : model.vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  nlohmann::json json = {
      {"model", model.source()},
      {"refine", refine},
      {"dimension", model.dimension()},
      {"elements", model.element_count()},  // the SPEC's name for info; element_count as everywhere else
      {"element_count", model.element_count()},
      {"element_kind", two_d ? "segment" : "triangle"},
      {"vertices", model.vertex_count()},
      {"closed", model.closed()},
      {"orientation", two_d ? (model.reversed() ? "clockwise" : "counter-clockwise")
                            : (model.reversed() ? "inward" : "outward")},
      {two_d ? "area" : "volume", model.content()},
      {two_d ? "perimeter" : "surface_area", total},
      {"centroid", point_json(model.centroid(), model.dimension())},
      {"rho", model.radius_about(model.centroid())},
      {"bounding_box", {{"min", point_json(lo, model.dimension())}, {"max", point_json(hi, model.dimension())}}},
      {two_d ? "segment_length" : "triangle_area", {{"min", smallest}, {"max", largest}}},
  };
  // An open surface has no volume: what it has is its boundary and how its normals were taken.
  if (!model.closed()) {
    json.erase("volume");
    json["open_surface"] = open_surface_json(model);
  }
  json["search_memory"] = search_memory_json(model);
  return json;
}

nlohmann::json search_memory_json(const Model& model) {
  const SearchMemory memory = search_memory(model, ContactSettings{}.cone_edges);
  return {{"bytes", memory.total()},         {"cone_edges", memory.cone_edges}, {"starts", memory.starts},
          {"model_bytes", memory.model},     {"wrench_table_bytes", memory.wrenches},
          {"graph_bytes", memory.graph},     {"sequence_bytes", memory.sequences}};
}

nlohmann::json open_surface_json(const Model& model) {
  JsonFields out;
  write_open_surface(out, model);
  return out.take();
}

nlohmann::json contact_json(const ContactSettings& settings, const TorqueFrame& frame, int dimension) {
  JsonFields out;
  write_contact_settings(out, settings, frame, dimension);
  return out.take();
}

std::string human(double value) { return fmt::format("{:.10g}", value); }

std::string labelled_line(const std::string& label, const std::string& text, std::size_t indent) {
  std::string out = label + std::string(indent > label.size() ? indent - label.size() : 1, ' ');
  std::size_t column = out.size();
  std::size_t start = 0;
  bool first_word = true;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!first_word && column + 1 + word.size() > 80) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
    } else if (!first_word) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
    first_word = false;
    start = end + 1;
  }
  return out + "\n";
}

std::string count_of(long long count, const std::string& singular, const std::string& plural) {
  return fmt::format("{} {}", count, count == 1 ? singular : plural.empty() ? singular + "s" : plural);
}

// Force closure needs the wrenches to surround the origin of the d-dimensional wrench space
// (d = 3 in 2D, 6 in 3D), so at least d + 1 of them: frictionless contacts give one each (4 in 2D,
// 7 in 3D). With friction, 2 contacts suffice in 2D; in 3D no 2 contacts resist a torque about the
// line through them (every force they apply meets that line), so 3 are needed.
std::string closure_hint(int contacts, int dimension, double mu) {
  const int needed = mu == 0.0 ? (dimension == 2 ? 4 : 7) : (dimension == 2 ? 2 : 3);
  if (contacts >= needed) return {};
  return fmt::format("force closure needs at least {} {} contacts on a {}D object; this set has {}", needed,
                     mu == 0.0 ? "frictionless" : "frictional", dimension, contacts);
}

std::string human_point(const Eigen::Vector3d& raw, int dimension, double scale) {
  // Rounding residue (a centroid at 1e-17 of a symmetric model) reads as 0; JSON keeps it.
  Eigen::Vector3d point = raw;
  const double size = std::max(scale, point.cwiseAbs().maxCoeff());
  for (int i = 0; i < 3; ++i) {
    if (std::abs(point[i]) < 1e-12 * size) point[i] = 0.0;
  }
  return dimension == 2 ? fmt::format("({}, {})", human(point.x()), human(point.y()))
                        : fmt::format("({}, {}, {})", human(point.x()), human(point.y()), human(point.z()));
}

std::string join_ids(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : " ") + std::to_string(id);
  return text;
}

std::string contact_summary(const ContactSettings& settings, const TorqueFrame& frame, int dimension) {
  const std::string cone = settings.mu == 0.0 ? "frictionless"
                           : dimension == 2   ? fmt::format("mu {}, 2 cone edges", human(settings.mu))
                                              : fmt::format("mu {}, {} cone edges", human(settings.mu), settings.cone_edges);
  const std::string lambda = frame.lambda_auto ? fmt::format("lambda auto = 1/rho = {} (rho {})", human(frame.lambda), human(frame.rho))
                                               : fmt::format("lambda {}", human(frame.lambda));
  const std::string origin = frame.origin_at_centroid ? "torque origin centroid " + human_point(frame.origin, dimension)
                                                      : "torque origin " + human_point(frame.origin, dimension);
  return fmt::format("{} ({}), {}, {}", cone, to_string(settings.cone_norm), lambda, origin);
}

}  // namespace holdfast::api
