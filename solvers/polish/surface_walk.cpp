#include "polish/surface_walk.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace holdfast {
namespace {

// Weights clamped to >= 0 and rescaled to sum to 1: rounding must not leave a place off its element.
Eigen::Vector3d normalised_weights(Eigen::Vector3d weights) {
  weights = weights.cwiseMax(0.0);
  const double sum = weights.sum();
  if (!(sum > 0.0)) return Eigen::Vector3d(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
  return weights / sum;
}

// The rates of change of the barycentric weights of triangle (a, b, c) along the in-plane vector
// `v` (they sum to 0). Any component of `v` off the plane is ignored.
Eigen::Vector3d weight_rates(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                             const Eigen::Vector3d& v) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
  const double det = g11 * g22 - g12 * g12;  // > 0: the model refuses zero-area triangles
  const double r1 = v.dot(e1), r2 = v.dot(e2);
  const double wb = (g22 * r1 - g12 * r2) / det;
  const double wc = (g11 * r2 - g12 * r1) / det;
  return Eigen::Vector3d(-wb - wc, wb, wc);
}

// The unit vector in the plane of a triangle, perpendicular to its edge (u, v), pointing from the
// edge toward `inside` (the triangle's third vertex).
Eigen::Vector3d toward_inside(const Eigen::Vector3d& u, const Eigen::Vector3d& v, const Eigen::Vector3d& inside) {
  const Eigen::Vector3d axis = (v - u).normalized();
  const Eigen::Vector3d offset = inside - u;
  return (offset - offset.dot(axis) * axis).normalized();
}

}  // namespace

SurfaceWalker::SurfaceWalker(const Model& model, std::vector<bool> allowed)
    : model_(model), allowed_(std::move(allowed)) {
  if (!allowed_.empty() && static_cast<int>(allowed_.size()) != model.element_count()) {
    throw std::invalid_argument("the allowed elements must be one flag per element");
  }
  if (model.dimension() == 2) {
    for (int e = 0; e < model.element_count(); ++e) perimeter_ += model.element_size(e);
    return;
  }
  // The neighbour across each edge, from the triangles sharing an edge (standard adjacency).
  const Adjacency& adjacency = model.adjacency(Neighborhood::standard);
  across_.assign(3 * static_cast<std::size_t>(model.element_count()), -1);
  for (int t = 0; t < model.element_count(); ++t) {
    const auto corners = model.element_vertices(t);
    for (int corner = 0; corner < 3; ++corner) {
      const int u = corners[(corner + 1) % 3], v = corners[(corner + 2) % 3];
      for (int k = adjacency.offsets[t]; k < adjacency.offsets[t + 1]; ++k) {
        const int other = adjacency.neighbors[k];
        const auto theirs = model.element_vertices(other);
        const auto has = [&theirs](int id) { return std::find(theirs.begin(), theirs.end(), id) != theirs.end(); };
        if (has(u) && has(v)) across_[3 * t + corner] = other;
      }
      if (across_[3 * t + corner] < 0) {
        throw std::logic_error("triangle " + std::to_string(t) + " has no neighbour across an edge");
      }
    }
  }
}

