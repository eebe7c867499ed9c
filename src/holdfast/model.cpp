#include "holdfast/model.h"

#include "holdfast/bounding_box.h"
#include "holdfast/enum_names.h"
#include "holdfast/errors.h"
#include "holdfast/mesh_topology.h"
#include "holdfast/polygon_geometry.h"
#include "holdfast/text_parsing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace holdfast {
namespace {

using polygon_geometry::Contact2;
using polygon_geometry::distance_to_segment;
using polygon_geometry::Point2;

// Relative size below which a segment, triangle, area or volume counts as degenerate.
constexpr double kDegenerate = 1e-12;

long line_of(const std::vector<long>& lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; }

// Products of coordinates (areas, volumes, torques) must neither overflow nor underflow.
double workable_size(const std::vector<Eigen::Vector3d>& points, const std::string& source) {
  const double diagonal = bounding_box(points).diagonal().stableNorm();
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

// Triangles sharing an edge, from the pairs of triangles on each edge: sorted, without repeats.
Adjacency edge_adjacency(int triangle_count, const std::vector<std::array<int, 2>>& pairs) {
  std::vector<int> degree(triangle_count + 1, 0);
  for (const auto& [a, b] : pairs) {
    ++degree[a + 1];
    ++degree[b + 1];
  }
  for (int t = 0; t < triangle_count; ++t) degree[t + 1] += degree[t];
  std::vector<int> slots(degree[triangle_count]);
  std::vector<int> fill(degree.begin(), degree.end() - 1);
  for (const auto& [a, b] : pairs) {
    slots[fill[a]++] = b;
    slots[fill[b]++] = a;
  }
  Adjacency adjacency;
  adjacency.offsets.reserve(triangle_count + 1);
  adjacency.offsets.push_back(0);
  for (int t = 0; t < triangle_count; ++t) {
    auto first = slots.begin() + degree[t], last = slots.begin() + degree[t + 1];
    std::sort(first, last);
    adjacency.neighbors.insert(adjacency.neighbors.end(), first, std::unique(first, last));
    adjacency.offsets.push_back(static_cast<int>(adjacency.neighbors.size()));
  }
  return adjacency;
}

// Triangles sharing at least one vertex: sorted, without repeats, each triangle itself left out.
Adjacency vertex_adjacency(int vertex_count, const std::vector<std::array<int, 3>>& triangles) {
  // Triangles of each vertex, in ascending order (a counting sort over the vertex ids).
  std::vector<int> start(vertex_count + 1, 0);
  for (const auto& tri : triangles) {
    for (int v : tri) ++start[v + 1];
  }
  for (int v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<int> faces(start[vertex_count]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    for (int v : triangles[t]) faces[fill[v]++] = t;
  }
  Adjacency adjacency;
  adjacency.offsets.reserve(triangles.size() + 1);
  adjacency.offsets.push_back(0);
  std::vector<int> around;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    around.clear();
    for (int v : triangles[t]) around.insert(around.end(), faces.begin() + start[v], faces.begin() + start[v + 1]);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for (int other : around) {
      if (other != t) adjacency.neighbors.push_back(other);
    }
    adjacency.offsets.push_back(static_cast<int>(adjacency.neighbors.size()));
  }
  return adjacency;
}

// Every triangle names three distinct vertices of the `vertex_count`.
void check_vertex_indices(const std::vector<std::array<int, 3>>& triangles, int vertex_count,
                          const std::string& source, const std::vector<long>& triangle_lines) {
  const int nt = static_cast<int>(triangles.size()), nv = vertex_count;
  for (int t = 0; t < nt; ++t) {
    const auto& tri = triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= nv) {
        throw InputError(source, line_of(triangle_lines, t),
                         "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(tri[k]) +
                             ", but there are " + std::to_string(nv) + " vertices");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw InputError(source, line_of(triangle_lines, t),
                       "triangle " + std::to_string(t) + " repeats a vertex");
    }
  }
}

// Consistently oriented: every undirected edge used by two triangles, once in each direction, or
// (an open surface's boundary) by one; `boundary_edges` receives how many are used by one. Returns
// the pairs of triangles that share an edge (the standard adjacency).
std::vector<std::array<int, 2>> shared_edges(const std::vector<std::array<int, 3>>& triangles,
                                             const std::string& source, long& boundary_edges) {
  const std::vector<EdgeUse> uses = sorted_edge_uses(triangles);
  long nonmanifold_edges = 0, misoriented_edges = 0;
  boundary_edges = 0;
  std::vector<std::array<int, 2>> edge_pairs;
  edge_pairs.reserve(uses.size() / 2);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i == 1) {
      ++boundary_edges;
    } else if (j - i > 2) {
      ++nonmanifold_edges;
    } else if (uses[i].forward == uses[i + 1].forward) {
      ++misoriented_edges;
    } else {
      edge_pairs.push_back({uses[i].triangle, uses[i + 1].triangle});
    }
    i = j;
  }
  if (nonmanifold_edges > 0) {
    throw InputError(source, 0,
                     "the mesh is not closed: " + std::to_string(boundary_edges + nonmanifold_edges) +
                         " boundary or non-manifold edges (every edge must be shared by exactly two triangles)");
  }
  if (misoriented_edges > 0) {
    throw InputError(source, 0,
                     "the mesh is not consistently oriented: " + std::to_string(misoriented_edges) +
                         " edges are traversed in the same direction by both of their triangles");
  }
  return edge_pairs;
}

