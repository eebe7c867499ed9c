#include "report/picture_drawing.h"

#include <fmt/core.h>

#include <ostream>
#include <stdexcept>

namespace holdfast::report {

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

namespace drawing {
namespace {

std::string comment_text(const std::string& text) {
  std::string line = text;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::replace(line.begin(), line.end(), '\r', ' ');
  return line;
}

}  // namespace

void require_dimension(const Model& model, int dimension, const std::string& what) {
  if (model.dimension() != dimension) {
    throw std::invalid_argument(fmt::format("{} draws {}D models; {} is {}D", what, dimension, model.source(),
                                            model.dimension()));
  }
}

std::string hex(const Rgb& colour) {
  return fmt::format("#{:02x}{:02x}{:02x}", colour.red, colour.green, colour.blue);
}

std::string px(double value) { return fmt::format("{:.2f}", value + 0.0); }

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

void SvgDocument::text(double x, double y, double size, const std::string& content, const std::string& extra) {
  body += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"{}\"{}>{}</text>\n", px(x), px(y), size, kInk,
                      extra, xml_escaped(content));
}

void SvgDocument::write(std::ostream& out, const std::string& title) const {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"{2}\">\n",
      kWidth, px(height), kFont);
  out << "<title>" << xml_escaped(title) << "</title>\n";
  out << fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", kWidth, px(height));
  out << body << "</svg>\n";
}

double svg_heading(SvgDocument& svg, const std::string& title, const std::string& subtitle) {
  svg.text(kSideMargin, 26, 16, title, " font-weight=\"bold\"");
  if (subtitle.empty()) return 36;
  svg.text(kSideMargin, 46, 12, subtitle);
  return 54;
}

Mesh model_mesh(const Model& model, const std::vector<Rgb>& colours) {
  Mesh mesh{model.vertices(), model.triangles(), colours};
  if (model.reversed()) {
    for (auto& face : mesh.faces) std::swap(face[1], face[2]);
  }
  return mesh;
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

}  // namespace drawing
}  // namespace holdfast::report
