#include "report/pictures.h"

#include "report/format.h"
#include "report/picture_drawing.h"

#include <fmt/core.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace holdfast::report {
namespace {

using namespace drawing;

std::vector<bool> membership(const std::vector<int>& ids, int count) {
  std::vector<bool> member(static_cast<std::size_t>(count), false);
  for (int id : ids) {
    if (id >= 0 && id < count) member[static_cast<std::size_t>(id)] = true;
  }
  return member;
}

// Splits `items` into lines of about `width` characters, joined by `separator`.
std::vector<std::string> wrapped(const std::vector<std::string>& items, const std::string& separator,
                                 std::size_t width) {
  std::vector<std::string> lines(1);
  for (const auto& item : items) {
    if (!lines.back().empty() && lines.back().size() + separator.size() + item.size() > width) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : separator) + item;
  }
  return lines;
}

// A legend swatch (a dot) and its words; returns the x after them.
double legend_dot(SvgDocument& svg, double x, double y, double radius, const Rgb& colour, const std::string& words) {
  svg.body += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n", px(x + 5), px(y - 4), radius,
                          hex(colour));
  svg.text(x + 14, y, 12, words);
  return x + 14 + 6.8 * static_cast<double>(words.size()) + 18;  // DejaVu Sans 12 px: about 6.8 px a character
}

void draw_contact(SvgDocument& svg, const Frame& frame, const Contact& contact, int number, double mu) {
  const Eigen::Vector2d p = frame.point(contact.point);
  const Eigen::Vector2d n = Frame::direction(contact.normal);
  // t = (-n_y, n_x) in the model; the picture's y is flipped, which flips t too.
  const Eigen::Vector3d t_model(-contact.normal.y(), contact.normal.x(), 0.0);
  const Eigen::Vector2d t = t_model.norm() > 0 ? Frame::direction(t_model) : Eigen::Vector2d(n.y(), -n.x());
  constexpr double kConeLength = 38.0;  // along n; the edges n +- mu t are sqrt(1 + mu^2) times longer
  constexpr double kPinLength = 26.0, kHeadLength = 8.0, kHeadHalfWidth = 4.0, kLabelRadius = 9.5;
  const Eigen::Vector2d left = p + kConeLength * (n + mu * t), right = p + kConeLength * (n - mu * t);
  const Eigen::Vector2d pin_start = p - kPinLength * n, head_base = p - kHeadLength * n;
  const Eigen::Vector2d label = p - (kPinLength + kLabelRadius + 4) * n;
  const std::string chosen = hex(kChosenColour);

  svg.body += fmt::format("<g id=\"contact-{}\">\n", number);
  svg.body += fmt::format("<polygon class=\"cone\" points=\"{}\" fill=\"{}\" fill-opacity=\"0.22\" stroke=\"none\"/>\n",
                          points_attribute({p, left, right}), chosen);
  for (const auto& edge : {left, right}) {
    svg.body += fmt::format(
        "<line class=\"cone-edge\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"1.6\" "
        "stroke-linecap=\"round\"/>\n",
        px(p.x()), px(p.y()), px(edge.x()), px(edge.y()), chosen);
  }
  svg.body += fmt::format(
      "<line class=\"pin\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2.2\"/>\n",
      px(pin_start.x()), px(pin_start.y()), px(head_base.x()), px(head_base.y()), kInk);
  svg.body += fmt::format("<polygon class=\"pin-head\" points=\"{}\" fill=\"{}\"/>\n",
                          points_attribute({p, head_base + kHeadHalfWidth * t, head_base - kHeadHalfWidth * t}), kInk);
  svg.body += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.6\" fill=\"{}\" stroke=\"#ffffff\" stroke-width=\"1.2\"/>\n",
                          px(p.x()), px(p.y()), chosen);
  svg.body += fmt::format(
      "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"{}\" stroke-width=\"1.6\"/>\n", px(label.x()),
      px(label.y()), kLabelRadius, chosen);
  svg.text(label.x(), label.y() + 4.2, 12, std::to_string(number),
           " class=\"number\" text-anchor=\"middle\" font-weight=\"bold\"");
  svg.body += "</g>\n";
}

// Of a 3D result picture, in fractions of the model's bounding diagonal: the arrows' length, the
// markers' radius, and how far out from the contact its number is written.
constexpr double kArrowLength = 0.13, kMarkerRadius = 0.018, kLabelDistance = 0.16;
constexpr int kArrowFaces = 60, kMarkerFaces = 20;

double bounding_diagonal(const Model& model) {
  return bounding_box(model.vertices()).diagonal().norm();
}