// One object: every triangle reachable from every other across shared edges. Two solids in one
// file (or a solid with a separate inner shell) would be held as one rigid body by the search.
void check_one_part(int nt, const std::vector<std::array<int, 2>>& edge_pairs, const std::string& source) {
  std::vector<int> parent(nt);
  for (int t = 0; t < nt; ++t) parent[t] = t;
  auto root = [&parent](int t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  int parts = nt;
  for (const auto& [a, b] : edge_pairs) {
    const int ra = root(a), rb = root(b);
    if (ra != rb) {
      parent[std::max(ra, rb)] = std::min(ra, rb);
      --parts;
    }
  }
  if (parts > 1) {
    throw InputError(source, 0,
                     "the mesh has " + std::to_string(parts) +
                         " connected parts (closed surfaces that share no edge); holdfast takes one object per file");
  }
}

}  // namespace

int FaceGroups::find(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

bool FaceGroups::element_has(int element, int name) const {
  if (element < 0 || element >= static_cast<int>(of_element.size()) || of_element[element] < 0) return false;
  const auto& set = sets[of_element[element]];
  return std::find(set.begin(), set.end(), name) != set.end();
}

std::string FaceGroups::listed() const {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return text;
}

HOLDFAST_DEFINE_ENUM_NAMES(Neighborhood, neighborhood, "neighborhood",
                           {{Neighborhood::standard, "standard"}, {Neighborhood::extended, "extended"}})
HOLDFAST_DEFINE_ENUM_PARSER(Neighborhood, neighborhood)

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
                  std::string source, std::vector<long> triangle_lines, FaceGroups groups) {
  Model model;
  model.dimension_ = 3;
  model.source_ = std::move(source);
  model.vertices_ = std::move(vertices);
  model.triangles_ = std::move(triangles);
  if (!groups.of_element.empty() && groups.of_element.size() != model.triangles_.size()) {
    throw std::invalid_argument("face groups: " + std::to_string(groups.of_element.size()) + " entries for " +
                                std::to_string(model.triangles_.size()) + " triangles");
  }
  model.groups_ = std::move(groups);
  model.build_mesh(triangle_lines);
  return model;
}

