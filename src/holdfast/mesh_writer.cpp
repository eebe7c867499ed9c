// write_mesh: a model as a text mesh file, with round-trip precision.
#include "holdfast/errors.h"
#include "holdfast/mesh_io.h"
#include "holdfast/model.h"
#include "holdfast/text_parsing.h"

#include <Eigen/Geometry>

#include <ostream>

namespace holdfast {

void write_mesh(const Model& model, std::ostream& out, const std::string& format) {
  const auto& vertices = model.vertices();
  const auto& triangles = model.triangles();
  auto point = [](const Eigen::Vector3d& p) {
    return format_number(p.x()) + " " + format_number(p.y()) + " " + format_number(p.z());
  };
  if (format == "off") {
    out << "OFF\n# holdfast mesh\n" << vertices.size() << ' ' << triangles.size() << " 0\n";
    for (const auto& v : vertices) out << point(v) << '\n';
    for (const auto& t : triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  } else if (format == "obj") {
    out << "# holdfast mesh: " << vertices.size() << " vertices, " << triangles.size() << " triangles\n";
    for (const auto& v : vertices) out << "v " << point(v) << '\n';
    for (const auto& t : triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  } else if (format == "ply") {
    out << "ply\nformat ascii 1.0\ncomment holdfast mesh\nelement vertex " << vertices.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : vertices) out << point(v) << '\n';
    for (const auto& t : triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  } else if (format == "stl") {
    out << "solid holdfast\n";
    for (const auto& t : triangles) {
      const Eigen::Vector3d n =
          (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).normalized();
      out << "  facet normal " << point(n) << "\n    outer loop\n";
      for (int k = 0; k < 3; ++k) out << "      vertex " << point(vertices[t[k]]) << '\n';
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid holdfast\n";
  } else {
    throw InputError("cannot write meshes as '." + format + "' (use .off, .obj, .ply or .stl)");
  }
}

}  // namespace holdfast
