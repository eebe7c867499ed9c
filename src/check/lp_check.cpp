#include "check/lp_check.h"

#include <holdfast/random.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace holdfast::check {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Two unit directions closer than this are the same ray: a descent that reaches a direction
// already shot stops there.
constexpr double kSameDirection = 1e-10;

// A descent goes on only while a step lowers r(u) by more than this (relative to the wrench
// scale): below it, the new plane is the old one up to the LP's accuracy.
constexpr double kDescentGain = 1e-12;

// Relative residual above which the origin is not in W's affine hull (W scaled to unit size).
constexpr double kAffineResidual = 1e-9;

using Triplets = std::vector<Eigen::Triplet<double>>;

double largest_norm(const Eigen::MatrixXd& wrenches) {
  return wrenches.cols() == 0 ? 0.0 : std::sqrt(wrenches.colwise().squaredNorm().maxCoeff());
}

// A unit vector uniform on the sphere: normal deviates (Box-Muller on the project's portable
// uniform stream), normalised.
Eigen::VectorXd random_direction(Rng& rng, Eigen::Index dimension) {
  Eigen::VectorXd u(dimension);
  do {
    for (Eigen::Index i = 0; i < dimension; ++i) {
      const double radius = std::sqrt(-2.0 * std::log(1.0 - rng.uniform()));
      u[i] = radius * std::cos(2.0 * kPi * rng.uniform());
    }
  } while (u.norm() < 1e-6);
  return u.normalized();
}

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

// The part of the absolute tolerance below which a singular value of W / scale counts as zero.
// For the unit left singular vector v of the smallest one, sigma, every |v.w_i| <= sigma, so no
// ball wider than sigma fits in H: calling such a W flat (Q1 = 0) errs by at most a tenth of the
// tolerance the verdict allows.
constexpr double kFlatShare = 0.1;

// An orthonormal basis of the linear span of W (unit size), singular values at most `zero`
// counted out.
Eigen::MatrixXd linear_span(const Eigen::MatrixXd& scaled, double zero) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinU);
  const Eigen::VectorXd& singular = svd.singularValues();
  Eigen::Index rank = 0;
  while (rank < singular.size() && singular[rank] > zero) ++rank;
  return svd.matrixU().leftCols(rank);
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

struct Pending {
  Eigen::VectorXd direction;
  RaySource source;
  int start;              // index in result.rays of the start it descends from; -1 for a start
  double previous = kInfinity;  // r(u) of the ray it descends from
};

bool near_any(const Eigen::VectorXd& unit, const std::vector<Ray>& rays, const std::vector<Pending>& pending) {
  const auto near = [&](const Eigen::VectorXd& other) { return (other - unit).norm() < kSameDirection; };
  return std::any_of(rays.begin(), rays.end(), [&](const Ray& ray) { return near(ray.direction); }) ||
         std::any_of(pending.begin(), pending.end(), [&](const Pending& p) { return near(p.direction); });
}

void count_start(RaySource source, CheckResult& result) {
  if (source == RaySource::critical) ++result.critical_rays;
  if (source == RaySource::axis) ++result.axis_rays;
  if (source == RaySource::random) ++result.random_rays;
}

