#include "holdfast/model.h"

#include "holdfast/errors.h"
#include "holdfast/text_parsing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace holdfast {
namespace {

// Relative size below which a segment, triangle, area or volume counts as degenerate.
constexpr double kDegenerate = 1e-12;

long line_of(const std::vector<long>& lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; }

double bounding_box_diagonal(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).stableNorm();
}

// Products of coordinates (areas, volumes, torques) must neither overflow nor underflow.
double workable_size(const std::vector<Eigen::Vector3d>& points, const std::string& source) {
  const double diagonal = bounding_box_diagonal(points);
  if (!(diagonal >= 1e-100 && diagonal <= 1e100)) {
    throw InputError(source, 0, "the model's size (bounding-box diagonal " + format_number(diagonal) +
                                    ") is outside 1e-100 to 1e100; rescale its coordinates");
  }
  return diagonal;
}

Adjacency make_adjacency(std::vector<std::vector<int>> lists) {
  Adjacency adjacency;
  adjacency.offsets.reserve(lists.size() + 1);
  adjacency.offsets.push_back(0);
  for (auto& list : lists) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    adjacency.neighbors.insert(adjacency.neighbors.end(), list.begin(), list.end());
    adjacency.offsets.push_back(static_cast<int>(adjacency.neighbors.size()));
  }
  return adjacency;
}

std::uint64_t edge_key(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

}  // namespace

std::string to_string(Neighborhood neighborhood) {
  return neighborhood == Neighborhood::standard ? "standard" : "extended";
}

Neighborhood neighborhood_from_string(const std::string& name) {
  if (name == "standard") return Neighborhood::standard;
  if (name == "extended") return Neighborhood::extended;
  throw std::invalid_argument("unknown neighborhood '" + name + "' (expected standard or extended)");
}

Model Model::polygon(std::vector<Eigen::Vector2d> vertices, std::string source,
                     std::vector<long> vertex_lines) {
  Model model;
  model.dimension_ = 2;
  model.source_ = std::move(source);
  model.vertices_.reserve(vertices.size());
  for (const auto& v : vertices) model.vertices_.emplace_back(v.x(), v.y(), 0.0);
  model.build_polygon(vertex_lines);
  return model;
}

Model Model::mesh(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles,
                  std::string source, std::vector<long> triangle_lines) {
  Model model;
  model.dimension_ = 3;
  model.source_ = std::move(source);
  model.vertices_ = std::move(vertices);
  model.triangles_ = std::move(triangles);
  model.build_mesh(triangle_lines);
  return model;
}

std::array<int, 3> Model::element_vertices(int e) const {
  if (dimension_ == 3) return triangles_[e];
  return {e, (e + 1) % vertex_count(), -1};
}

double Model::radius_about(const Eigen::Vector3d& origin) const {
  double radius = 0.0;
  for (const auto& v : vertices_) radius = std::max(radius, (v - origin).norm());
  return radius;
}

