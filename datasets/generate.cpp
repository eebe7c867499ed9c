// Writes the reference objects of datasets/ (see datasets/README.md): the paper's five examples
// at their original and refined sizes, and small models for tests.
#include <holdfast/model.h>
#include <holdfast/model_io.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

using holdfast::Model;

namespace {

Model polygon(std::vector<Eigen::Vector2d> vertices, const std::string& name) {
  return Model::polygon(std::move(vertices), name);
}

// 3 x 1, centred at the origin, 8 segments of length 1 (counter-clockwise).
Model rectangle() {
  return polygon({{-1.5, -0.5}, {-0.5, -0.5}, {0.5, -0.5}, {1.5, -0.5},
                  {1.5, 0.5}, {0.5, 0.5}, {-0.5, 0.5}, {-1.5, 0.5}}, "rectangle-3x1");
}

// Semi-axes 1 and 0.5, 400 vertices at equal steps of the parametric angle: segments are longer
// at the ends of the minor axis than at the ends of the major one.
Model ellipse() {
  std::vector<Eigen::Vector2d> vertices;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    vertices.emplace_back(std::cos(t), 0.5 * std::sin(t));
  }
  return polygon(vertices, "ellipse-2x1");
}

// Alternate corners of the cube [-1, 1]^3: edges 2 sqrt(2), exact coordinates.
Model tetrahedron() {
  return Model::mesh({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                     {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}, "tetrahedron");
}

// The regular dodecahedron with vertices (+-1, +-1, +-1), (0, +-1/phi, +-phi) and cyclic
// permutations; each pentagon is split into 5 triangles around its centre (60 triangles).
Model dodecahedron() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0, inv = 1.0 / phi;
  std::vector<Eigen::Vector3d> vertices;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) vertices.emplace_back(sx, sy, sz);
  for (int a : {-1, 1})
    for (int b : {-1, 1}) {
      vertices.emplace_back(0, a * inv, b * phi);
      vertices.emplace_back(a * inv, b * phi, 0);
      vertices.emplace_back(a * phi, 0, b * inv);
    }
  // Face normals point at the vertices of the dual icosahedron: (0, +-phi, +-1) and cyclic.
  std::vector<Eigen::Vector3d> normals;
  for (int a : {-1, 1})
    for (int b : {-1, 1}) {
      normals.emplace_back(0, a * phi, b);
      normals.emplace_back(a * phi, b, 0);
      normals.emplace_back(b, 0, a * phi);
    }
  std::vector<std::array<int, 3>> triangles;
  const int corner_count = static_cast<int>(vertices.size());
  for (const auto& normal : normals) {
    const Eigen::Vector3d n = normal.normalized();
    std::vector<int> face;
    double top = -1e300;
    for (int v = 0; v < corner_count; ++v) top = std::max(top, vertices[v].dot(n));
    for (int v = 0; v < corner_count; ++v) {
      if (vertices[v].dot(n) > top - 1e-9) face.push_back(v);
    }
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : face) centre += vertices[v];
    centre /= static_cast<double>(face.size());
    // Counter-clockwise seen from outside, so that the mesh faces outward.
    const Eigen::Vector3d u = (vertices[face[0]] - centre).normalized(), w = n.cross(u);
    std::sort(face.begin(), face.end(), [&](int a, int b) {
      const Eigen::Vector3d pa = vertices[a] - centre, pb = vertices[b] - centre;
      return std::atan2(pa.dot(w), pa.dot(u)) < std::atan2(pb.dot(w), pb.dot(u));
    });
    const int c = static_cast<int>(vertices.size());
    vertices.push_back(centre);
    for (std::size_t k = 0; k < face.size(); ++k) triangles.push_back({c, face[k], face[(k + 1) % face.size()]});
  }
  return Model::mesh(vertices, triangles, "dodecahedron");
}

// A chess pawn as a closed surface of revolution about the z axis: a profile of 13 rings
// between a pole on the base and a pole on top of the head, 12 sectors: 2 * 12 * 13 = 312
// triangles.
Model pawn() {
  std::vector<std::pair<double, double>> rings = {  // (radius, height)
      {1.00, 0.00}, {1.00, 0.16}, {0.78, 0.30}, {0.58, 0.50}, {0.44, 0.85}, {0.38, 1.15},
      {0.60, 1.24}, {0.60, 1.32}, {0.30, 1.42}};
  const double head_z = 1.78, head_r = 0.40;
  for (double degrees : {45.0, 80.0, 115.0, 150.0}) {
    const double a = degrees * M_PI / 180.0;
    rings.emplace_back(head_r * std::sin(a), head_z - head_r * std::cos(a));
  }
  const double top = head_z + head_r;
  const int sectors = 12, ring_count = static_cast<int>(rings.size());
  std::vector<Eigen::Vector3d> vertices = {{0, 0, 0}};
  for (const auto& [r, z] : rings) {
    for (int j = 0; j < sectors; ++j) {
      const double a = 2.0 * M_PI * j / sectors;
      vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  vertices.emplace_back(0, 0, top);
  auto at = [&](int ring, int j) { return 1 + ring * sectors + (j % sectors); };
  const int apex = static_cast<int>(vertices.size()) - 1;
  std::vector<std::array<int, 3>> triangles;
  for (int j = 0; j < sectors; ++j) triangles.push_back({0, at(0, j + 1), at(0, j)});
  for (int k = 0; k + 1 < ring_count; ++k) {
    for (int j = 0; j < sectors; ++j) {
      triangles.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1)});
      triangles.push_back({at(k, j), at(k + 1, j + 1), at(k + 1, j)});
    }
  }
  for (int j = 0; j < sectors; ++j) triangles.push_back({at(ring_count - 1, j), at(ring_count - 1, j + 1), apex});
  return Model::mesh(vertices, triangles, "pawn");
}

Model cube() {
  return Model::mesh({{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                      {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                     {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                      {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}},
                     "cube");
}

Model octahedron() {
  return Model::mesh({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                     {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}},
                     "octahedron");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: holdfast-datasets OUTPUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    const struct {
      std::string file;
      Model model;
      int refine;
    } outputs[] = {
        {"rectangle-3x1.xy", rectangle(), 0},
        {"rectangle-3x1-256.xy", rectangle(), 5},
        {"ellipse-2x1-400.xy", ellipse(), 0},
        {"tetrahedron.off", tetrahedron(), 0},
        {"tetrahedron-256.off", tetrahedron(), 3},
        {"dodecahedron-60.off", dodecahedron(), 0},
        {"dodecahedron-960.off", dodecahedron(), 2},
        {"pawn-312.off", pawn(), 0},
        {"pawn-1248.off", pawn(), 1},
        {"square.xy", polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, "square"), 0},
        {"triangle.xy", polygon({{0, 0}, {2, 0}, {0, 1}}, "triangle"), 0},
        {"lshape.xy", polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, "lshape"), 0},
        {"cube.off", cube(), 0},
        {"octahedron.off", octahedron(), 0},
    };
    for (const auto& output : outputs) {
      const Model model = holdfast::refine(output.model, output.refine);
      holdfast::save_model(model, dir + "/" + output.file);
      std::printf("%-22s %5d elements\n", output.file.c_str(), model.element_count());
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "holdfast-datasets: %s\n", error.what());
    return 1;
  }
  return 0;
}
