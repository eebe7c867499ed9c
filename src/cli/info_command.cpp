#include "commands.h"
#include "result_text.h"

#include "help_format.h"
#include "output.h"
#include "picture_output.h"

#include <holdfast/contact.h>
#include <holdfast/element_ids.h>
#include <holdfast/errors.h>
#include <holdfast/mesh_io.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>
#include <holdfast/wrench.h>

#include <Eigen/Geometry>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <stdexcept>

namespace holdfast::cli {

namespace {

// "1.2 GB (swap, 8 cone edges, 3 starts: ...)": the estimate of search_memory_json, in MB or GB.
std::string search_memory_text(const nlohmann::json& memory) {
  const auto size = [](double bytes) {
    return bytes >= 1e9 ? fmt::format("{:.2f} GB", bytes / 1e9) : fmt::format("{:.0f} MB", std::ceil(bytes / 1e6));
  };
  return fmt::format("about {} for a swap search ({} cone edges, {} starts: wrench table {}, model {}, graph {}, "
                     "sequences {})",
                     size(memory["bytes"].get<double>()), memory["cone_edges"].get<int>(), memory["starts"].get<int>(),
                     size(memory["wrench_table_bytes"].get<double>()), size(memory["model_bytes"].get<double>()),
                     size(memory["graph_bytes"].get<double>()), size(memory["sequence_bytes"].get<double>()));
}

// What info adds when regions are given: how many elements they leave to choose from.
struct InfoSelection {
  std::optional<std::size_t> count;
  std::string given;  // the flags, as the settings print them
};

InfoSelection info_selection(const CaseSettings& settings, const Model& model, int refine) {
  InfoSelection selection;
  if (!settings.regions && !settings.excluded_regions) return selection;
  selection.count = settings.selection(model, refine).size();
  if (settings.regions) selection.given = "--region " + regions_text(*settings.regions);
  if (settings.excluded_regions) {
    selection.given += (selection.given.empty() ? "" : " ") + std::string("--exclude-region ") +
                       regions_text(*settings.excluded_regions);
  }
  return selection;
}

// info on a mesh that is not closed: what is wrong and where, with closed false (exit 0), as the
// SPEC asks. `surface` is the mesh as an open surface when it is one (consistently oriented, no
// edge on more than two triangles): what --allow-open takes, and info says what that uses; the
// other commands refuse it without that option, and every other open mesh.
std::optional<int> report_open_mesh(const InfoOptions& info, std::ostream& out, const Model* surface = nullptr,
                                    const InfoSelection& selection = {}) {
  const std::string extension = file_extension(info.model.path);
  if (extension == "xy" || extension == "csv") return std::nullopt;
  std::error_code ignored;
  if (std::filesystem::is_directory(info.model.path, ignored)) return std::nullopt;  // load_model says so
  const RawMesh mesh = read_mesh_file(info.model.path);
  // Only a mesh that fails for being open is reported; other faults keep the model's own error.
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= vertex_count || t[k] == t[(k + 1) % 3]) return std::nullopt;
    }
  }
  const SurfaceDefects defects = surface_defects(mesh);
  if (defects.closed() || mesh.triangles.empty()) return std::nullopt;
  if (!info.distance_map.empty()) {
    throw InputError(info.model.path, 0, "the mesh is not closed: no distance map (see 'holdfast info " +
                                             info.model.path + "')");
  }
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  const auto [a, b] = defects.first_edge;
  const double scale = (hi - lo).norm();
  if (info.model.json) {
    nlohmann::json json = {
        {"model", info.model.path},
        {"refine", info.model.refine},
        {"dimension", 3},
        {"elements", mesh.triangles.size()},
        {"element_count", mesh.triangles.size()},
        {"element_kind", "triangle"},
        {"vertices", mesh.vertices.size()},
        {"closed", false},
        {"boundary_edges", defects.boundary_edges},
        {"nonmanifold_edges", defects.nonmanifold_edges},
        {"first_open_edge",
         {{"vertices", {a, b}},
          {"points", {point_json(mesh.vertices[a], 3), point_json(mesh.vertices[b], 3)}},
          {"line", defects.first_edge_line == 0 ? nlohmann::json() : nlohmann::json(defects.first_edge_line)}}},
        {"surface_area", area},
        {"bounding_box", {{"min", point_json(lo, 3)}, {"max", point_json(hi, 3)}}},
    };
    if (surface) {
      json["open_surface"] = api::open_surface_json(*surface);
      json["centroid"] = point_json(surface->centroid(), 3);  // the area centroid
      json["rho"] = surface->radius_about(surface->centroid());
    }
    if (selection.count) json["selected"] = *selection.count;
    if (surface) json["search_memory"] = api::search_memory_json(*surface);
    out << json_text(json, 2) << '\n';
    return 0;
  }
  const auto line = [&out](const std::string& label, const std::string& value) {
    out << fmt::format("{:<16}{}\n", label, value);
  };
  line("model", fmt::format("{} (3D, {})", info.model.path, count_of(static_cast<long long>(mesh.triangles.size()), "triangle")));
  line("vertices", std::to_string(mesh.vertices.size()));
  line("closed", fmt::format("no: {} and {} (each edge of a closed mesh has exactly two triangles)",
                             count_of(defects.boundary_edges, "boundary edge"),
                             count_of(defects.nonmanifold_edges, "non-manifold edge")));
  line("first open edge", fmt::format("vertices {} {}, {} to {}{}", a, b, human_point(mesh.vertices[a], 3, scale),
                                      human_point(mesh.vertices[b], 3, scale),
                                      defects.first_edge_line > 0 ? fmt::format(" (line {})", defects.first_edge_line) : ""));
  line("surface area", human(area));
  line("bounding box", human_point(lo, 3, scale) + " to " + human_point(hi, 3, scale));
  if (!surface) {
    out << labelled_line("note", "search, evaluate and check need a closed mesh, or an open surface (consistently "
                                 "oriented, no edge on more than two triangles) with --allow-open",
                         16);
    return 0;
  }
  const double rho = surface->radius_about(surface->centroid());
  // Long lines wrap under their label, as evaluate's do.
  out << labelled_line("open surface", std::string("search, evaluate and check take it with --allow-open; normals ") +
                                           (surface->reversed() ? "flipped (--flip-normals): clockwise seen from outside"
                                                                : "as its triangles wind: counter-clockwise seen from "
                                                                  "outside (--flip-normals turns them)"),
                       16);
  out << labelled_line("centroid", human_point(surface->centroid(), 3, rho) +
                                       "  (area centroid: the torque origin unless --torque-origin is given)",
                       16);
  line("rho", human(rho) + "  (largest distance from the area centroid to a vertex)");
  if (selection.count) {
    line("selected", fmt::format("{} of {} elements ({})", *selection.count, surface->element_count(), selection.given));
  }
  line("search memory", search_memory_text(api::search_memory_json(*surface)));
  return 0;
}

}  // namespace