// Shoots the starts, then in each round the normals of the planes the last round's rays hit,
// for the rays whose descent lowered r(u). Each round is one batched LP.
void shoot_all(const Eigen::MatrixXd& scaled, double scale, std::vector<Pending> round, const CheckOptions& options,
               CheckResult& result) {
  for (int step = 0; step <= options.descent_steps && !round.empty(); ++step) {
    std::vector<Eigen::VectorXd> directions;
    for (const auto& pending : round) directions.push_back(pending.direction);
    const int group = options.linf_edges_per_contact;
    std::vector<Ray> rays = solve_rays(scaled, directions, options.ipopt, group);
    // One infeasible or failed block spoils its whole batch: shoot such a batch ray by ray.
    if (rays.size() > 1 && (rays.front().status == LpStatus::infeasible || rays.front().status == LpStatus::failed)) {
      rays.clear();
      for (const auto& direction : directions) rays.push_back(solve_rays(scaled, {direction}, options.ipopt, group).front());
      result.lp_count += static_cast<int>(directions.size());
      for (const auto& ray : rays) {
        result.ipopt_iterations += ray.iterations;
        result.retries += ray.retried ? 1 : 0;
      }
    } else {
      result.lp_count += 1;
      result.ipopt_iterations += rays.front().iterations;
      result.retries += rays.front().retried ? 1 : 0;
    }
    std::vector<Pending> next;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      Ray ray = std::move(rays[k]);
      const Pending& pending = round[k];
      ray.source = pending.source;
      ray.start = pending.start >= 0 ? pending.start : static_cast<int>(result.rays.size());
      ray.primal_distance *= scale;
      ray.dual_distance *= scale;
      ray.distance *= scale;
      if (pending.source == RaySource::descent) ++result.descent_rays; else count_start(pending.source, result);
      const bool lowered = ray.distance < pending.previous - kDescentGain * scale;
      if (lowered && step < options.descent_steps && ray.hit_normal.size() > 0 && std::isfinite(ray.distance) &&
          !near_any(ray.hit_normal, result.rays, next) && (ray.hit_normal - ray.direction).norm() >= kSameDirection) {
        next.push_back({ray.hit_normal, RaySource::descent, ray.start, ray.distance});
      }
      result.rays.push_back(std::move(ray));
    }
    round = std::move(next);
  }
}

// The first rays: the claim's critical directions, then the coordinate axes both ways, then
// seeded random directions, each once.
std::vector<Pending> start_directions(const Claim& claim, Eigen::Index dimension, std::uint64_t seed, int random) {
  std::vector<Pending> starts;
  const auto add = [&](RaySource source, const Eigen::VectorXd& direction) {
    if (direction.size() != dimension || !(direction.norm() > 0.0)) return;
    const Eigen::VectorXd unit = direction.normalized();
    if (!near_any(unit, {}, starts)) starts.push_back({unit, source, -1});
  };
  for (const auto& direction : claim.critical_directions) add(RaySource::critical, direction);
  for (Eigen::Index axis = 0; axis < dimension; ++axis) {
    add(RaySource::axis, Eigen::VectorXd::Unit(dimension, axis));
    add(RaySource::axis, -Eigen::VectorXd::Unit(dimension, axis));
  }
  Rng rng(seed);
  for (int i = 0; i < random; ++i) add(RaySource::random, random_direction(rng, dimension));
  return starts;
}

// The LP estimate from the rays shot: the smallest r(u) (an infeasible ray, -infinity, proves
// the origin outside H: 0), r(u*), failures and the largest primal-dual gap.
void summarise_rays(CheckResult& result) {
  double smallest = kInfinity;
  for (std::size_t i = 0; i < result.rays.size(); ++i) {
    const Ray& ray = result.rays[i];
    if (ray.status == LpStatus::failed) {
      ++result.failed_rays;
      continue;
    }
    if (ray.distance < smallest) {
      smallest = ray.distance;
      result.best_ray = static_cast<int>(i);
    }
    if (std::isfinite(ray.dual_distance) && std::isfinite(ray.primal_distance)) {
      result.largest_gap = std::max(result.largest_gap, (ray.dual_distance - ray.primal_distance) / result.scale);
    }
  }
  if (!result.rays.empty() && result.rays.front().source == RaySource::critical) {
    result.critical_distance = result.rays.front().distance;
  }
  result.lp_q1 = result.best_ray >= 0 ? std::max(0.0, smallest) : 0.0;
}

std::string number(double value) { return fmt::format("{:.10g}", value); }

