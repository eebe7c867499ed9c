// The hull kernel on points given in another basis, for nearly flat sets whose thin directions
// qhull's precision would merge away (linf_quality.cpp: the sums of a nearly flat W).
#pragma once

#include "holdfast/quality.h"

#include <Eigen/Core>

namespace holdfast {

// The hull kernel's Q1, Q2 and Q3 of points P given as X = T P for an invertible T: qhull runs
// on X, where a nearly flat P (a Minkowski sum 1e-9 as thick across as along) is round, and the
// facets' distances and normals and the volume are read back for P. `scale`: P's largest
// column norm. The signed Q1 of a set that is not force closure is left 0 (the caller's).
Quality hull_quality_in_basis(const Eigen::MatrixXd& moved, const Eigen::MatrixXd& transform, double scale,
                              QualityParts parts, Directions* directions = nullptr);

}  // namespace holdfast
