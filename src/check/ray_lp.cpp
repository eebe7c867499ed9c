#include "check/ray_lp.h"

#include <Eigen/QR>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holdfast::check {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Relative residual above which the origin is not in W's affine hull (W scaled to unit size).
constexpr double kAffineResidual = 1e-9;

using Triplets = std::vector<Eigen::Triplet<double>>;

// Whether some weights a, of any sign, give sum a_i w_i = 0 with sum a_i = 1: the least-squares
// solution of that system leaves no residual. When it does, the force-closure LP is infeasible,
// and Ipopt (whose restoration phase is slow to conclude so) is not asked: this happens exactly,
// not marginally, for the degenerate sets that meet it (say, frictionless contacts whose wrenches
// all lie in a plane off the origin).
bool origin_in_affine_hull(const Eigen::MatrixXd& wrenches) {
  const Eigen::Index d = wrenches.rows(), n = wrenches.cols();
  Eigen::MatrixXd system(d + 1, n);
  system << wrenches, Eigen::RowVectorXd::Ones(n);
  Eigen::VectorXd target = Eigen::VectorXd::Zero(d + 1);
  target[d] = 1.0;
  const Eigen::VectorXd weights = system.completeOrthogonalDecomposition().solve(target);
  return (system * weights - target).norm() <= kAffineResidual * (1.0 + weights.norm());
}

// Appends W (d x n) with its top-left corner at (row, column).
void add_block(Triplets& entries, const Eigen::MatrixXd& block, Eigen::Index row, Eigen::Index column) {
  for (Eigen::Index j = 0; j < block.cols(); ++j) {
    for (Eigen::Index i = 0; i < block.rows(); ++i) {
      if (block(i, j) != 0.0) entries.emplace_back(row + i, column + j, block(i, j));
    }
  }
}

// The ray LPs of several directions as one LP of independent blocks, block k holding (a^k, t_k)
// and rows  W a^k - t_k u_k = 0,  1.a^k = 1 (L1; under L-infinity, `group` > 0 edges per contact,
// one row per contact c, sum_j a^k_cj + slack_c = 1 with slack_c >= 0, before t_k). Its optimum is every block's optimum at once, and
// one Ipopt solve costs far less than one per ray: Ipopt 3.11's fixed cost per solve and per
// iteration (MUMPS set-up, a hundred getrusage calls an iteration) dwarfs these small systems.
LinearProgram batched_ray_program(const Eigen::MatrixXd& wrenches, const std::vector<Eigen::VectorXd>& directions,
                                  int group) {
  const Eigen::Index d = wrenches.rows(), n = wrenches.cols();
  const Eigen::Index count = static_cast<Eigen::Index>(directions.size());
  const Eigen::Index slacks = group > 0 ? n / group : 0;
  const Eigen::Index columns = n + slacks + 1, rows = d + std::max<Eigen::Index>(slacks, 1);
  LinearProgram lp;
  lp.cost = Eigen::VectorXd::Zero(count * columns);
  lp.equality_rhs = Eigen::VectorXd::Zero(count * rows);
  lp.lower = Eigen::VectorXd::Zero(count * columns);
  lp.upper = Eigen::VectorXd::Constant(count * columns, kInfinity);
  lp.start = Eigen::VectorXd::Constant(count * columns, 1.0 / static_cast<double>(n));
  Triplets entries;
  entries.reserve(static_cast<std::size_t>(count * (d * n + d + n)));
  for (Eigen::Index k = 0; k < count; ++k) {
    const Eigen::Index row = k * rows, column = k * columns, t = column + columns - 1;
    add_block(entries, wrenches, row, column);
    for (Eigen::Index i = 0; i < d; ++i) {
      if (directions[k][i] != 0.0) entries.emplace_back(row + i, t, -directions[k][i]);
    }
    for (Eigen::Index j = 0; j < n; ++j) entries.emplace_back(row + d + (group > 0 ? j / group : 0), column + j, 1.0);
    for (Eigen::Index c = 0; c < slacks; ++c) entries.emplace_back(row + d + c, column + n + c, 1.0);
    lp.equality_rhs.segment(row + d, rows - d).setOnes();
    lp.cost[t] = -1.0;
    lp.lower[t] = -kInfinity;
    lp.start[t] = 0.0;
  }
  lp.equality_matrix.resize(count * rows, count * columns);
  lp.equality_matrix.setFromTriplets(entries.begin(), entries.end());
  return lp;
}

// On degenerate LPs Ipopt sometimes fails at the tight tolerance: rows that depend on each other
// (wrenches of rank 5 in 6D), or an optimum with no strictly feasible neighbourhood (an origin
// on H's boundary with a weight forced to 0). Each strategy fails on some of them where another
// succeeds, so a failed solve is tried again with the other algorithm (Mehrotra's, or the
// default), then with the default at 1000 times the tolerance.
constexpr double kRetryLoosening = 1e3;

