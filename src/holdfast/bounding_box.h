// The axis-aligned bounding box of a set of points, in one place: the model's size check and the
// pictures' framing use it. (src/cli's `info` and model JSON still compute their own; they are
// the same loop and can call this.)
#pragma once

#include <Eigen/Core>

#include <vector>

namespace holdfast {

struct BoundingBox {
  Eigen::Vector3d low, high;
  Eigen::Vector3d diagonal() const { return high - low; }
};

// `points` must not be empty.
inline BoundingBox bounding_box(const std::vector<Eigen::Vector3d>& points) {
  BoundingBox box{points.front(), points.front()};
  for (const auto& p : points) {
    box.low = box.low.cwiseMin(p);
    box.high = box.high.cwiseMax(p);
  }
  return box;
}

}  // namespace holdfast
