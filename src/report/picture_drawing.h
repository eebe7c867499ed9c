// What the result pictures and the distance maps share: the SVG page (its width, ink, the
// model's frame, a document and its heading) and the PLY mesh with per-face colours.
// Internal to holdfast::report.
#pragma once

#include "report/pictures.h"

#include <holdfast/bounding_box.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace holdfast::report::drawing {

// Throws std::invalid_argument unless `model` is of `dimension`; `what` names the picture.
void require_dimension(const Model& model, int dimension, const std::string& what);
std::string hex(const Rgb& colour);  // "#d1495b"

// --- SVG --------------------------------------------------------------------------------------

inline constexpr double kWidth = 600.0;         // what a README shows without scaling
inline constexpr double kSideMargin = 16.0;
inline constexpr double kModelPad = 46.0;       // room around the contour for the pins and their numbers
inline constexpr double kMaxModelHeight = 460.0;
inline constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
inline constexpr const char* kInk = "#2d3748";  // text, contour and pins

std::string px(double value);  // a pixel coordinate, 2 decimals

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

std::string points_attribute(const std::vector<Eigen::Vector2d>& points);
std::string contour_points(const Model& model, const Frame& frame);

// The document is built as a string first: its height depends on what is drawn.
struct SvgDocument {
  std::string body;
  double height = 0.0;

  void text(double x, double y, double size, const std::string& content, const std::string& extra = "");
  void write(std::ostream& out, const std::string& title) const;
};

// Title and subtitle; returns the top of what follows.
double svg_heading(SvgDocument& svg, const std::string& title, const std::string& subtitle);

// --- PLY --------------------------------------------------------------------------------------

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::vector<Rgb> colours;  // one per face
};

// The model's triangles, face e = element e, wound to face outward (viewers light the front).
Mesh model_mesh(const Model& model, const std::vector<Rgb>& colours);
void write_ply(std::ostream& out, const Mesh& mesh, const std::vector<std::string>& comments);
std::string rgb_words(const Rgb& colour);  // "209 73 91"

}  // namespace holdfast::report::drawing