SurfacePlace SurfaceWalker::place(int element, const Eigen::Vector3d& point) const {
  if (element < 0 || element >= model_.element_count()) {
    throw std::invalid_argument("element " + std::to_string(element) + " is out of range (the model has " +
                                std::to_string(model_.element_count()) + " elements)");
  }
  const Eigen::Vector3d a = vertex(element, 0), b = vertex(element, 1);
  SurfacePlace place;
  place.element = element;
  if (dimension() == 2) {
    const double t = std::clamp((point - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    place.weights = Eigen::Vector3d(1.0 - t, t, 0.0);
    return place;
  }
  const Eigen::Vector3d c = vertex(element, 2);
  // The weights of the point are those of a plus the rates along (point - a).
  place.weights = normalised_weights(Eigen::Vector3d(1.0, 0.0, 0.0) + weight_rates(a, b, c, point - a));
  return place;
}

Eigen::Vector3d SurfaceWalker::point(const SurfacePlace& place) const {
  Eigen::Vector3d p = place.weights[0] * vertex(place.element, 0) + place.weights[1] * vertex(place.element, 1);
  if (dimension() == 3) p += place.weights[2] * vertex(place.element, 2);
  return p;
}

Contact SurfaceWalker::contact(const SurfacePlace& place) const {
  return {point(place), model_.inward_normal(place.element), place.element};
}

std::array<Eigen::Vector3d, 2> SurfaceWalker::tangents(int element) const {
  const Eigen::Vector3d along = (vertex(element, 1) - vertex(element, 0)).normalized();
  if (dimension() == 2) return {along, Eigen::Vector3d::Zero()};
  return {along, model_.inward_normal(element).cross(along).normalized()};
}

double SurfaceWalker::element_scale(int element) const {
  if (dimension() == 2) return model_.element_size(element);
  const Eigen::Vector3d a = vertex(element, 0), b = vertex(element, 1), c = vertex(element, 2);
  return ((b - a).norm() + (c - b).norm() + (a - c).norm()) / 3.0;
}

SurfacePlace SurfaceWalker::walk(const SurfacePlace& from, const Eigen::Vector3d& displacement) const {
  if (dimension() == 2) return walk_contour(from, displacement.dot(tangents(from.element)[0]));
  return walk_mesh(from, displacement);
}

// Segment e runs from vertex e to vertex e + 1 (Model::element_vertices), so the next segment
// along the contour is e + 1 and the previous one e - 1, cyclically.
SurfacePlace SurfaceWalker::walk_contour(const SurfacePlace& from, double distance) const {
  const int n = model_.element_count();
  // Whole turns around the contour come back to the same place.
  if (std::abs(distance) > perimeter_) distance = std::fmod(distance, perimeter_);
  int e = from.element;
  double t = from.weights[1];  // 0 at the segment's first vertex, 1 at its second
  // Each pass but the last uses up a whole segment, so this ends within n + 1 passes.
  for (int pass = 0; pass <= n + 1; ++pass) {
    const double length = model_.element_size(e);
    if (distance >= 0.0) {
      const double room = (1.0 - t) * length;
      if (distance <= room) {
        t += distance / length;
        break;
      }
      if (!allowed((e + 1) % n)) {
        t = 1.0;
        break;
      }
      distance -= room;
      e = (e + 1) % n;
      t = 0.0;
    } else {
      const double room = t * length;
      if (-distance <= room) {
        t += distance / length;
        break;
      }
      if (!allowed((e + n - 1) % n)) {
        t = 0.0;
        break;
      }
      distance += room;
      e = (e + n - 1) % n;
      t = 1.0;
    }
  }
  t = std::clamp(t, 0.0, 1.0);
  SurfacePlace place;
  place.element = e;
  place.weights = Eigen::Vector3d(1.0 - t, t, 0.0);
  return place;
}

SurfacePlace SurfaceWalker::walk_mesh(const SurfacePlace& from, const Eigen::Vector3d& displacement) const {
  int triangle = from.element;
  Eigen::Vector3d weights = from.weights;
  const Eigen::Vector3d normal = model_.inward_normal(triangle);
  Eigen::Vector3d direction = displacement - displacement.dot(normal) * normal;
  double remaining = direction.norm();
  if (!(remaining > 0.0)) return from;
  direction /= remaining;
  int entry_corner = -1;  // the corner opposite the edge the walk came in by
  for (int crossing = 0; crossing < kMaxCrossings; ++crossing) {
    const Eigen::Vector3d a = vertex(triangle, 0), b = vertex(triangle, 1), c = vertex(triangle, 2);
    const Eigen::Vector3d rates = weight_rates(a, b, c, direction);
    // The walk leaves the triangle where a falling weight reaches 0 first: through the edge
    // opposite that corner. Ties (a vertex hit exactly) go to the lowest corner.
    double exit = std::numeric_limits<double>::infinity();
    int exit_corner = -1;
    for (int corner = 0; corner < 3; ++corner) {
      if (corner == entry_corner || !(rates[corner] < 0.0)) continue;
      const double reach = std::max(weights[corner], 0.0) / -rates[corner];
      if (reach < exit) {
        exit = reach;
        exit_corner = corner;
      }
    }
    if (exit_corner < 0 || remaining <= exit) {
      SurfacePlace place;
      place.element = triangle;
      place.weights = normalised_weights(weights + remaining * rates);
      return place;
    }
    weights += exit * rates;
    weights[exit_corner] = 0.0;
    weights = normalised_weights(weights);
    remaining -= exit;
    const int next = neighbour_across(triangle, exit_corner);
    if (!allowed(next)) break;  // stop on the edge

    // Unfold into the neighbour: the direction keeps its component along the edge and turns its
    // component across the edge from this triangle's plane into the neighbour's.
    const auto corners = model_.element_vertices(triangle);
    const int u = corners[(exit_corner + 1) % 3], v = corners[(exit_corner + 2) % 3];
    const double weight_u = weights[(exit_corner + 1) % 3], weight_v = weights[(exit_corner + 2) % 3];
    const auto next_corners = model_.element_vertices(next);
    const auto& vertices = model_.vertices();
    const Eigen::Vector3d pu = vertices[u], pv = vertices[v];
    const Eigen::Vector3d axis = (pv - pu).normalized();
    const Eigen::Vector3d outward = -toward_inside(pu, pv, vertices[corners[exit_corner]]);
    int far_corner = 0;
    while (next_corners[far_corner] == u || next_corners[far_corner] == v) ++far_corner;
    const Eigen::Vector3d inward = toward_inside(pu, pv, vertices[next_corners[far_corner]]);
    direction = (direction.dot(axis) * axis + direction.dot(outward) * inward).normalized();

    Eigen::Vector3d next_weights = Eigen::Vector3d::Zero();
    for (int corner = 0; corner < 3; ++corner) {
      if (next_corners[corner] == u) next_weights[corner] = weight_u;
      if (next_corners[corner] == v) next_weights[corner] = weight_v;
    }
    triangle = next;
    weights = normalised_weights(next_weights);
    entry_corner = far_corner;
  }
  SurfacePlace place;
  place.element = triangle;
  place.weights = weights;
  return place;
}

}  // namespace holdfast