// A closed arrow of `sides`-gon rings: a shaft from `tip - length n` to the head, then a cone
// whose tip is `tip`, all wound outward.
void add_arrow(Mesh& mesh, const Eigen::Vector3d& tip, const Eigen::Vector3d& normal, double size, const Rgb& colour) {
  constexpr int kSides = 12;
  const double length = kArrowLength * size, shaft_radius = 0.006 * size, head_radius = 0.016 * size, head_length = 0.04 * size;
  const Eigen::Vector3d d = normal.normalized();
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);  // u x v = d
  const Eigen::Vector3d base = tip - length * d, head = tip - head_length * d;
  auto ring = [&](const Eigen::Vector3d& centre, double radius) {
    const int first = static_cast<int>(mesh.vertices.size());
    for (int i = 0; i < kSides; ++i) {
      const double angle = 2 * M_PI * i / kSides;
      mesh.vertices.push_back(centre + radius * (std::cos(angle) * u + std::sin(angle) * v));
    }
    return first;
  };
  auto point = [&](const Eigen::Vector3d& p) {
    mesh.vertices.push_back(p);
    return static_cast<int>(mesh.vertices.size()) - 1;
  };
  auto face = [&](int a, int b, int c) {
    mesh.faces.push_back({a, b, c});
    mesh.colours.push_back(colour);
  };
  const int shaft_low = ring(base, shaft_radius), shaft_high = ring(head, shaft_radius);
  const int head_ring = ring(head, head_radius);
  const int base_centre = point(base), head_centre = point(head), tip_point = point(tip);
  for (int i = 0; i < kSides; ++i) {
    const int j = (i + 1) % kSides;
    face(shaft_low + i, shaft_low + j, shaft_high + j);  // side, facing away from the axis
    face(shaft_low + i, shaft_high + j, shaft_high + i);
    face(base_centre, shaft_low + j, shaft_low + i);     // the cap away from the surface
    face(head_ring + i, head_ring + j, tip_point);       // the cone
    face(head_centre, head_ring + j, head_ring + i);     // the cone's back
  }
}

// A marker at a contact: an icosahedron of radius `radius` centred on it (20 faces), so that a
// contact reads among thousands of triangles whatever the size of its own.
void add_marker(Mesh& mesh, const Eigen::Vector3d& centre, double radius, const Rgb& colour) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  const std::array<Eigen::Vector3d, 12> corners{{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
  static constexpr int kFaces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  const int first = static_cast<int>(mesh.vertices.size());
  for (const auto& corner : corners) mesh.vertices.push_back(centre + radius * corner.normalized());
  for (const auto& face : kFaces) {
    mesh.faces.push_back({first + face[0], first + face[1], first + face[2]});
    mesh.colours.push_back(colour);
  }
}

}  // namespace

std::string result_title(const ResultPicture& picture) {
  const std::string quality = picture.quality.force_closure
                                  ? "Q1 = " + short_number(picture.quality.q1)
                                  : "not force closure (signed Q1 = " + short_number(picture.quality.signed_q1) + ")";
  return fmt::format("{}: m = {}, mu = {}, {}", picture.model_label, picture.contacts.size(), short_number(picture.mu),
                     quality);
}

void write_result_svg(const Model& model, const ResultPicture& picture, std::ostream& out) {
  require_dimension(model, 2, "an SVG picture of a result");
  SvgDocument svg;
  const double top = svg_heading(svg, result_title(picture), picture.how);
  const Frame frame(model, top);

  svg.body += fmt::format("<polygon id=\"contour\" points=\"{}\" fill=\"#f1f4f8\" stroke=\"{}\" stroke-width=\"1.6\" "
                          "stroke-linejoin=\"round\"/>\n",
                          contour_points(model, frame), kInk);
  const std::vector<bool> sampled = membership(picture.sampled, model.element_count());
  std::vector<int> candidates = picture.candidates;
  if (candidates.empty()) {
    for (int e = 0; e < model.element_count(); ++e) candidates.push_back(e);
  }
  svg.body += "<g id=\"candidates\">\n";
  for (int e : candidates) {
    const Eigen::Vector2d c = frame.point(model.centre(e));
    const bool visited = sampled[static_cast<std::size_t>(e)];
    svg.body += fmt::format("<circle id=\"candidate-{}\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n", e, px(c.x()),
                            px(c.y()), visited ? "2.3" : "1.7", hex(visited ? kSampledColour : kCandidateColour));
  }
  svg.body += "</g>\n";
  for (std::size_t i = 0; i < picture.contacts.size(); ++i) {
    draw_contact(svg, frame, picture.contacts[i], static_cast<int>(i) + 1, picture.mu);
  }

  // Legend: what the marks are, then which contact each number is.
  double y = frame.bottom() + 6;
  double x = legend_dot(svg, kSideMargin, y, 4, kChosenColour, "chosen contact, its friction cone and pin");
  if (!picture.sampled.empty()) x = legend_dot(svg, x, y, 2.3, kSampledColour, "visited candidate");
  legend_dot(svg, x, y, 1.7, kCandidateColour, picture.sampled.empty() ? "candidate" : "not visited");
  std::vector<std::string> numbered;
  for (std::size_t i = 0; i < picture.contacts.size(); ++i) {
    const int element = picture.contacts[i].element;
    numbered.push_back(fmt::format("{} = {}", i + 1,
                                   element >= 0 ? "segment " + std::to_string(element)
                                                : "(" + short_number(picture.contacts[i].point.x()) + ", " +
                                                      short_number(picture.contacts[i].point.y()) + ")"));
  }
  for (const auto& line : wrapped(numbered, ",  ", 84)) {
    if (line.empty()) continue;
    y += 18;
    svg.text(kSideMargin, y, 12, line);
  }
  svg.height = y + 14;
  svg.write(out, result_title(picture));
}

