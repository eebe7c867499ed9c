#include "holdfast/linf_quality.h"

#include "holdfast/inner_polytope.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace holdfast {

long long sum_point_count(int contacts, int edges_per_contact) {
  long long count = 1;
  for (int i = 0; i < contacts; ++i) {
    count *= edges_per_contact + 1;
    if (count > kMaxSumPoints) return kMaxSumPoints + 1;
  }
  return count;
}

Eigen::MatrixXd sum_points(const Eigen::MatrixXd& wrenches, int edges_per_contact) {
  const int contacts = edges_per_contact > 0 ? static_cast<int>(wrenches.cols() / edges_per_contact) : 0;
  const long long count = sum_point_count(contacts, edges_per_contact);
  if (count > kMaxSumPoints) {
    throw std::invalid_argument("--force-norm linf with --kernel hull: " + std::to_string(contacts) + " contacts of " +
                                std::to_string(edges_per_contact) + " cone edges make more than " +
                                std::to_string(kMaxSumPoints) +
                                " sums, the most whose hull is built (use --kernel fast)");
  }
  Eigen::MatrixXd points(wrenches.rows(), static_cast<Eigen::Index>(count));
  std::vector<int> choice(static_cast<std::size_t>(contacts), 0);  // 0: the origin; j: edge j - 1
  for (Eigen::Index p = 0; p < points.cols(); ++p) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(wrenches.rows());
    for (int c = 0; c < contacts; ++c) {
      if (choice[c] > 0) sum += wrenches.col(static_cast<Eigen::Index>(c) * edges_per_contact + choice[c] - 1);
    }
    points.col(p) = sum;
    for (int c = 0; c < contacts; ++c) {  // the next choice, as an odometer
      if (++choice[c] <= edges_per_contact) break;
      choice[c] = 0;
    }
  }
  return points;
}

namespace {

// L1 counts distances below this fraction of the largest wrench norm as zero (quality.cpp). For
// a force-closure set the sum lies inside m conv(W), so Q1(linf) <= m Q1(l1): a ball wider than
// m times that threshold proves force closure under L1 as well.
constexpr double kZeroDistance = 1e-12;


// W is nearly flat when its singular values spread wider than this (mu 1e-4 on a cube's two
// opposite faces: 2e-5) and flat below kFlatRatio (quality.cpp's flatness test). qhull on the
// sums of a nearly flat W merges their thin facets: Q1 9e-6 too large at mu 1e-4, 175x at 1e-9.
constexpr double kNearlyFlatRatio = 1e-4;
constexpr double kFlatRatio = 1e-12;

// T = S^-1 U^T from W = U S V^T for a nearly flat W: T W is as wide in every direction.
std::optional<Eigen::MatrixXd> whitening(const Eigen::MatrixXd& wrenches) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(wrenches, Eigen::ComputeFullU);
  const Eigen::VectorXd& singular = svd.singularValues();
  if (singular.size() < wrenches.rows()) return std::nullopt;
  const double ratio = singular(singular.size() - 1) / singular(0);
  if (!(ratio < kNearlyFlatRatio && ratio > kFlatRatio)) return std::nullopt;
  return Eigen::MatrixXd(singular.cwiseInverse().asDiagonal() * svd.matrixU().transpose());
}

// The hull of the sums, in W's whitened basis when W is nearly flat.
Quality sum_hull_quality(const Eigen::MatrixXd& wrenches, int edges_per_contact, QualityParts parts,
                         Directions* directions) {
  const Eigen::MatrixXd sums = sum_points(wrenches, edges_per_contact);
  const std::optional<Eigen::MatrixXd> transform = whitening(wrenches);
  if (!transform) return compute_quality(sums, parts, Kernel::hull, directions);
  const double scale = std::sqrt(sums.colwise().squaredNorm().maxCoeff());
  return hull_quality_in_basis(*transform * sums, *transform, scale, parts, directions);
}

// The inner polytope on the sum; for a nearly flat W, on the sum of the whitened T W (round, so
// free of the slivers that make the iteration fail or, worse, stop 1e-9 off), with distances and
// normals read back. A nearly flat W bounds Q1 by n kNearlyFlatRatio times its longest column:
// along W's thinnest direction h(u) <= sum_j |u.w_j| <= sqrt(n) s_min, and s_max <= sqrt(n)
// times the longest. A ball twice as wide proves W round without the SVD, which costs more than
// a 2D set's whole Q1.
// `longest`: W's longest column.
InnerBall inner_sum_ball_of(const Eigen::MatrixXd& wrenches, int edges_per_contact, const std::vector<int>& seed,
                            double longest, Directions* directions) {
  const InnerBall ball = inner_sum_ball(wrenches, edges_per_contact, seed, sum_scale(wrenches, edges_per_contact), directions);
  const double round_above = 2.0 * static_cast<double>(wrenches.cols()) * kNearlyFlatRatio * longest;
  if (ball.outcome == InnerBall::Outcome::supported && ball.distance > round_above) return ball;
  const std::optional<Eigen::MatrixXd> transform = whitening(wrenches);
  if (!transform) return ball;
  const Eigen::MatrixXd moved = *transform * wrenches;
  const Eigen::MatrixXd back = transform->transpose();
  Directions whitened_directions;
  const InnerBall whitened = inner_sum_ball(moved, edges_per_contact, seed, sum_scale(moved, edges_per_contact),
                                            directions ? &whitened_directions : nullptr, &back);
  // Where the whitened iteration cannot finish, the plain one's answer (1e-9 or so off) stands.
  if (whitened.outcome != InnerBall::Outcome::supported) return ball;
  if (directions) *directions = std::move(whitened_directions);
  return whitened;
}

}  // namespace