int info_command(const InfoOptions& info, std::ostream& out) {
  const ModelOptions& options = info.model;
  check_distance_map_options(info, nullptr);
  ParamMap given = info.surface;
  const CaseSettings settings = CaseSettings::take(given, /*search=*/true);
  api::ModelSource loaded;
  try {
    loaded = load_refined_model(options);
  } catch (const InputError&) {
    if (const auto status = report_open_mesh(info, out)) return *status;
    throw;
  }
  loaded.model = settings.surface(loaded.model);
  const Model& model = *loaded.model;
  const InfoSelection selection = info_selection(settings, model, options.refine);
  if (!model.closed()) return *report_open_mesh(info, out, &model, selection);
  nlohmann::json json = model_json(model, options.refine);
  if (selection.count) json["selected"] = *selection.count;
  if (!info.distance_map.empty()) json["distance_map"] = write_distance_map(info, model);
  if (options.json) {
    out << json_text(json, 2) << '\n';
    return 0;
  }
  const bool two_d = model.dimension() == 2;
  const double rho = model.radius_about(model.centroid());
  const auto line = [&out](const std::string& label, const std::string& value) {
    out << fmt::format("{:<16}{}\n", label, value);
  };
  const auto& box = json["bounding_box"];
  const auto corner = [&](const nlohmann::json& point) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < point.size(); ++i) p[i] = point[i].get<double>();
    return human_point(p, model.dimension(), rho);
  };
  line("model", describe_model(model, options.refine));
  line("vertices", std::to_string(model.vertex_count()));
  line("closed", std::string("yes, ") + (two_d ? (model.reversed() ? "clockwise" : "counter-clockwise")
                                               : (model.reversed() ? "facing inward" : "facing outward")));
  line(two_d ? "area" : "volume", human(model.content()));
  line(two_d ? "perimeter" : "surface area", human(json[two_d ? "perimeter" : "surface_area"].get<double>()));
  line("bounding box", corner(box["min"]) + " to " + corner(box["max"]));
  line("centroid", human_point(model.centroid(), model.dimension(), rho));
  line("rho", human(rho) + "  (largest distance from the centroid to a vertex)");
  const auto& sizes = json[two_d ? "segment_length" : "triangle_area"];
  line(two_d ? "segment length" : "triangle area",
       human(sizes["min"].get<double>()) + " to " + human(sizes["max"].get<double>()));
  if (selection.count) {
    line("selected", fmt::format("{} of {} elements ({})", *selection.count, model.element_count(), selection.given));
  }
  line("search memory", search_memory_text(json["search_memory"]));
  if (json.contains("distance_map")) {
    const auto& map = json["distance_map"];
    out << fmt::format("distance map {}: from element {}, {} distance, {} neighborhood, largest {}\n",
                       info.distance_map, *info.from, info.distance, info.neighborhood,
                       human(map["largest_distance"].get<double>()));
  }
  return 0;
}

int refine_command(const RefineOptions& options, std::ostream& out) {
  const api::ModelSource source = load_refined_model({options.path, options.times, false}, "--times");
  const Model& model = *source.model;
  save_model(model, options.output);
  if (options.json) {
    const nlohmann::json json{{"model", options.path}, {"times", options.times}, {"output", options.output},
                              {"elements", model.element_count()}, {"vertices", model.vertex_count()}};
    out << json_text(json, 2) << '\n';
  } else {
    out << fmt::format("wrote {}: {}, {} ({} refined {})\n", options.output,
                       count_of(model.element_count(), model.dimension() == 2 ? "segment" : "triangle"),
                       count_of(model.vertex_count(), "vertex", "vertices"), options.path, count_of(options.times, "time"));
  }
  return 0;
}

}  // namespace holdfast::cli