void write_result_ply(const Model& model, const ResultPicture& picture, std::ostream& out) {
  require_dimension(model, 3, "a PLY picture of a result");
  std::vector<Rgb> colours(static_cast<std::size_t>(model.element_count()), kOtherColour);
  // Where the search visited every element (an exhaustive search, a long walk on a small mesh),
  // the sampled colour would cover the model and say nothing: the faces stay plain, and a comment
  // says so.
  const std::vector<bool> visited = membership(picture.sampled, model.element_count());
  const std::vector<bool> offered = picture.candidates.empty()
                                        ? std::vector<bool>(static_cast<std::size_t>(model.element_count()), true)
                                        : membership(picture.candidates, model.element_count());
  bool every_visited = !picture.sampled.empty();
  for (std::size_t e = 0; e < offered.size(); ++e) every_visited = every_visited && (!offered[e] || visited[e]);
  if (!every_visited) {
    for (int e = 0; e < model.element_count(); ++e) {
      if (visited[static_cast<std::size_t>(e)]) colours[static_cast<std::size_t>(e)] = kSampledColour;
    }
  }
  for (const auto& contact : picture.contacts) {
    if (contact.element >= 0 && contact.element < model.element_count()) {
      colours[static_cast<std::size_t>(contact.element)] = kChosenColour;
    }
  }
  Mesh mesh = model_mesh(model, colours);
  const double size = bounding_diagonal(model);
  for (const auto& contact : picture.contacts) {
    add_arrow(mesh, contact.point, contact.normal, size, kArrowColour);
    add_marker(mesh, contact.point, kMarkerRadius * size, kChosenColour);
  }

  std::vector<std::string> comments{"holdfast result picture: " + result_title(picture)};
  if (!picture.how.empty()) comments.push_back(picture.how);
  comments.push_back(fmt::format("faces 0 to {} are the model's triangles in element order; then per contact an "
                                 "arrow of {} faces (its tip on the contact, pointing along the inward normal) and "
                                 "a marker of {} faces (a ball of radius {:.4g} on the contact)",
                                 model.element_count() - 1, kArrowFaces, kMarkerFaces, kMarkerRadius * size));
  if (every_visited) comments.push_back("note every candidate element was sampled: none is marked so");
  comments.push_back("colour chosen " + rgb_words(kChosenColour));
  if (!every_visited && !picture.sampled.empty()) comments.push_back("colour sampled " + rgb_words(kSampledColour));
  comments.push_back("colour other " + rgb_words(kOtherColour));
  comments.push_back("colour arrow " + rgb_words(kArrowColour));
  for (std::size_t i = 0; i < picture.contacts.size(); ++i) {
    const auto& c = picture.contacts[i];
    comments.push_back(fmt::format("contact {} element {} point {:.6g} {:.6g} {:.6g} normal {:.4f} {:.4f} {:.4f}", i + 1,
                                   c.element, c.point.x() + 0.0, c.point.y() + 0.0, c.point.z() + 0.0,
                                   c.normal.x() + 0.0, c.normal.y() + 0.0, c.normal.z() + 0.0));
  }
  // Where a viewer writes each contact's number: beyond the arrow's outer end.
  for (std::size_t i = 0; i < picture.contacts.size(); ++i) {
    const auto& c = picture.contacts[i];
    const Eigen::Vector3d at = c.point - kLabelDistance * size * c.normal.normalized();
    comments.push_back(fmt::format("label {} at {:.6g} {:.6g} {:.6g}", i + 1, at.x() + 0.0, at.y() + 0.0, at.z() + 0.0));
  }
  write_ply(out, mesh, comments);
}

}  // namespace holdfast::report
