#include "report/pictures.h"

#include "report/format.h"

#include <holdfast/bounding_box.h>

#include <fmt/core.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace holdfast::report {
namespace {

// --- Shared -----------------------------------------------------------------------------------

void require_dimension(const Model& model, int dimension, const std::string& what) {
  if (model.dimension() != dimension) {
    throw std::invalid_argument(fmt::format("{} draws {}D models; {} is {}D", what, dimension, model.source(),
                                            model.dimension()));
  }
}

std::string hex(const Rgb& colour) {
  return fmt::format("#{:02x}{:02x}{:02x}", colour.red, colour.green, colour.blue);
}

std::vector<bool> membership(const std::vector<int>& ids, int count) {
  std::vector<bool> member(static_cast<std::size_t>(count), false);
  for (int id : ids) {
    if (id >= 0 && id < count) member[static_cast<std::size_t>(id)] = true;
  }
  return member;
}

// --- SVG --------------------------------------------------------------------------------------

constexpr double kWidth = 600.0;         // what a README shows without scaling
constexpr double kSideMargin = 16.0;
constexpr double kModelPad = 46.0;       // room around the contour for the pins and their numbers
constexpr double kMaxModelHeight = 460.0;
constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr const char* kInk = "#2d3748";  // text, contour and pins

std::string px(double value) { return fmt::format("{:.2f}", value + 0.0); }

// Model coordinates to picture pixels: the bounding box scaled uniformly (so that normals keep
// their angles) into the model area, y pointing up as in the model.
class Frame {
 public:
  Frame(const Model& model, double top) {
    const auto [low, high] = bounding_box(model.vertices());
    const double width = std::max(high.x() - low.x(), 1e-300);
    const double height = std::max(high.y() - low.y(), 1e-300);
    const double available = kWidth - 2 * (kSideMargin + kModelPad);
    scale_ = std::min(available / width, kMaxModelHeight / height);
    left_ = (kWidth - scale_ * width) / 2 - scale_ * low.x();
    top_ = top + kModelPad + scale_ * high.y();
    bottom_ = top + 2 * kModelPad + scale_ * height;
  }
  Eigen::Vector2d point(const Eigen::Vector3d& p) const { return {left_ + scale_ * p.x(), top_ - scale_ * p.y()}; }
  // A model direction as a unit direction in the picture.
  static Eigen::Vector2d direction(const Eigen::Vector3d& d) { return Eigen::Vector2d(d.x(), -d.y()).normalized(); }
  double bottom() const { return bottom_; }  // below the model area

 private:
  double scale_ = 1.0, left_ = 0.0, top_ = 0.0, bottom_ = 0.0;
};

std::string points_attribute(const std::vector<Eigen::Vector2d>& points) {
  std::string text;
  for (const auto& p : points) text += (text.empty() ? "" : " ") + px(p.x()) + "," + px(p.y());
  return text;
}

std::string contour_points(const Model& model, const Frame& frame) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& vertex : model.vertices()) points.push_back(frame.point(vertex));
  return points_attribute(points);
}

// The document is built as a string first: its height depends on what is drawn.
struct SvgDocument {
  std::string body;
  double height = 0.0;

  void text(double x, double y, double size, const std::string& content, const std::string& extra = "") {
    body += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"{}\"{}>{}</text>\n", px(x), px(y), size, kInk,
                        extra, xml_escaped(content));
  }
  void write(std::ostream& out, const std::string& title) const {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" "
        "viewBox=\"0 0 {0} {1}\" font-family=\"{2}\">\n",
        kWidth, px(height), kFont);
    out << "<title>" << xml_escaped(title) << "</title>\n";
    out << fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", kWidth, px(height));
    out << body << "</svg>\n";
  }
};

// Title and subtitle; returns the top of what follows.
double svg_heading(SvgDocument& svg, const std::string& title, const std::string& subtitle) {
  svg.text(kSideMargin, 26, 16, title, " font-weight=\"bold\"");
  if (subtitle.empty()) return 36;
  svg.text(kSideMargin, 46, 12, subtitle);
  return 54;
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

// --- PLY --------------------------------------------------------------------------------------

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::vector<Rgb> colours;  // one per face
};

// The model's triangles, face e = element e, wound to face outward (viewers light the front).
Mesh model_mesh(const Model& model, const std::vector<Rgb>& colours) {
  Mesh mesh{model.vertices(), model.triangles(), colours};
  if (model.reversed()) {
    for (auto& face : mesh.faces) std::swap(face[1], face[2]);
  }
  return mesh;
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

std::string comment_text(const std::string& text) {
  std::string line = text;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::replace(line.begin(), line.end(), '\r', ' ');
  return line;
}

void write_ply(std::ostream& out, const Mesh& mesh, const std::vector<std::string>& comments) {
  out << "ply\nformat ascii 1.0\n";
  for (const auto& comment : comments) out << "comment " << comment_text(comment) << '\n';
  out << "element vertex " << mesh.vertices.size() << '\n';
  out << "property float x\nproperty float y\nproperty float z\n";
  out << "element face " << mesh.faces.size() << '\n';
  out << "property list uchar int vertex_indices\n";
  out << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const auto& p : mesh.vertices) out << fmt::format("{:.7g} {:.7g} {:.7g}\n", p.x() + 0.0, p.y() + 0.0, p.z() + 0.0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    const Rgb& colour = mesh.colours[f];
    out << fmt::format("3 {} {} {} {} {} {}\n", face[0], face[1], face[2], colour.red, colour.green, colour.blue);
  }
}

std::string rgb_words(const Rgb& colour) { return fmt::format("{} {} {}", colour.red, colour.green, colour.blue); }

// --- Distance scale ---------------------------------------------------------------------------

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

std::string xml_escaped(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0 at all.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') {
          escaped += ' ';
        } else {
          escaped += c;
        }
    }
  }
  return escaped;
}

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
