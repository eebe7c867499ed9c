#include "holdfast/min_norm_point.h"

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace holdfast {
namespace {

// Wolfe's tolerances, relative to the largest squared norm of the points.
constexpr double kOptimalityTolerance = 1e-15;
constexpr double kPositiveWeight = 1e-12;
constexpr int kMaxIterations = 10000;

// Wolfe's algorithm on the columns of `points` (D rows; D = Eigen::Dynamic for any dimension).
// The corral never holds more than rows + 1 points, so for a fixed D every buffer has a fixed
// size and an evaluation allocates nothing but its result: the wrench spaces (3 and 6
// dimensions) take this path, where it costs a few microseconds per set.
template <int D>
class Wolfe {
 public:
  static constexpr int kMaxCorral = D == Eigen::Dynamic ? Eigen::Dynamic : D + 1;
  using Vec = Eigen::Matrix<double, D, 1>;
  using Points = Eigen::Map<const Eigen::Matrix<double, D, Eigen::Dynamic>>;
  using Weights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCorral, 1>;
  using Differences = Eigen::Matrix<double, D, Eigen::Dynamic, 0, D, kMaxCorral>;

  explicit Wolfe(const Eigen::MatrixXd& points) : points_(points.data(), points.rows(), points.cols()) {}

  MinNormPoint run() const {
    const Eigen::Index n = points_.cols();
    if (n == 0) throw std::invalid_argument("min_norm_point needs at least one point");
    Eigen::Index first = 0;
    double scale = 0.0, smallest = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double squared = points_.col(j).squaredNorm();
      scale = std::max(scale, squared);
      if (j == 0 || squared < smallest) {
        smallest = squared;
        first = j;
      }
    }
    scale = std::max(scale, 1e-300);

    std::vector<int> corral = {static_cast<int>(first)};
    corral.reserve(static_cast<std::size_t>(points_.rows()) + 2);
    Weights weights = Weights::Ones(1);
    Vec x = points_.col(first);

    int iterations = 0;
    while (iterations++ < kMaxIterations) {
      // Major cycle: the point that most decreases x . p enters the corral, unless x is optimal.
      Eigen::Index entering = 0;
      double lowest = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double projection = points_.col(j).dot(x);
        if (j == 0 || projection < lowest) {
          lowest = projection;
          entering = j;
        }
      }
      if (lowest >= x.squaredNorm() - kOptimalityTolerance * scale) break;
      if (std::find(corral.begin(), corral.end(), entering) != corral.end()) break;  // rounding
      if (static_cast<Eigen::Index>(corral.size()) > points_.rows()) break;           // cannot grow further
      corral.push_back(static_cast<int>(entering));
      weights.conservativeResize(weights.size() + 1);
      weights(weights.size() - 1) = 0.0;

      // Minor cycles: move towards the affine minimum until it lies inside the corral's hull.
      for (;;) {
        const Weights affine = affine_min_norm_weights(corral);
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
        std::size_t kept = 0;
        for (Eigen::Index i = 0; i < weights.size(); ++i) {
          if (weights(i) > kPositiveWeight) {
            corral[kept] = corral[static_cast<std::size_t>(i)];
            weights(static_cast<Eigen::Index>(kept)) = weights(i);
            ++kept;
          }
        }
        if (kept == 0) {  // cannot happen in exact arithmetic; keep the entering point
          corral[0] = corral.back();
          weights(0) = 1.0;
          kept = 1;
        }
        corral.resize(kept);
        weights.conservativeResize(static_cast<Eigen::Index>(kept));
        weights /= weights.sum();
        if (corral.size() == 1) break;
      }
      x.setZero(points_.rows());
      for (std::size_t i = 0; i < corral.size(); ++i) {
        x += weights(static_cast<Eigen::Index>(i)) * points_.col(corral[i]);
      }
    }

    MinNormPoint result;
    result.point = x;
    result.weights = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < corral.size(); ++i) result.weights(corral[i]) = weights(static_cast<Eigen::Index>(i));
    result.distance = x.norm();
    result.iterations = iterations;
    return result;
  }

 private:
  // Minimum-norm point of the affine hull of the corral's points, as affine weights:
  // min |p0 + D a| over a, with D = [p_i - p0], a least-squares problem solved by QR.
  Weights affine_min_norm_weights(const std::vector<int>& corral) const {
    const Eigen::Index s = static_cast<Eigen::Index>(corral.size());
    Weights weights(s);
    if (s == 1) {
      weights(0) = 1.0;
      return weights;
    }
    const Vec p0 = points_.col(corral[0]);
    Differences differences(points_.rows(), s - 1);
    for (Eigen::Index i = 1; i < s; ++i) differences.col(i - 1) = points_.col(corral[i]) - p0;
    const Eigen::ColPivHouseholderQR<Differences> qr(differences);
    const Weights a = qr.solve(-p0);
    weights(0) = 1.0 - a.sum();
    weights.tail(s - 1) = a;
    return weights;
  }

  Points points_;
};

}  // namespace

MinNormPoint min_norm_point(const Eigen::MatrixXd& points) {
  if (points.rows() == 3) return Wolfe<3>(points).run();
  if (points.rows() == 6) return Wolfe<6>(points).run();
  return Wolfe<Eigen::Dynamic>(points).run();
}

}  // namespace holdfast
