#include "report/pictures.h"

#include "report/picture_drawing.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace holdfast::report {
namespace {

using namespace drawing;

// Stops of matplotlib's viridis (a CC0 colour map, designed so that lightness grows evenly and
// reads for colour-blind eyes), at t = 0, 1/8, ..., 1; linear in between.
constexpr std::array<Rgb, 9> kScaleStops{{{68, 1, 84},
                                          {71, 44, 122},
                                          {59, 81, 139},
                                          {44, 113, 142},
                                          {33, 144, 141},
                                          {39, 173, 129},
                                          {92, 200, 99},
                                          {170, 220, 50},
                                          {253, 231, 37}}};

// Ticks of the colour bar: 0 and the largest distance, and up to three between at round values.
std::vector<double> scale_ticks(double largest) {
  if (!(largest > 0)) return {0.0};
  const double rough = largest / 4;
  const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
  double step = magnitude;
  for (double factor : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (factor * magnitude >= rough) {
      step = factor * magnitude;
      break;
    }
  }
  std::vector<double> ticks{0.0};
  for (double tick = step; tick < largest * (1 - 0.12); tick += step) ticks.push_back(tick);
  ticks.push_back(largest);
  return ticks;
}

std::string distance_unit(DistanceKind kind) { return kind == DistanceKind::discrete ? "steps" : "model units"; }

}  // namespace

double DistanceMap::largest_finite() const {
  double largest = 0.0;
  for (double d : distances) {
    if (std::isfinite(d)) largest = std::max(largest, d);
  }
  return largest;
}

std::string DistanceMap::title() const {
  return fmt::format("{}: distance from {} {}", model_label, dimension == 2 ? "segment" : "triangle", from);
}

DistanceMap distance_map(const Model& model, int from, Neighborhood neighborhood, DistanceKind kind,
                         std::string model_label) {
  if (from < 0 || from >= model.element_count()) {
    throw std::invalid_argument(fmt::format("--from: element {} is out of range: the model has {} elements (ids 0 to {})",
                                            from, model.element_count(), model.element_count() - 1));
  }
  DistanceMap map;
  map.model_label = std::move(model_label);
  map.from = from;
  map.neighborhood = neighborhood;
  map.kind = kind;
  map.dimension = model.dimension();
  map.distances = ElementGraph(model, neighborhood, kind).distances_from(from);
  return map;
}

std::string DistanceMap::subtitle() const {
  if (dimension == 2) {
    return kind == DistanceKind::discrete ? "discrete distance: each step to the next segment costs 1"
                                          : "euclidean distance: each step costs the distance between the two midpoints";
  }
  const std::string cost = kind == DistanceKind::discrete ? "discrete distance (each step 1)"
                                                          : "euclidean distance (each step centre to centre)";
  return cost + " over the " +
         (neighborhood == Neighborhood::standard ? "standard neighbourhood (triangles sharing an edge)"
                                                 : "extended neighbourhood (triangles sharing a vertex)");
}

Rgb scale_colour(double t) {
  const double clamped = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const double position = clamped * static_cast<double>(kScaleStops.size() - 1);
  const std::size_t low = std::min(static_cast<std::size_t>(position), kScaleStops.size() - 2);
  const double f = position - static_cast<double>(low);
  auto channel = [f](unsigned char a, unsigned char b) {
    return static_cast<unsigned char>(std::lround((1 - f) * a + f * b));
  };
  const Rgb& a = kScaleStops[low];
  const Rgb& b = kScaleStops[low + 1];
  return {channel(a.red, b.red), channel(a.green, b.green), channel(a.blue, b.blue)};
}

Rgb distance_colour(const DistanceMap& map, int element) {
  if (element == map.from) return kSourceColour;
  const double d = map.distances[static_cast<std::size_t>(element)];
  if (!std::isfinite(d)) return kUnreachableColour;
  const double largest = map.largest_finite();
  return scale_colour(largest > 0 ? d / largest : 0.0);
}