LpSolution solve_with_retry(const LinearProgram& lp, const IpoptSettings& settings) {
  LpSolution solution = solve_linear_program(lp, settings);
  int iterations = solution.iterations;
  IpoptSettings other = settings;
  other.mehrotra = !settings.mehrotra;
  IpoptSettings looser = settings;
  looser.mehrotra = false;
  looser.tolerance = std::min(0.1, settings.tolerance * kRetryLoosening);
  looser.acceptable_tolerance = std::max(settings.acceptable_tolerance, looser.tolerance);
  for (const IpoptSettings* retry : {&other, &looser}) {
    if (solution.status != LpStatus::failed) break;
    solution = solve_linear_program(lp, *retry);
    iterations += solution.iterations;
    solution.retried = true;
  }
  solution.iterations = iterations;
  return solution;
}

// Weights below this fraction of the largest are off the face the ray leaves through: an
// interior-point solution leaves them near tol, against about 1/d for the face's wrenches.
constexpr double kSupportWeight = 1e-6;

// h(y) / y.u with h(y) = max_i y.w_i (under L-infinity, sum over contacts of max(0, max_j y.w_cj)):
// the distance along u to the plane y.x = h(y), which supports H, so an upper bound on r(u) for
// every y with y.u > 0 (+infinity for any other y).
double dual_bound(const Eigen::MatrixXd& wrenches, const Eigen::VectorXd& direction, const Eigen::VectorXd& y,
                  int group) {
  const double along = y.size() == direction.size() ? y.dot(direction) : 0.0;  // an empty y bounds nothing
  if (!(along > 0.0) || !std::isfinite(y.squaredNorm())) return kInfinity;
  const Eigen::VectorXd heights = wrenches.transpose() * y;
  if (group <= 0) return heights.maxCoeff() / along;
  double support = 0.0;
  for (Eigen::Index c = 0; c + group <= heights.size(); c += group) {
    support += std::max(0.0, heights.segment(c, group).maxCoeff());
  }
  return support / along;
}

// The plane through the wrenches the LP's weights rest on, y.w_i = z for those i, scaled so that
// y.u = 1 (then z = r(u)): the exact solution of the optimal face's equations, where Ipopt's
// multipliers are exact only to its tolerance (a simplex method's final basis solve, in short).
// When the ray leaves through a facet the plane is unique and this y gives r(u) to rounding;
// through a lower face, or from a wrong support, it gives some y whose bound is merely worse.
Eigen::VectorXd plane_through_support(const Eigen::MatrixXd& wrenches, const Eigen::VectorXd& direction,
                                      const Eigen::VectorXd& weights) {
  const Eigen::Index d = wrenches.rows();
  const double largest = weights.maxCoeff();
  std::vector<Eigen::Index> support;
  for (Eigen::Index i = 0; i < weights.size(); ++i) {
    if (weights[i] > kSupportWeight * largest) support.push_back(i);
  }
  if (!(largest > 0.0) || support.empty()) return Eigen::VectorXd();
  // Rows (w_i, -1) . (y, z) = 0 for the support, and (u, 0) . (y, z) = 1.
  Eigen::MatrixXd system(static_cast<Eigen::Index>(support.size()) + 1, d + 1);
  for (std::size_t r = 0; r < support.size(); ++r) {
    system.row(static_cast<Eigen::Index>(r)) << wrenches.col(support[r]).transpose(), -1.0;
  }
  system.bottomRows(1) << direction.transpose(), 0.0;
  Eigen::VectorXd target = Eigen::VectorXd::Zero(system.rows());
  target[system.rows() - 1] = 1.0;
  return system.colPivHouseholderQr().solve(target).head(d);
}

// Ray k of a solved batch: t_k, and the smaller of two dual bounds. Stationarity in t_k gives
// -1 - u.lambda = 0 and in a^k_i gives w_i.lambda + lambda_last >= 0, so Ipopt's y = -lambda
// (the block's first d rows) has y.u = 1 and y.w_i <= lambda_last = r(u) at the optimum; the
// plane through the support is the same y, solved exactly (L1 only: under L-infinity the face's
// equations differ per contact, and Ipopt's y alone bounds r(u)).
Ray read_ray(const Eigen::MatrixXd& wrenches, const Eigen::VectorXd& direction, const LpSolution& solution,
             Eigen::Index k, int group) {
  const Eigen::Index d = wrenches.rows(), n = wrenches.cols();
  const Eigen::Index slacks = group > 0 ? n / group : 0;
  const Eigen::Index columns = n + slacks + 1, rows = d + std::max<Eigen::Index>(slacks, 1);
  Ray ray;
  ray.direction = direction;
  ray.status = solution.status;
  ray.iterations = solution.iterations;
  ray.retried = solution.retried;
  ray.dual_distance = kInfinity;
  if (solution.status == LpStatus::infeasible) {
    ray.primal_distance = ray.distance = -kInfinity;
    return ray;
  }
  ray.primal_distance = solution.x[k * columns + columns - 1];
  const Eigen::VectorXd weights = solution.x.segment(k * columns, n);
  for (const Eigen::VectorXd& y :
       {Eigen::VectorXd(-solution.multipliers.segment(k * rows, d)),
        group > 0 ? Eigen::VectorXd() : plane_through_support(wrenches, direction, weights)}) {
    const double bound = dual_bound(wrenches, direction, y, group);
    if (bound < ray.dual_distance) {
      ray.dual_distance = bound;
      ray.hit_normal = y.normalized();
    }
  }
  ray.distance = std::isfinite(ray.dual_distance) ? ray.dual_distance : ray.primal_distance;
  return ray;
}

}  // namespace