double sum_scale(const Eigen::MatrixXd& wrenches, int edges_per_contact) {
  double scale = 0.0;
  for (Eigen::Index c = 0; c + edges_per_contact <= wrenches.cols(); c += edges_per_contact) {
    scale += std::sqrt(wrenches.middleCols(c, edges_per_contact).colwise().squaredNorm().maxCoeff());
  }
  return scale;
}

Quality compute_linf_quality(const Eigen::MatrixXd& wrenches, int edges_per_contact, QualityParts parts, Kernel kernel,
                             Directions* directions) {
  if (directions) directions->clear();
  if (wrenches.cols() == 0 || edges_per_contact <= 0) return compute_quality(wrenches, parts, kernel, directions);
  const int contacts = static_cast<int>(wrenches.cols() / edges_per_contact);
  const bool small = sum_point_count(contacts, edges_per_contact) <= kMaxSumPoints;
  const bool with_volume = parts == QualityParts::all;
  Quality quality;
  Quality hull;
  bool hull_built = false;
  Directions hull_directions;
  auto build_hull = [&] {
    hull = sum_hull_quality(wrenches, edges_per_contact, with_volume ? QualityParts::all : QualityParts::ball_only,
                            directions ? &hull_directions : nullptr);
    hull_built = true;
  };
  if (kernel == Kernel::hull) build_hull();  // refused for large sets before anything else runs

  // The verdict is L1's (the sum and conv(W) span the same cone), and so is the signed Q1 of a
  // set that is not force closure. The fast kernel asks L1 only when the sum's ball does not
  // decide: the origin clearly outside conv(W), or a ball too thin to prove force closure.
  std::optional<double> outside;
  InnerBall ball;
  Directions ball_directions;
  if (kernel == Kernel::fast) {
    std::vector<int> corral;  // a simplex around the origin: the inner polytope's seed
    outside = separated_signed_q1(wrenches, directions, &corral);
    const double largest = std::sqrt(wrenches.colwise().squaredNorm().maxCoeff());
    if (!outside) {
      ball = inner_sum_ball_of(wrenches, edges_per_contact, corral, largest, directions ? &ball_directions : nullptr);
    }
    const bool decided =
        ball.outcome == InnerBall::Outcome::supported && ball.distance > contacts * kZeroDistance * largest;
    if (decided) {
      quality.force_closure = true;
      quality.q1 = quality.signed_q1 = ball.distance;
      if (directions) *directions = std::move(ball_directions);
    }
  }
  if (outside) {
    quality.signed_q1 = *outside;
  } else if (!quality.force_closure) {
    Directions l1_directions;
    const Quality l1 = compute_quality(wrenches, QualityParts::ball_only, kernel, directions ? &l1_directions : nullptr);
    quality.force_closure = l1.force_closure;
    quality.signed_q1 = l1.signed_q1;
    if (!l1.force_closure) {
      if (directions) *directions = std::move(l1_directions);
    } else if (kernel == Kernel::fast && ball.outcome == InnerBall::Outcome::supported && ball.distance > 0.0) {
      quality.q1 = quality.signed_q1 = ball.distance;
      if (directions) *directions = std::move(ball_directions);
    } else {
      // The hull kernel, or degenerate geometry in the sum's inner polytope: the hull decides.
      if (!small && !whitening(wrenches)) {
        throw std::runtime_error("L-infinity Q1: the inner polytope met degenerate geometry on a set of more than " +
                                 std::to_string(kMaxSumPoints) + " sums, too many for the hull");
      }
      if (!small) {
        // Valid input beyond the kernel (a nearly flat set at mu 1e-6 and below, whose whitened
        // iteration did not finish either): refused by name, as input the kernel cannot evaluate.
        throw UnevaluableSet("--force-norm linf: the kernel's iteration met degenerate geometry (as nearly flat "
                                    "sets, held almost by friction alone at a small mu, do) on a nearly flat set of " +
                                    std::to_string(contacts) + " contacts, whose more than " +
                                    std::to_string(kMaxSumPoints) +
                                    " sums are too many for the hull; use fewer contacts, fewer cone edges or a "
                                    "larger mu");
      }
      if (!hull_built) build_hull();
      quality.q1 = quality.signed_q1 = hull.q1;
      if (directions) *directions = std::move(hull_directions);
    }
  }
  quality.volume_computed = false;  // until computed below (never with --quality q1)
  if (with_volume) {
    if (!hull_built && small) build_hull();
    if (hull_built) {
      quality.q2 = hull.q2;
      quality.q3 = quality.q2 > 0.0 ? quality.q1 / quality.q2 : 0.0;
      quality.volume_computed = true;
    }
  }
  return quality;
}

Quality compute_quality(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact, QualityParts parts,
                        Kernel kernel, Directions* directions) {
  if (norm == ForceNorm::linf) return compute_linf_quality(wrenches, edges_per_contact, parts, kernel, directions);
  return compute_quality(wrenches, parts, kernel, directions);
}

}  // namespace holdfast