void write_distance_map_svg(const Model& model, const DistanceMap& map, std::ostream& out) {
  require_dimension(model, 2, "an SVG distance map");
  const std::string title = map.title();
  SvgDocument svg;
  const Frame frame(model, svg_heading(svg, title, map.subtitle()));
  svg.body += fmt::format("<polygon id=\"contour\" points=\"{}\" fill=\"#f1f4f8\" stroke=\"none\"/>\n",
                          contour_points(model, frame));
  auto segment = [&](int e, const std::string& stroke, double width, const std::string& id) {
    const auto ends = model.element_vertices(e);
    const Eigen::Vector2d a = frame.point(model.vertices()[static_cast<std::size_t>(ends[0])]);
    const Eigen::Vector2d b = frame.point(model.vertices()[static_cast<std::size_t>(ends[1])]);
    svg.body += fmt::format(
        "<line{} x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\"/>\n",
        id.empty() ? "" : " id=\"" + id + "\"", px(a.x()), px(a.y()), px(b.x()), px(b.y()), stroke, width);
  };
  svg.body += "<g id=\"distances\">\n";
  for (int e = 0; e < model.element_count(); ++e) {
    if (e != map.from) segment(e, hex(distance_colour(map, e)), 8, "segment-" + std::to_string(e));
  }
  // The source last, white in a dark outline, so that its neighbours' round caps do not cover it.
  segment(map.from, kInk, 12, "");
  segment(map.from, hex(kSourceColour), 8, "segment-" + std::to_string(map.from));
  svg.body += "</g>\n";
  const Eigen::Vector2d source = frame.point(model.centre(map.from));
  const Eigen::Vector2d outward = -Frame::direction(model.inward_normal(map.from));
  const Eigen::Vector2d label = source + 30 * outward;
  svg.text(label.x(), label.y() + 4, 12, "from " + std::to_string(map.from),
           " text-anchor=\"middle\" font-weight=\"bold\"");

  // The colour bar: the scale's stops as a gradient, ticks at round distances.
  const double largest = map.largest_finite();
  const double bar_left = 60, bar_width = kWidth - 120, bar_top = frame.bottom() + 4, bar_height = 14;
  svg.body += "<defs><linearGradient id=\"scale\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">\n";
  for (std::size_t i = 0; i < kScaleStops.size(); ++i) {
    svg.body += fmt::format("<stop offset=\"{:.4f}\" stop-color=\"{}\"/>\n",
                            static_cast<double>(i) / static_cast<double>(kScaleStops.size() - 1), hex(kScaleStops[i]));
  }
  svg.body += "</linearGradient></defs>\n";
  svg.body += fmt::format(
      "<rect id=\"colour-bar\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"url(#scale)\" stroke=\"{}\" "
      "stroke-width=\"0.8\"/>\n",
      px(bar_left), px(bar_top), px(bar_width), px(bar_height), kInk);
  for (double tick : scale_ticks(largest)) {
    const double x = bar_left + (largest > 0 ? tick / largest : 0.0) * bar_width;
    svg.body += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"0.8\"/>\n",
                            px(x), px(bar_top + bar_height), px(bar_top + bar_height + 4), kInk);
    svg.text(x, bar_top + bar_height + 17, 11, fmt::format("{:.3g}", tick), " text-anchor=\"middle\"");
  }
  svg.text(kWidth / 2, bar_top + bar_height + 35, 12,
           fmt::format("distance from segment {} ({}): near dark, far light", map.from, distance_unit(map.kind)),
           " text-anchor=\"middle\"");
  svg.height = bar_top + bar_height + 48;
  svg.write(out, title);
}

void write_distance_map_ply(const Model& model, const DistanceMap& map, std::ostream& out) {
  require_dimension(model, 3, "a PLY distance map");
  std::vector<Rgb> colours;
  for (int e = 0; e < model.element_count(); ++e) colours.push_back(distance_colour(map, e));
  const double largest = map.largest_finite();
  std::vector<std::string> comments{"holdfast distance map: " + map.title(), map.subtitle(),
                                    fmt::format("faces are the model's triangles in element order; triangle {} (the "
                                                "source) is {}, unreachable ones {}",
                                                map.from, rgb_words(kSourceColour), rgb_words(kUnreachableColour))};
  for (std::size_t i = 0; i < kScaleStops.size(); ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(kScaleStops.size() - 1);
    comments.push_back(fmt::format("scale {:.6g} {} {}", t * largest, rgb_words(kScaleStops[i]), distance_unit(map.kind)));
  }
  write_ply(out, model_mesh(model, colours), comments);
}

}  // namespace holdfast::report