std::vector<Ray> solve_rays(const Eigen::MatrixXd& wrenches, const std::vector<Eigen::VectorXd>& directions,
                            const IpoptSettings& settings, int group) {
  std::vector<Ray> rays;
  if (directions.empty()) return rays;
  const LpSolution solution = solve_with_retry(batched_ray_program(wrenches, directions, group), settings);
  for (std::size_t k = 0; k < directions.size(); ++k) {
    rays.push_back(read_ray(wrenches, directions[k], solution, static_cast<Eigen::Index>(k), group));
  }
  return rays;
}

ClosureLp solve_closure_lp(const Eigen::MatrixXd& wrenches, const IpoptSettings& settings) {
  // With b_i = a_i - s >= 0 the LP has only simple bounds, which an interior-point method
  // handles best:  max s  subject to  W b + s W 1 = 0,  1.b + n s = 1,  b >= 0,  s free.
  const Eigen::Index d = wrenches.rows(), n = wrenches.cols();
  ClosureLp closure;
  if (n == 0 || !origin_in_affine_hull(wrenches)) {
    closure.status = LpStatus::infeasible;
    closure.s = -kInfinity;
    return closure;
  }
  LinearProgram lp;
  lp.cost = Eigen::VectorXd::Zero(n + 1);
  lp.cost[n] = -1.0;
  Triplets entries;
  add_block(entries, wrenches, 0, 0);
  add_block(entries, wrenches.rowwise().sum(), 0, n);
  for (Eigen::Index j = 0; j < n; ++j) entries.emplace_back(d, j, 1.0);
  entries.emplace_back(d, n, static_cast<double>(n));
  lp.equality_matrix.resize(d + 1, n + 1);
  lp.equality_matrix.setFromTriplets(entries.begin(), entries.end());
  lp.equality_rhs = Eigen::VectorXd::Zero(d + 1);
  lp.equality_rhs[d] = 1.0;
  lp.lower = Eigen::VectorXd::Zero(n + 1);
  lp.lower[n] = -kInfinity;
  lp.upper = Eigen::VectorXd::Constant(n + 1, kInfinity);
  lp.start = Eigen::VectorXd::Constant(n + 1, 0.5 / static_cast<double>(n));
  const LpSolution solution = solve_with_retry(lp, settings);
  closure.status = solution.status;
  closure.iterations = solution.iterations;
  closure.retried = solution.retried;
  closure.s = solution.status == LpStatus::infeasible ? -kInfinity : solution.x[n];
  return closure;
}

Ray shoot_ray(const Eigen::MatrixXd& wrenches, const Eigen::VectorXd& direction, const IpoptSettings& settings,
              int linf_edges_per_contact) {
  return shoot_rays(wrenches, {direction}, settings, linf_edges_per_contact).front();
}

std::vector<Ray> shoot_rays(const Eigen::MatrixXd& wrenches, const std::vector<Eigen::VectorXd>& directions,
                            const IpoptSettings& settings, int linf_edges_per_contact) {
  std::vector<Eigen::VectorXd> units;
  for (const auto& direction : directions) {
    if (direction.size() != wrenches.rows() || !(direction.norm() > 0.0)) {
      throw std::invalid_argument("shoot_rays: each direction must be nonzero, of the wrenches' dimension");
    }
    units.push_back(direction.normalized());
  }
  if (wrenches.cols() == 0) {
    std::vector<Ray> rays(units.size());
    for (std::size_t k = 0; k < units.size(); ++k) {
      rays[k].direction = units[k];
      rays[k].status = LpStatus::infeasible;
      rays[k].primal_distance = rays[k].distance = -kInfinity;
      rays[k].dual_distance = kInfinity;
    }
    return rays;
  }
  return solve_rays(wrenches, units, settings, linf_edges_per_contact);
}

}  // namespace holdfast::check
