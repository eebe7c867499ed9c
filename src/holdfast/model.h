// A 2D object (closed polygon) or a 3D object (closed triangle mesh, or an open surface such as
// a scan) and its elements.
//
// Elements are segments (2D: vertex i to vertex i+1, the last joining the first) or triangles
// (3D), numbered from 0 in file order. Each element offers one candidate contact: its centre
// (segment midpoint, triangle centroid) with the element's inward unit normal. Either
// orientation of a closed input is accepted; the normals always point into the object. An open
// surface has no inside to tell: its normals follow the winding (counter-clockwise seen from
// outside, as OBJ and PLY files are written), turned by with_normals_flipped().
#pragma once

#include "holdfast/name_table.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// Which elements count as neighbours in 3D (in 2D, always the previous and the next segment).
enum class Neighborhood { standard, extended };  // share an edge / share at least one vertex

const NameTable<Neighborhood>& neighborhood_names();
std::string to_string(Neighborhood neighborhood);
Neighborhood neighborhood_from_string(const std::string& name);  // throws std::invalid_argument

// Compressed adjacency lists: the neighbours of element e are
// neighbors[offsets[e]] .. neighbors[offsets[e + 1] - 1], in ascending order.
struct Adjacency {
  std::vector<int> offsets;
  std::vector<int> neighbors;
  int degree(int e) const { return offsets[e + 1] - offsets[e]; }
};

// The file's own face groups (OBJ `g` and `usemtl` names, PLY integer face properties as
// NAME=VALUE): each element's names, as one of a few distinct sets.
struct FaceGroups {
  std::vector<std::string> names;      // each name once, in the order first met
  std::vector<std::vector<int>> sets;  // distinct sets of name ids
  std::vector<int> of_element;         // per element: its set, or -1 (none); empty: the file has no groups

  int find(const std::string& name) const;                 // its id, or -1
  bool element_has(int element, int name) const;           // element carries the name id
  std::string listed() const;                              // "a, b and c", for messages
};

class Model {
 public:
  // A closed polygon; vertices in either orientation. `source` names the file in messages.
  // `vertex_lines[i]` is the file line of vertex i (empty when there is no file).
  static Model polygon(std::vector<Eigen::Vector2d> vertices, std::string source = {},
                       std::vector<long> vertex_lines = {});
  // A consistently oriented triangle mesh, inward or outward when closed; an open surface
  // (edges of one triangle allowed, none of more than two) is kept as such (closed() false), in
  // any number of patches. `triangle_lines[t]` is the file line of the face triangle t came from
  // (empty if unknown); `groups.of_element`, when given, has one entry per triangle.
  static Model mesh(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles,
                    std::string source = {}, std::vector<long> triangle_lines = {}, FaceGroups groups = {});

  int dimension() const { return dimension_; }
  const std::string& source() const { return source_; }
  // Names the model `source` in messages from now on (a server names a file by what it serves
  // it as, never by where it keeps it).
  void rename(std::string source) { source_ = std::move(source); }

  // Vertices (z = 0 in 2D) and, in 3D, the triangles as given (their winding is not changed).
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  int vertex_count() const { return static_cast<int>(vertices_.size()); }
  int element_count() const { return static_cast<int>(centres_.size()); }

  // Element e's two (2D) or three (3D) vertex ids, in file order.
  std::array<int, 3> element_vertices(int e) const;
  const Eigen::Vector3d& centre(int e) const { return centres_[e]; }
  const Eigen::Vector3d& inward_normal(int e) const { return normals_[e]; }
  double element_size(int e) const { return sizes_[e]; }  // length (2D) or area (3D)

  // True when the input was clockwise (2D) or inward-facing (3D); normals account for it. For
  // an open surface: its normals were flipped.
  bool reversed() const { return reversed_; }
  // False for an open surface; boundary_edges() counts its edges of one triangle.
  bool closed() const { return boundary_edges_ == 0; }
  long boundary_edges() const { return boundary_edges_; }
  // Area (2D) or volume (3D) of the object, always positive; 0 for an open surface.
  double content() const { return content_; }
  // Area centroid (2D), volume centroid (closed 3D) or area centroid of an open surface.
  const Eigen::Vector3d& centroid() const { return centroid_; }
  // The file's face groups (empty for a polygon or a file without any).
  const FaceGroups& groups() const { return groups_; }
  // This open surface with every normal turned (throws std::invalid_argument for a closed model).
  Model with_normals_flipped() const;
  // Largest distance from `origin` to a vertex.
  double radius_about(const Eigen::Vector3d& origin) const;

  const Adjacency& adjacency(Neighborhood neighborhood) const {
    return neighborhood == Neighborhood::standard ? standard_adjacency_ : extended_adjacency_;
  }

 private:
  Model() = default;
  void build_polygon(const std::vector<long>& vertex_lines);
  void build_mesh(const std::vector<long>& triangle_lines);

  int dimension_ = 0;
  std::string source_;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Eigen::Vector3d> centres_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<double> sizes_;
  bool reversed_ = false;
  long boundary_edges_ = 0;
  double content_ = 0.0;
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
  Adjacency standard_adjacency_;
  Adjacency extended_adjacency_;
  FaceGroups groups_;
};

// One level of refinement halves every segment (2D) or splits every triangle into four at its
// edge midpoints (3D). Element e becomes elements 2e, 2e+1 (2D) or 4e .. 4e+3 (3D), so that the
// children of an element follow its order; new vertices come after the old ones. Children keep
// their element's groups and an open surface's normals.
Model refine(const Model& model, int times);

}  // namespace holdfast