// The verdict, once the LPs have run.
void judge(CheckResult& result, const CheckOptions& options) {
  const Claim& claim = result.claim;
  const double floor = options.absolute_tolerance * result.scale;
  const bool flat = result.flat();
  result.lp_force_closure = !flat &&
                            (result.closure_status == LpStatus::failed || result.closure_s > result.closure_threshold) &&
                            result.lp_q1 > floor;
  result.disagreement = result.lp_q1 - claim.q1;
  const bool closure_failed = result.closure_status == LpStatus::failed;
  const bool clearly_outside = !closure_failed && result.closure_s < -result.closure_threshold;
  const std::string claimed = claim.source == "kernel" ? "the kernel's Q1" : "the given Q1";

  if (!flat && result.best_ray < 0 && (closure_failed || !result.rays.empty())) {
    result.agrees = false;
    result.verdict = closure_failed ? "inconclusive: Ipopt failed on the force-closure LP and on every ray"
                                    : "inconclusive: Ipopt failed on every ray";
    return;
  }
  if (result.disagreement < -result.tolerance) {
    result.agrees = false;
    if (result.closure_status == LpStatus::skipped) {
      result.verdict = fmt::format("{} {} is too large: {} wrenches in {} dimensions span a flat H, so Q1 = 0",
                                   claimed, number(claim.q1), result.wrench_count, result.wrench_dimension);
    } else if (flat) {
      result.verdict = fmt::format("{} {} is too large: the wrenches span only {} of {} dimensions, so H is flat "
                                   "and Q1 = 0",
                                   claimed, number(claim.q1), result.span_dimension, result.wrench_dimension);
    } else if (clearly_outside || result.best_ray < 0) {
      result.verdict = fmt::format("{} {} is too large: the force-closure LP finds s = {:.3g}, so the origin is "
                                   "outside H (not force closure)",
                                   claimed, number(claim.q1), result.closure_s);
    } else {
      const Ray& best = result.rays[static_cast<std::size_t>(result.best_ray)];
      result.verdict = fmt::format("{} {} is too large: ray {} ({}) leaves H at r = {}, {:.3g} below it "
                                   "(tolerance {:.3g})",
                                   claimed, number(claim.q1), result.best_ray, to_string(best.source),
                                   number(best.distance), -result.disagreement, result.tolerance);
    }
    return;
  }
  if (result.disagreement > result.tolerance) {
    result.agrees = false;
    if (!claim.force_closure) {
      result.verdict = fmt::format("{} says not force closure, but the LPs find the origin inside H: s = {:.3g}, "
                                   "and no ray leaves H before r = {}",
                                   claimed, result.closure_s, number(result.lp_q1));
    } else {
      result.verdict = fmt::format("{} {} is too small: no ray leaves H before r = {} ({:.3g} above it, tolerance "
                                   "{:.3g}); along the critical normal r(u*) = {}",
                                   claimed, number(claim.q1), number(result.lp_q1), result.disagreement,
                                   result.tolerance, number(result.critical_distance));
    }
    return;
  }
  if (claim.force_closure && clearly_outside) {
    result.agrees = false;
    result.verdict = fmt::format("{} says force closure, but the force-closure LP finds s = {:.3g}: the origin is "
                                 "outside H",
                                 claimed, result.closure_s);
    return;
  }
  result.agrees = true;
  result.verdict = fmt::format("the LP estimate {} matches {} {} within {:.3g}", number(result.lp_q1), claimed,
                               number(claim.q1), result.tolerance);
}

}  // namespace

void CheckOptions::validate() const {
  if (random_directions < 0 || random_directions > 100000) {
    throw std::invalid_argument("random directions must be from 0 to 100000, got " + std::to_string(random_directions));
  }
  if (descent_steps < 0 || descent_steps > 100) {
    throw std::invalid_argument("descent steps must be from 0 to 100, got " + std::to_string(descent_steps));
  }
  const std::pair<const char*, double> tolerances[] = {{"relative tolerance", relative_tolerance},
                                                       {"absolute tolerance", absolute_tolerance},
                                                       {"closure tolerance", closure_tolerance}};
  for (const auto& [name, value] : tolerances) {
    if (!(value >= 0.0 && value < 1.0)) {
      throw std::invalid_argument(fmt::format("{} must be in [0, 1), got {}", name, value));
    }
  }
  if (linf_edges_per_contact < 0) {
    throw std::invalid_argument("edges per contact must be >= 0, got " + std::to_string(linf_edges_per_contact));
  }
  ipopt.validate();
}

std::string to_string(RaySource source) {
  switch (source) {
    case RaySource::critical:
      return "critical";
    case RaySource::axis:
      return "axis";
    case RaySource::random:
      return "random";
    case RaySource::descent:
      break;
  }
  return "descent";
}

