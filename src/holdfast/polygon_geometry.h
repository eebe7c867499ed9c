// Plane geometry of a polygon's sides, for the model's check that a polygon is one simple loop
// (model.cpp). Internal to holdfast::core.
#pragma once

#include <Eigen/Core>

#include <tuple>
#include <vector>

namespace holdfast::polygon_geometry {

struct Point2 {
  double x, y;
};

// The distance from p to the segment ab.
double distance_to_segment(const Point2& p, const Point2& a, const Point2& b);

enum class Contact2 { none, cross, touch };

// The pair of non-adjacent sides (i < j, the lowest i, then the lowest j) of the closed polygon
// through `vertices` (x and y) that cross or come within `tolerance`: {i, j, kind}, kind none
// (and i = j = -1) when the polygon is simple. Side i joins vertex i to vertex i + 1.
std::tuple<int, int, Contact2> self_intersection(const std::vector<Eigen::Vector3d>& vertices, double tolerance);

}  // namespace holdfast::polygon_geometry
