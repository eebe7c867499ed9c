#include "holdfast/min_norm_point.h"

#include <Eigen/QR>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace holdfast {
namespace {

// Wolfe's tolerances, relative to the largest squared norm of the points.
constexpr double kOptimalityTolerance = 1e-15;
constexpr double kPositiveWeight = 1e-12;
constexpr int kMaxIterations = 10000;

// Minimum-norm point of the affine hull of the corral's points, as affine weights.
Eigen::VectorXd affine_min_norm_weights(const Eigen::MatrixXd& points, const std::vector<int>& corral) {
  const Eigen::Index s = static_cast<Eigen::Index>(corral.size());
  Eigen::VectorXd weights(s);
  if (s == 1) {
    weights(0) = 1.0;
    return weights;
  }
  // min |p0 + D a| over a, with D = [p_i - p0]: a least-squares problem, solved by QR.
  const Eigen::VectorXd p0 = points.col(corral[0]);
  Eigen::MatrixXd differences(points.rows(), s - 1);
  for (Eigen::Index i = 1; i < s; ++i) differences.col(i - 1) = points.col(corral[i]) - p0;
  const Eigen::VectorXd a = differences.colPivHouseholderQr().solve(-p0);
  weights(0) = 1.0 - a.sum();
  weights.tail(s - 1) = a;
  return weights;
}

}  // namespace

MinNormPoint min_norm_point(const Eigen::MatrixXd& points) {
  const Eigen::Index n = points.cols();
  if (n == 0) throw std::invalid_argument("min_norm_point needs at least one point");
  const Eigen::VectorXd squared_norms = points.colwise().squaredNorm().transpose();
  const double scale = std::max(squared_norms.maxCoeff(), 1e-300);

  Eigen::Index first = 0;
  squared_norms.minCoeff(&first);
  std::vector<int> corral = {static_cast<int>(first)};
  Eigen::VectorXd weights = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd x = points.col(first);

  MinNormPoint result;
  int iterations = 0;
  while (iterations++ < kMaxIterations) {
    // Major cycle: the point that most decreases x . p enters the corral, unless x is optimal.
    const Eigen::VectorXd projections = points.transpose() * x;
    Eigen::Index entering = 0;
    const double lowest = projections.minCoeff(&entering);
    if (lowest >= x.squaredNorm() - kOptimalityTolerance * scale) break;
    if (std::find(corral.begin(), corral.end(), entering) != corral.end()) break;  // rounding
    if (static_cast<Eigen::Index>(corral.size()) > points.rows()) break;           // cannot grow further
    corral.push_back(static_cast<int>(entering));
    weights.conservativeResize(weights.size() + 1);
    weights(weights.size() - 1) = 0.0;

    // Minor cycles: move towards the affine minimum until it lies inside the corral's hull.
    for (;;) {
      const Eigen::VectorXd affine = affine_min_norm_weights(points, corral);
      if ((affine.array() > kPositiveWeight).all()) {
        weights = affine;
        break;
      }
      double theta = 1.0;
      for (Eigen::Index i = 0; i < affine.size(); ++i) {
        if (affine(i) <= kPositiveWeight && weights(i) - affine(i) > 0.0) {
          theta = std::min(theta, weights(i) / (weights(i) - affine(i)));
        }
      }
      weights = theta * affine + (1.0 - theta) * weights;
      std::vector<int> kept;
      std::vector<double> kept_weights;
      for (Eigen::Index i = 0; i < weights.size(); ++i) {
        if (weights(i) > kPositiveWeight) {
          kept.push_back(corral[i]);
          kept_weights.push_back(weights(i));
        }
      }
      if (kept.empty()) {  // cannot happen in exact arithmetic; keep the entering point
        kept.push_back(corral.back());
        kept_weights.push_back(1.0);
      }
      corral = kept;
      weights = Eigen::Map<Eigen::VectorXd>(kept_weights.data(), static_cast<Eigen::Index>(kept_weights.size()));
      weights /= weights.sum();
      if (corral.size() == 1) break;
    }
    x.setZero(points.rows());
    for (std::size_t i = 0; i < corral.size(); ++i) x += weights(static_cast<Eigen::Index>(i)) * points.col(corral[i]);
  }

  result.point = x;
  result.weights = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < corral.size(); ++i) result.weights(corral[i]) = weights(static_cast<Eigen::Index>(i));
  result.distance = x.norm();
  result.iterations = iterations;
  return result;
}

}  // namespace holdfast