void Model::build_polygon(const std::vector<long>& vertex_lines) {
  const int n = vertex_count();
  if (n < 3) {
    throw InputError(source_, 0,
                     "a polygon needs at least 3 vertices, found " + std::to_string(n));
  }
  for (const auto& v : vertices_) {
    if (!v.allFinite()) throw InputError(source_, 0, "vertex coordinates must be finite numbers");
  }
  const double scale = workable_size(vertices_, source_);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if ((vertices_[j] - vertices_[i]).norm() <= kDegenerate * scale) {
      if (j == 0) {
        throw InputError(source_, line_of(vertex_lines, n - 1),
                         "the last vertex repeats the first; leave it out, the polygon closes by itself");
      }
      throw InputError(source_, line_of(vertex_lines, j),
                       "vertex repeats the previous one (zero-length segment " + std::to_string(i) + ")");
    }
  }

  // Shoelace sums about the first vertex, so that moving the model does not cost precision.
  const Eigen::Vector3d ref = vertices_[0];
  double twice_area = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a = vertices_[i] - ref, b = vertices_[(i + 1) % n] - ref;
    const double cross = a.x() * b.y() - a.y() * b.x();
    twice_area += cross;
    moment += cross * (a + b);
  }
  if (std::abs(twice_area) <= kDegenerate * scale * scale) {
    throw InputError(source_, 0, "the polygon has zero area");
  }
  reversed_ = twice_area < 0.0;
  content_ = std::abs(twice_area) / 2.0;
  centroid_ = ref + moment / (3.0 * twice_area);

  centres_.resize(n);
  normals_.resize(n);
  sizes_.resize(n);
  std::vector<std::vector<int>> neighbours(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = vertices_[i];
    const Eigen::Vector3d& b = vertices_[(i + 1) % n];
    const Eigen::Vector3d d = b - a;
    centres_[i] = 0.5 * (a + b);
    sizes_[i] = d.norm();
    // The left normal points inside a counter-clockwise polygon.
    const Eigen::Vector3d left(-d.y(), d.x(), 0.0);
    normals_[i] = (reversed_ ? -left : left) / sizes_[i];
    neighbours[i] = {(i + n - 1) % n, (i + 1) % n};
  }
  standard_adjacency_ = make_adjacency(std::move(neighbours));
  extended_adjacency_ = standard_adjacency_;
}

void Model::build_mesh(const std::vector<long>& triangle_lines) {
  const int nv = vertex_count();
  const int nt = static_cast<int>(triangles_.size());
  if (nt < 4) {
    throw InputError(source_, 0, "a closed mesh needs at least 4 triangles, found " + std::to_string(nt));
  }
  for (const auto& v : vertices_) {
    if (!v.allFinite()) throw InputError(source_, 0, "vertex coordinates must be finite numbers");
  }
  for (int t = 0; t < nt; ++t) {
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= nv) {
        throw InputError(source_, line_of(triangle_lines, t),
                         "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(tri[k]) +
                             ", but there are " + std::to_string(nv) + " vertices");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw InputError(source_, line_of(triangle_lines, t),
                       "triangle " + std::to_string(t) + " repeats a vertex");
    }
  }

  // Closed and consistently oriented: every edge used exactly once in each direction.
  std::unordered_map<std::uint64_t, int> directed_uses;
  directed_uses.reserve(3 * static_cast<std::size_t>(nt));
  for (const auto& tri : triangles_) {
    for (int k = 0; k < 3; ++k) ++directed_uses[edge_key(tri[k], tri[(k + 1) % 3])];
  }
  long open_edges = 0, misoriented_edges = 0;
  for (const auto& [key, uses] : directed_uses) {
    const int from = static_cast<int>(key >> 32), to = static_cast<int>(key & 0xffffffffu);
    const auto reverse = directed_uses.find(edge_key(to, from));
    const int reverse_uses = reverse == directed_uses.end() ? 0 : reverse->second;
    if (from > to && reverse_uses > 0) continue;  // counted from the other direction
    if (uses + reverse_uses != 2) {
      ++open_edges;
    } else if (uses != 1) {
      ++misoriented_edges;
    }
  }
  if (open_edges > 0) {
    throw InputError(source_, 0,
                     "the mesh is not closed: " + std::to_string(open_edges) +
                         " boundary or non-manifold edges (every edge must be shared by exactly two triangles)");
  }
  if (misoriented_edges > 0) {
    throw InputError(source_, 0,
                     "the mesh is not consistently oriented: " + std::to_string(misoriented_edges) +
                         " edges are traversed in the same direction by both of their triangles");
  }

  const double scale = workable_size(vertices_, source_);
  centres_.resize(nt);
  normals_.resize(nt);
  sizes_.resize(nt);
  std::vector<Eigen::Vector3d> area_vectors(nt);
  for (int t = 0; t < nt; ++t) {
    const auto& tri = triangles_[t];
    const Eigen::Vector3d& a = vertices_[tri[0]];
    const Eigen::Vector3d& b = vertices_[tri[1]];
    const Eigen::Vector3d& c = vertices_[tri[2]];
    area_vectors[t] = (b - a).cross(c - a);
    const double twice_area = area_vectors[t].norm();
    if (twice_area <= kDegenerate * scale * scale) {
      throw InputError(source_, line_of(triangle_lines, t),
                       "triangle " + std::to_string(t) + " has zero area");
    }
    centres_[t] = (a + b + c) / 3.0;
    sizes_[t] = twice_area / 2.0;
  }

  // Signed tetrahedra against a point near the model (the vertex mean), not the world origin,
  // so that moving the model does not cost precision.
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const auto& v : vertices_) ref += v;
  ref /= nv;
  double six_volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& tri : triangles_) {
    const Eigen::Vector3d a = vertices_[tri[0]] - ref, b = vertices_[tri[1]] - ref,
                          c = vertices_[tri[2]] - ref;
    const double det = a.dot(b.cross(c));
    six_volume += det;
    moment += det * (a + b + c);
  }
  if (std::abs(six_volume) <= kDegenerate * scale * scale * scale) {
    throw InputError(source_, 0, "the mesh encloses zero volume");
  }
  reversed_ = six_volume < 0.0;
  content_ = std::abs(six_volume) / 6.0;
  centroid_ = ref + moment / (4.0 * six_volume);
  for (int t = 0; t < nt; ++t) {
    // The winding's normal points outward unless the mesh is reversed.
    const Eigen::Vector3d unit = area_vectors[t] / area_vectors[t].norm();
    normals_[t] = reversed_ ? unit : -unit;
  }

  std::unordered_map<std::uint64_t, int> first_face_of_edge;
  first_face_of_edge.reserve(3 * static_cast<std::size_t>(nt));
  std::vector<std::vector<int>> by_edge(nt), by_vertex(nt), faces_of_vertex(nv);
  for (int t = 0; t < nt; ++t) {
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k) {
      faces_of_vertex[tri[k]].push_back(t);
      const int u = std::min(tri[k], tri[(k + 1) % 3]), w = std::max(tri[k], tri[(k + 1) % 3]);
      const auto [it, inserted] = first_face_of_edge.emplace(edge_key(u, w), t);
      if (!inserted) {
        by_edge[t].push_back(it->second);
        by_edge[it->second].push_back(t);
      }
    }
  }
  for (int t = 0; t < nt; ++t) {
    for (int v : triangles_[t]) {
      for (int other : faces_of_vertex[v]) {
        if (other != t) by_vertex[t].push_back(other);
      }
    }
  }
  standard_adjacency_ = make_adjacency(std::move(by_edge));
  extended_adjacency_ = make_adjacency(std::move(by_vertex));
}

