#include "test_support.h"

#include <holdfast/min_norm_point.h>
#include <holdfast/random.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace holdfast;

TEST(MinNormPoint, SegmentNearestPointIsItsMiddle) {
  Eigen::MatrixXd p(2, 2);
  p << 1, 1, -1, 1;
  const MinNormPoint result = min_norm_point(p);
  EXPECT_NEAR(result.distance, 1.0, 1e-15);
  EXPECT_NEAR(result.point(0), 1.0, 1e-15);
  EXPECT_NEAR(result.point(1), 0.0, 1e-15);
  EXPECT_NEAR(result.weights(0), 0.5, 1e-15);
}

TEST(MinNormPoint, NearestVertexAndOriginInside) {
  Eigen::MatrixXd far(3, 3);
  far << 1, 2, 2, 1, 2, 3, 1, 3, 2;  // columns (1,1,1), (2,2,3), (2,3,2)
  EXPECT_NEAR(min_norm_point(far).distance, std::sqrt(3.0), 1e-15);
  Eigen::MatrixXd around(3, 4);
  around << 1, -1, 0, 0, 0, 0, 1, -1, 1, 1, -1, -1;
  EXPECT_NEAR(min_norm_point(around).distance, 0.0, 1e-15);
}

TEST(MinNormPoint, MatchesBruteForceAndCertifiesOptimality) {
  Rng rng(42);
  for (int trial = 0; trial < 60; ++trial) {
    const int d = trial % 2 == 0 ? 3 : 6;
    const int n = 4 + static_cast<int>(rng.below(5));
    Eigen::MatrixXd p(d, n);
    const Eigen::VectorXd shift = Eigen::VectorXd::Constant(d, trial % 3 == 0 ? 0.0 : 1.5);
    for (int i = 0; i < n; ++i) {
      for (int r = 0; r < d; ++r) p(r, i) = 2.0 * rng.uniform() - 1.0 + shift(r);
    }
    const MinNormPoint result = min_norm_point(p);
    // A convex combination of the points...
    EXPECT_NEAR(result.weights.sum(), 1.0, 1e-12);
    EXPECT_GE(result.weights.minCoeff(), 0.0);
    EXPECT_LT((p * result.weights - result.point).norm(), 1e-12);
    // ... that no point undercuts (the optimality condition x . p >= |x|^2) ...
    const double x2 = result.point.squaredNorm();
    EXPECT_GE((p.transpose() * result.point).minCoeff(), x2 - 1e-12);
    // ... at the brute-force distance.
    EXPECT_NEAR(result.distance, test::brute_force_distance(p), 1e-12) << "trial " << trial;
  }
}