Claim kernel_claim(const Eigen::MatrixXd& wrenches, Kernel kernel) {
  Claim claim;
  const Quality quality = compute_quality(wrenches, QualityParts::ball_only, kernel, &claim.critical_directions);
  claim.q1 = quality.q1;
  claim.force_closure = quality.force_closure;
  claim.source = "kernel";
  return claim;
}

Claim given_claim(const Eigen::MatrixXd& wrenches, double q1, Kernel kernel) {
  if (!(q1 >= 0.0) || !std::isfinite(q1)) {
    throw std::invalid_argument(fmt::format("--q1 must be a number >= 0, got {}", q1));
  }
  Claim claim = kernel_claim(wrenches, kernel);
  claim.q1 = q1;
  claim.force_closure = q1 > 0.0;
  claim.source = "given";
  return claim;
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

CheckResult check_q1(const Eigen::MatrixXd& wrenches, const Claim& claim, const CheckOptions& options) {
  options.validate();
  const auto started = std::chrono::steady_clock::now();
  CheckResult result;
  result.claim = claim;
  result.scale = largest_norm(wrenches);
  result.wrench_dimension = static_cast<int>(wrenches.rows());
  result.wrench_count = static_cast<int>(wrenches.cols());
  result.tolerance = std::max(options.relative_tolerance * std::abs(claim.q1), options.absolute_tolerance * result.scale);
  result.critical_distance = std::numeric_limits<double>::quiet_NaN();
  result.closure_threshold = options.closure_tolerance * static_cast<double>(wrenches.cols());
  if (!(result.scale > 0.0) || !std::isfinite(result.scale)) {
    // No wrenches, or all zero: H is at most the origin itself, never force closure.
    result.closure_status = LpStatus::infeasible;
    result.closure_s = -kInfinity;
    judge(result, options);
    return result;
  }
  // The LPs see W scaled to unit size, so that Ipopt's absolute tolerances are relative ones.
  const Eigen::MatrixXd scaled = wrenches / result.scale;
  // W in fewer than d dimensions: H is flat (Q1 = 0, see kFlatShare) and no ray is needed. The
  // force-closure LP still tells whether the origin is in H's relative interior, on W expressed in
  // a basis of its span: on W itself its rows depend on each other, and there Ipopt often fails
  // after hundreds of iterations.
  const Eigen::MatrixXd span = linear_span(scaled, kFlatShare * options.absolute_tolerance);
  result.span_dimension = static_cast<int>(span.cols());
  const bool flat = result.flat();
  if (wrenches.cols() <= wrenches.rows()) {
    // At most d points span at most d - 1 dimensions: H is flat, Q1 = 0 with no LP (and Ipopt
    // would refuse the force-closure LP: no more variables than equality rows).
    result.closure_status = LpStatus::skipped;
    result.closure_s = std::numeric_limits<double>::quiet_NaN();
    judge(result, options);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  }
  const ClosureLp closure = solve_closure_lp(flat ? Eigen::MatrixXd(span.transpose() * scaled) : scaled, options.ipopt);
  result.closure_status = closure.status;
  result.closure_s = closure.status == LpStatus::failed ? std::numeric_limits<double>::quiet_NaN() : closure.s;
  result.lp_count = 1;
  result.ipopt_iterations = closure.iterations;
  result.retries = closure.retried ? 1 : 0;

  // No ray is needed when the origin is clearly outside H (most would be infeasible), nor to
  // confirm "not force closure" when s <= 0 (Ipopt's s errs low, so that is the boundary at
  // most). Rays run when the claim says force closure, when s says the origin may be inside, and
  // when the force-closure LP failed: then they alone measure H.
  const bool closure_failed = closure.status == LpStatus::failed;
  const bool rays_needed = !flat && (closure_failed || (closure.s >= -result.closure_threshold &&
                                                         (claim.force_closure || closure.s > 0.0)));
  if (rays_needed) {
    shoot_all(scaled, result.scale, start_directions(claim, wrenches.rows(), options.seed, options.random_directions),
              options, result);
  }
  summarise_rays(result);
  judge(result, options);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace holdfast::check
