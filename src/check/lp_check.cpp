#include "check/lp_check.h"

#include "check/ray_lp.h"

#include <holdfast/name_table.h>
#include <holdfast/random.h>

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
// for the rays whose descent lowered r(u). Each round is one batched LP. A cancelled solve ends
// it: that round is dropped, rays and counts (result.cancelled says so).
void shoot_all(const Eigen::MatrixXd& scaled, double scale, std::vector<Pending> round, const CheckOptions& options,
               CheckResult& result) {
  for (int step = 0; step <= options.descent_steps && !round.empty(); ++step) {
    std::vector<Eigen::VectorXd> directions;
    for (const auto& pending : round) directions.push_back(pending.direction);
    const int group = options.linf_edges_per_contact;
    const auto cancelled = [&result](const Ray& ray) { return result.cancelled = ray.status == LpStatus::cancelled; };
    std::vector<Ray> rays = solve_rays(scaled, directions, options.ipopt, group);
    if (cancelled(rays.front())) return;
    // One infeasible or failed block spoils its whole batch: shoot such a batch ray by ray.
    if (rays.size() > 1 && (rays.front().status == LpStatus::infeasible || rays.front().status == LpStatus::failed)) {
      rays.clear();
      for (const auto& direction : directions) {
        rays.push_back(solve_rays(scaled, {direction}, options.ipopt, group).front());
        if (cancelled(rays.back())) return;
      }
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

}  // namespace

std::string interrupted_progress(const CheckResult& result) {
  if (result.closure_status == LpStatus::cancelled) {
    return "Ipopt was still on the force-closure LP, and no ray was shot";
  }
  const std::string closure = result.closure_status == LpStatus::failed
                                  ? "Ipopt failed on the force-closure LP"
                                  : fmt::format("the force-closure LP found s = {:.3g}", result.closure_s);
  if (result.rays.empty()) return fmt::format("{}; the first rays had not finished", closure);
  if (result.best_ray < 0) {
    return fmt::format("{}; {} rays were shot before the stop, Ipopt failed on each", closure,
                       result.rays.size());
  }
  return fmt::format("{}; {} rays were shot before the stop, and the smallest r(u) so far, {}, only "
                     "bounds Q1 from above",
                     closure, result.rays.size(), number(result.rays[static_cast<std::size_t>(result.best_ray)].distance));
}

namespace {

// The verdict, once the LPs have run.
void judge(CheckResult& result, const CheckOptions& options) {
  if (result.cancelled) {
    // No estimate, so no disagreement either (JSON null).
    result.agrees = false;
    result.lp_q1 = result.disagreement = std::numeric_limits<double>::quiet_NaN();
    result.verdict = "interrupted: " + interrupted_progress(result);
    return;
  }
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
  static const NameTable<RaySource> names("ray source", {{RaySource::critical, "critical"},
                                                         {RaySource::axis, "axis"},
                                                         {RaySource::random, "random"},
                                                         {RaySource::descent, "descent"}});
  return names.to_string(source);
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
  result.cancelled = closure.status == LpStatus::cancelled;
  result.closure_s = closure.status == LpStatus::failed || result.cancelled ? std::numeric_limits<double>::quiet_NaN()
                                                                             : closure.s;
  result.lp_count = 1;
  result.ipopt_iterations = closure.iterations;
  result.retries = closure.retried ? 1 : 0;

  // No ray is needed when the origin is clearly outside H (most would be infeasible), nor to
  // confirm "not force closure" when s <= 0 (Ipopt's s errs low, so that is the boundary at
  // most). Rays run when the claim says force closure, when s says the origin may be inside, and
  // when the force-closure LP failed: then they alone measure H.
  const bool closure_failed = closure.status == LpStatus::failed;
  const bool rays_needed = !flat && !result.cancelled && (closure_failed || (closure.s >= -result.closure_threshold &&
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
