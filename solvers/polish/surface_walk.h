// Moving a contact over the surface of a model: the parametrisation that polish optimises.
//
// A contact is a place on the surface: its host element and its barycentric weights there. A
// move is a displacement vector in the tangent plane of the element it starts from, and is
// walked as a straight line over the surface: in 2D along the contour by arc length (crossing
// from segment to segment at the vertices), in 3D across the triangles, the remaining
// displacement unfolded about each edge it crosses into the neighbour (a "straightest" path in
// the manner of Polthier and Schmies' straightest geodesics). So the place reached is a pure
// function of the start and the displacement (not of the optimiser's history, as re-anchored
// barycentric coordinates would be), continuous in the displacement except for paths through a
// vertex of a curved mesh, which the paths on either side of it leave at different angles; the
// contact's normal is that of the element it ends on.
#pragma once

#include <holdfast/contact.h>
#include <holdfast/model.h>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace holdfast {

struct SurfacePlace {
  int element = -1;
  // Weights of the element's vertices (Model::element_vertices order), each >= 0, summing to 1;
  // 2D segments use the first two.
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();
};

class SurfaceWalker {
 public:
  // A 3D walk crosses at most this many edges: a path that keeps hitting a vertex exactly could
  // otherwise circle it; the walk then stops where it is.
  static constexpr int kMaxCrossings = 100000;

  // `allowed`, when not empty, holds one flag per element: a walk never enters an element whose
  // flag is false, but stops where it would cross into it (the candidates of a problem).
  explicit SurfaceWalker(const Model& model, std::vector<bool> allowed = {});

  int dimension() const { return model_.dimension(); }
  // Parameters of a move: 1 in 2D (the arc length), 2 in 3D (a tangent vector).
  int parameters_per_contact() const { return model_.dimension() - 1; }

  // The place of `point` on element `element`: projected onto the element's line (2D) or plane
  // (3D), its weights clamped to >= 0 and rescaled to sum to 1 (exact for a point on the element).
  SurfacePlace place(int element, const Eigen::Vector3d& point) const;
  Eigen::Vector3d point(const SurfacePlace& place) const;
  // The place's point, the inward normal of its element, and the element.
  Contact contact(const SurfacePlace& place) const;

  // Unit tangent directions of element `element` that parameters_per_contact() parameters scale:
  // 2D the segment's direction (from its first vertex to its second); 3D its first edge e1 and
  // n x e1.
  std::array<Eigen::Vector3d, 2> tangents(int element) const;
  // A length that makes moves comparable between elements: the segment's length (2D), the mean
  // edge length of the triangle (3D).
  double element_scale(int element) const;

  // Where a straight walk of `displacement` (a vector in the tangent plane of from.element; any
  // normal component is ignored) from `from` ends. Its length is the distance walked over the
  // surface.
  SurfacePlace walk(const SurfacePlace& from, const Eigen::Vector3d& displacement) const;

  bool allowed(int element) const { return allowed_.empty() || allowed_[element]; }
  // The triangle across the edge opposite local vertex `corner` (0, 1, 2) of triangle `triangle`.
  int neighbour_across(int triangle, int corner) const { return across_[3 * triangle + corner]; }

 private:
  SurfacePlace walk_contour(const SurfacePlace& from, double distance) const;
  SurfacePlace walk_mesh(const SurfacePlace& from, const Eigen::Vector3d& displacement) const;
  Eigen::Vector3d vertex(int element, int corner) const {
    return model_.vertices()[model_.element_vertices(element)[corner]];
  }

  const Model& model_;
  std::vector<bool> allowed_;
  double perimeter_ = 0.0;   // 2D
  std::vector<int> across_;  // 3D: 3 per triangle, see neighbour_across
};

}  // namespace holdfast
