// The point of a convex hull nearest the origin (Wolfe's algorithm, 1976): an active-set method
// that is exact up to rounding, used for the signed Q1 of sets that are not force closure.
#pragma once

#include <Eigen/Core>

namespace holdfast {

struct MinNormPoint {
  Eigen::VectorXd point;    // nearest point of conv(columns)
  Eigen::VectorXd weights;  // convex weights, one per column: point = points * weights
  double distance = 0.0;    // |point|
  int iterations = 0;
};

// `points`: one point per column, at least one column.
MinNormPoint min_norm_point(const Eigen::MatrixXd& points);

}  // namespace holdfast