Model Model::with_normals_flipped() const {
  if (closed()) throw std::invalid_argument("a closed model's normals point inside it: they are not flipped");
  Model flipped = *this;
  for (auto& normal : flipped.normals_) normal = -normal;
  flipped.reversed_ = !reversed_;
  return flipped;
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

  // A side that folds back onto the previous one (the outline turns by 180 degrees and retraces
  // part of it), or two sides that cross or touch elsewhere: the outline is not one simple loop.
  const double tolerance = kDegenerate * scale;
  for (int i = 0; i < n && n > 3; ++i) {
    const Point2 a{vertices_[i].x(), vertices_[i].y()}, b{vertices_[(i + 1) % n].x(), vertices_[(i + 1) % n].y()},
        c{vertices_[(i + 2) % n].x(), vertices_[(i + 2) % n].y()};
    if (distance_to_segment(c, a, b) <= tolerance || distance_to_segment(a, b, c) <= tolerance) {
      const int next = (i + 1) % n;
      throw InputError(source_, line_of(vertex_lines, next),
                       "the polygon folds back on itself: segments " + std::to_string(std::min(i, next)) + " and " +
                           std::to_string(std::max(i, next)) + " overlap at vertex " + std::to_string(next));
    }
  }
  const auto [first, second, kind] = polygon_geometry::self_intersection(vertices_, tolerance);
  if (kind != Contact2::none) {
    throw InputError(source_, line_of(vertex_lines, second),
                     "the polygon intersects itself: segments " + std::to_string(first) + " and " +
                         std::to_string(second) + (kind == Contact2::cross ? " cross" : " touch") +
                         " (segment i joins vertex i to vertex i + 1)");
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
  if (nt == 0) throw InputError(source_, 0, "the mesh has no triangles");
  for (const auto& v : vertices_) {
    if (!v.allFinite()) throw InputError(source_, 0, "vertex coordinates must be finite numbers");
  }
  check_vertex_indices(triangles_, nv, source_, triangle_lines);
  const std::vector<std::array<int, 2>> edge_pairs = shared_edges(triangles_, source_, boundary_edges_);
  // An open surface (a scan, a surface of patches like the teapot's) has no solid to split: its
  // patches are taken as one rigid body, as the option that admits it says.
  if (closed()) check_one_part(nt, edge_pairs, source_);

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
  if (closed()) {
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
  } else {
    // No volume: the area centroid, and the winding's side as the outside.
    double area = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int t = 0; t < nt; ++t) {
      area += sizes_[t];
      moment += sizes_[t] * (centres_[t] - ref);
    }
    reversed_ = false;
    content_ = 0.0;
    centroid_ = ref + moment / area;
  }
  for (int t = 0; t < nt; ++t) {
    // The winding's normal points outward unless the mesh is reversed.
    const Eigen::Vector3d unit = area_vectors[t] / area_vectors[t].norm();
    normals_[t] = reversed_ ? unit : -unit;
  }

  standard_adjacency_ = edge_adjacency(nt, edge_pairs);
  extended_adjacency_ = vertex_adjacency(nv, triangles_);
}

Model refine(const Model& model, int times) {
  if (times < 0) throw std::invalid_argument("refinement level must be >= 0, got " + std::to_string(times));
  if (times == 0) return model;
  if (times > 12) throw std::invalid_argument("refinement level " + std::to_string(times) + " is too large (at most 12)");

  // Every level works on the bare geometry; the model (and its checks) is built once at the end.
  if (model.dimension() == 2) {
    std::vector<Eigen::Vector2d> vertices;
    for (const auto& v : model.vertices()) vertices.push_back(v.head<2>());
    for (int level = 0; level < times; ++level) {
      const std::size_t n = vertices.size();
      std::vector<Eigen::Vector2d> finer;
      finer.reserve(2 * n);
      for (std::size_t i = 0; i < n; ++i) {
        finer.push_back(vertices[i]);
        finer.push_back(0.5 * (vertices[i] + vertices[(i + 1) % n]));  // segment i becomes 2i, 2i + 1
      }
      vertices = std::move(finer);
    }
    return Model::polygon(std::move(vertices), model.source());
  }

  std::vector<Eigen::Vector3d> vertices = model.vertices();
  std::vector<std::array<int, 3>> triangles = model.triangles();
  for (int level = 0; level < times; ++level) {
    // New vertices are numbered in the order their edges are first met: triangle by triangle,
    // edges ab, bc, ca.
    std::unordered_map<std::uint64_t, int> midpoint_of_edge;
    midpoint_of_edge.reserve(2 * triangles.size());
    auto midpoint = [&](int a, int b) {
      const auto [it, inserted] =
          midpoint_of_edge.emplace(edge_key(std::min(a, b), std::max(a, b)), static_cast<int>(vertices.size()));
      if (inserted) vertices.push_back(0.5 * (vertices[a] + vertices[b]));
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(4 * triangles.size());
    for (const auto& [a, b, c] : triangles) {  // triangle t becomes 4t .. 4t + 3
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({ab, b, bc});
      finer.push_back({ca, bc, c});
      finer.push_back({ab, bc, ca});
    }
    triangles = std::move(finer);
  }
  FaceGroups groups = model.groups();
  if (!groups.of_element.empty()) {
    std::vector<int> finer;
    finer.reserve(groups.of_element.size() << (2 * times));
    for (int set : groups.of_element) finer.insert(finer.end(), std::size_t{1} << (2 * times), set);
    groups.of_element = std::move(finer);
  }
  const Model refined = Model::mesh(std::move(vertices), std::move(triangles), model.source(), {}, std::move(groups));
  return model.reversed() && !model.closed() ? refined.with_normals_flipped() : refined;
}

}  // namespace holdfast
