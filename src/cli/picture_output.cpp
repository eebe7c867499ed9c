#include "picture_output.h"

#include <holdfast/element_graph.h>
#include <holdfast/model_io.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <ostream>
#include <filesystem>
#include <stdexcept>

namespace holdfast::cli {

std::string model_label(const ModelOptions& options) {
  const std::string name = std::filesystem::path(options.path).filename().string();
  if (options.refine == 0) return name;
  return fmt::format("{} refined {} time{}", name, options.refine, options.refine == 1 ? "" : "s");
}

void refuse_wrong_dimension(const PictureOptions& pictures, const Model& model) {
  if (!pictures.svg.empty() && model.dimension() != 2) {
    throw std::invalid_argument(
        fmt::format("--svg {}: SVG pictures are of 2D models, and {} is 3D (use --ply FILE)", pictures.svg, model.source()));
  }
  if (!pictures.ply.empty() && model.dimension() != 3) {
    throw std::invalid_argument(
        fmt::format("--ply {}: PLY pictures are of 3D models, and {} is 2D (use --svg FILE)", pictures.ply, model.source()));
  }
  // The file's name says its format to every program that opens it: a PLY written to x.png is
  // refused rather than left for an image viewer to choke on.
  if (!pictures.svg.empty() && file_extension(pictures.svg) != "svg") {
    throw std::invalid_argument(fmt::format("--svg {}: the picture is an SVG file: name it .svg", pictures.svg));
  }
  if (!pictures.ply.empty() && file_extension(pictures.ply) != "ply") {
    throw std::invalid_argument(fmt::format("--ply {}: the picture is a PLY file: name it .ply", pictures.ply));
  }
  if (!pictures.distance_map.empty()) {
    const std::string wanted = model.dimension() == 2 ? "svg" : "ply";
    if (file_extension(pictures.distance_map) != wanted) {
      throw std::invalid_argument(fmt::format("--distance-map {}: the distance map of a {}D model is a .{} file",
                                              pictures.distance_map, model.dimension(), wanted));
    }
    if (pictures.from && (*pictures.from < 0 || *pictures.from >= model.element_count())) {
      throw std::invalid_argument(fmt::format("--from: element {} is out of range: the model has {} elements (ids 0 to {})",
                                              *pictures.from, model.element_count(), model.element_count() - 1));
    }
  }
}

void write_result_distance_map(const PictureOptions& pictures, const ModelOptions& model_options, const Model& model,
                               int default_from, const std::string& neighborhood, const std::string& distance,
                               std::ostream& notes) {
  if (pictures.distance_map.empty()) return;
  InfoOptions map;
  map.model = model_options;
  map.distance_map = pictures.distance_map;
  map.from = pictures.from ? *pictures.from : default_from;
  if (*map.from < 0) {
    throw std::invalid_argument(
        fmt::format("--distance-map {}: give --from ELEMENT (the set has no element to measure from)", map.distance_map));
  }
  map.neighborhood = neighborhood;
  map.distance = distance;
  write_distance_map(map, model);
  notes << fmt::format("wrote {}: the distance map from element {} ({} distance, {} neighborhood)\n", map.distance_map,
                       *map.from, distance, neighborhood);
}

namespace {

// "4 contacts on 400 segments": what a picture of a result shows.
std::string picture_contents(const Model& model, const report::ResultPicture& picture) {
  const std::size_t contacts = picture.contacts.size();
  return fmt::format("{} contact{} on {} {}", contacts, contacts == 1 ? "" : "s", model.element_count(),
                     model.dimension() == 2 ? "segments" : "triangles");
}

}  // namespace

void write_pictures(const PictureOptions& pictures, const Model& model, const report::ResultPicture& picture,
                    std::ostream& notes) {
  refuse_wrong_dimension(pictures, model);
  if (!pictures.svg.empty()) {
    write_file_atomically(pictures.svg, [&](std::ostream& out) { report::write_result_svg(model, picture, out); });
    notes << fmt::format("wrote {}: an SVG picture of the result ({})\n", pictures.svg, picture_contents(model, picture));
  }
  if (!pictures.ply.empty()) {
    write_file_atomically(pictures.ply, [&](std::ostream& out) { report::write_result_ply(model, picture, out); });
    notes << fmt::format("wrote {}: a PLY picture of the result ({})\n", pictures.ply, picture_contents(model, picture));
  }
}

void write_contacts_file(const std::string& path, const std::vector<Contact>& contacts, int dimension,
                         std::ostream& notes) {
  write_contacts(path, contacts, dimension);
  notes << fmt::format("wrote {}: {} contact{} as {}\n", path, contacts.size(), contacts.size() == 1 ? "" : "s",
                       dimension == 2 ? "x,y,nx,ny" : "x,y,z,nx,ny,nz");
}

report::ResultPicture result_picture(const ModelOptions& model, const Result& result, double mu,
                                     const std::vector<int>& candidates, const std::string& how) {
  report::ResultPicture picture;
  picture.model_label = model_label(model);
  picture.how = how;
  picture.contacts = result.contacts;
  picture.candidates = candidates;
  picture.sampled = result.visited_elements;
  picture.mu = mu;
  picture.quality = result.quality;
  return picture;
}

void check_distance_map_options(const InfoOptions& options, const Model* model) {
  // CLI11 already insists on --from and --distance-map together; the names are checked here.
  auto named = [](const std::string& flag, const auto& parse) {
    try {
      parse();
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(flag + ": " + error.what());
    }
  };
  named("--neighborhood", [&] { neighborhood_from_string(options.neighborhood); });
  named("--distance", [&] { distance_kind_from_string(options.distance); });
  if (options.distance_map.empty() || model == nullptr) return;
  const std::string wanted = model->dimension() == 2 ? "svg" : "ply";
  if (file_extension(options.distance_map) != wanted) {
    throw std::invalid_argument(fmt::format("--distance-map {}: the distance map of a {}D model is a .{} file",
                                            options.distance_map, model->dimension(), wanted));
  }
  if (*options.from < 0 || *options.from >= model->element_count()) {
    throw std::invalid_argument(fmt::format("--from: element {} is out of range: the model{} has {} elements (ids 0 to {})",
                                            *options.from,
                                            options.model.refine > 0 ? fmt::format(" refined {} times", options.model.refine) : "",
                                            model->element_count(), model->element_count() - 1));
  }
}

nlohmann::json write_distance_map(const InfoOptions& options, const Model& model) {
  check_distance_map_options(options, &model);
  const report::DistanceMap map =
      report::distance_map(model, *options.from, neighborhood_from_string(options.neighborhood),
                           distance_kind_from_string(options.distance), model_label(options.model));
  write_file_atomically(options.distance_map, [&](std::ostream& out) {
    if (model.dimension() == 2) {
      report::write_distance_map_svg(model, map, out);
    } else {
      report::write_distance_map_ply(model, map, out);
    }
  });
  long long unreachable = 0;
  for (double d : map.distances) unreachable += std::isfinite(d) ? 0 : 1;
  return {{"file", options.distance_map},
          {"from", map.from},
          {"neighborhood", options.neighborhood},
          {"distance", options.distance},
          {"largest_distance", map.largest_finite()},
          {"unreachable", unreachable}};
}

}  // namespace holdfast::cli