Model refine(const Model& model, int times) {
  if (times < 0) throw std::invalid_argument("refinement level must be >= 0, got " + std::to_string(times));
  if (times == 0) return model;
  if (times > 12) throw std::invalid_argument("refinement level " + std::to_string(times) + " is too large (at most 12)");

  if (model.dimension() == 2) {
    std::vector<Eigen::Vector2d> vertices;
    const int n = model.vertex_count();
    vertices.reserve(2 * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      vertices.push_back(model.vertices()[i].head<2>());
      vertices.push_back(model.centre(i).head<2>());
    }
    return refine(Model::polygon(std::move(vertices), model.source()), times - 1);
  }

  std::vector<Eigen::Vector3d> vertices = model.vertices();
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(4 * model.triangles().size());
  std::unordered_map<std::uint64_t, int> midpoint_of_edge;
  auto midpoint = [&](int a, int b) {
    const auto [it, inserted] =
        midpoint_of_edge.emplace(edge_key(std::min(a, b), std::max(a, b)), static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(0.5 * (vertices[a] + vertices[b]));
    return it->second;
  };
  for (const auto& [a, b, c] : model.triangles()) {
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    triangles.push_back({a, ab, ca});
    triangles.push_back({ab, b, bc});
    triangles.push_back({ca, bc, c});
    triangles.push_back({ab, bc, ca});
  }
  return refine(Model::mesh(std::move(vertices), std::move(triangles), model.source()), times - 1);
}

}  // namespace holdfast
