// An independent check of Q1 by linear programming (Ipopt), sharing nothing with the quality
// kernel but the wrenches: no hull, no nearest point.
//
// W is d x n (d = 3 for 2D objects, 6 for 3D ones), H = conv(W). Two LPs over convex weights a:
//
//   force closure   max s   subject to  sum a_i w_i = 0,  sum a_i = 1,  a_i >= s.
//                   s > 0 exactly when the origin is inside H, strictly inside when W spans R^d;
//                   s < 0 when it is outside; infeasible when it is not even in W's affine hull.
//   ray shooting    r(u) = max t  subject to  t u = sum a_i w_i,  sum a_i = 1,  a_i >= 0,
//                   for a unit direction u: how far the ray from the origin along u stays in H.
//
// With the origin inside H, r(u) >= Q1 for every u, with equality along the normal of the
// nearest facet. So the check shoots rays along the kernel's critical directions (the normals
// of the facets nearest the origin), the coordinate axes and seeded random directions, and the
// LP estimate of Q1 is the smallest r(u) found. From each start it also walks downhill: the LP's
// dual solution y (y.u = 1, y.w_i <= r(u)) is the normal of the supporting plane the ray hit, and
// the ray along that normal n = y/|y| has r(n) <= max_i n.w_i <= r(u), so repeating the shot
// along the new normal reaches a facet whose foot point lies in it, without the kernel's help.
//
// A W that does not span R^d (a flat H) is not force closure even when s > 0. Its singular
// values tell (no ball wider than the smallest fits in H): the check then shoots no ray, its LP
// estimate of Q1 is 0, and s is found on W in a basis of its span, where the LP's rows are
// independent (on W itself Ipopt often fails on them, after hundreds of iterations).
#pragma once

#include "check/linear_program.h"

#include <holdfast/quality.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace holdfast::check {

struct CheckOptions {
  int random_directions = 64;   // seeded random starts for the rays
  int descent_steps = 4;        // rounds of shots along the hit planes' normals after the starts
  std::uint64_t seed = 1;       // of the random directions
  // Allowed |LP estimate - claimed Q1|: max(relative * claimed, absolute * the largest wrench
  // norm). The LP estimate lands within 1e-11 relative of the kernel's Q1 on every set measured
  // (README, "LP check"), so 1e-7, the project's goal, leaves a wide margin. The absolute floor
  // covers claims of 0 and origins on H's boundary, where Ipopt's own bounds err by ~1e-13.
  double relative_tolerance = 1e-7;
  double absolute_tolerance = 1e-10;
  // Per wrench: the force-closure LP's s (a weight, at most 1/n) counts as positive above
  // closure_tolerance * n and negative below minus that; between, the origin is on H's boundary
  // within the LP's accuracy. Ipopt's s lands about 5e-14 * n below the optimum (README).
  double closure_tolerance = 1e-12;
  IpoptSettings ipopt;
  // > 0: the L-infinity check (each contact's normal force at most 1, H the Minkowski sum of the
  // contacts' conv(0, w_c1 .. w_ck)), W's columns grouped by contact, this many each: the ray
  // LP's convexity row becomes one row per contact, sum_j a_cj <= 1. The force-closure LP is the
  // same (H's cone is W's either way).
  int linf_edges_per_contact = 0;

  void validate() const;  // throws std::invalid_argument naming the bad value
};

// What is being checked: Q1 with the force-closure verdict, and the directions to shoot first.
struct Claim {
  double q1 = 0.0;
  bool force_closure = false;
  Directions critical_directions;  // nearest facet normal first (see compute_quality)
  std::string source = "kernel";   // "kernel", or "given" for a value computed elsewhere
};

// The kernel's claim for W: compute_quality(W, ball only, kernel) with its critical directions.
Claim kernel_claim(const Eigen::MatrixXd& wrenches, Kernel kernel = Kernel::fast);
// A value computed elsewhere (another tool, an old report), with the kernel's critical
// directions still used to find the nearest facet. Throws std::invalid_argument unless q1 is
// a finite number >= 0.
Claim given_claim(const Eigen::MatrixXd& wrenches, double q1, Kernel kernel = Kernel::fast);

enum class RaySource { critical, axis, random, descent };
std::string to_string(RaySource source);

struct Ray {
  RaySource source = RaySource::random;
  int start = 0;                   // index in CheckResult::rays of its start (its own for a start)
  Eigen::VectorXd direction;       // unit
  LpStatus status = LpStatus::failed;
  // r(u) read from both sides of the LP. The dual of the ray LP is  min z  subject to  y.u = 1,
  // y.w_i <= z;  Ipopt's multipliers give y, and z = max_i y.w_i / y.u makes it exactly
  // feasible, so dual_distance >= r(u) whatever Ipopt's accuracy (the point r(u) u of H has
  // y.(r(u) u) <= max_i y.w_i), with equality at the optimum. The primal t lands slightly below
  // r(u): the interior-point weights of wrenches off the hit face stay a little above zero.
  double primal_distance = 0.0;    // t; -infinity when the ray's line misses H (infeasible)
  double dual_distance = 0.0;      // z; +infinity without a usable y
  // r(u) as the check uses it: the dual value when there is one (more accurate, and an upper
  // bound on Q1 by construction), else the primal one.
  double distance = 0.0;
  Eigen::VectorXd hit_normal;      // unit outward normal of the plane the ray hit (empty if none)
  int iterations = 0;
  bool retried = false;            // its batch failed and was solved again (see `retries`)
};

struct CheckResult {
  Claim claim;
  int wrench_dimension = 0, wrench_count = 0;  // W is wrench_dimension x wrench_count
  double scale = 0.0;              // largest wrench norm (the LPs run on W / scale)
  int span_dimension = 0;          // dimension of W's linear span (see flat())
  double tolerance = 0.0;          // the allowed |disagreement|
  // The force-closure LP: skipped when W has at most d columns (H is then flat: Q1 = 0); on W
  // expressed in a basis of its span when that is smaller than the space.
  LpStatus closure_status = LpStatus::failed;
  double closure_s = 0.0;          // -infinity when infeasible, NaN when skipped or failed
  double closure_threshold = 0.0;  // closure_tolerance * n: |s| below it is "on the boundary"
  // The rays in the order shot: the starts (critical, axis, random), then each round of descent.
  std::vector<Ray> rays;
  int critical_rays = 0, axis_rays = 0, random_rays = 0, descent_rays = 0, failed_rays = 0;
  int best_ray = -1;               // index of the smallest r(u); -1 when no ray was shot
  double critical_distance = 0.0;  // r(u*) along the first critical direction; NaN when none
  double lp_q1 = 0.0;              // the LP estimate: max(0, smallest r(u)); 0 when no ray was needed
  bool lp_force_closure = false;   // s > closure_threshold (or the LP failed) and lp_q1 > the floor
  double disagreement = 0.0;       // lp_q1 - claim.q1 (> 0: claim too small; < 0: too large)
  double largest_gap = 0.0;        // max over rays of (dual - primal distance) / scale
  int lp_count = 0;                // Ipopt solves (a batch of rays is one), retries not counted
  int retries = 0;                 // solves that failed and were tried again: with the other
                                   // algorithm (Mehrotra's or not), then at 1000 x the tolerance
  long long ipopt_iterations = 0;
  double seconds = 0.0;
  // options.ipopt.cancel stopped an LP: the check is unfinished (the rays of the round it stopped
  // in dropped), it does not agree, lp_q1 and disagreement are NaN, and its verdict reads
  // "interrupted: " and how far the LPs got.
  bool cancelled = false;
  bool agrees = false;
  std::string verdict;             // one sentence: why it agrees or not

  // W spans fewer dimensions than its space: H is flat (Q1 = 0) and no ray is shot.
  bool flat() const { return span_dimension < wrench_dimension; }
};

// How far a cancelled check's LPs got (its verdict is "interrupted: " and this).
std::string interrupted_progress(const CheckResult& result);

// Checks `claim` against the LPs on `wrenches` (d x n columns); options.ipopt.cancel stops it
// (CheckResult::cancelled).
CheckResult check_q1(const Eigen::MatrixXd& wrenches, const Claim& claim, const CheckOptions& options = {});

// The two LPs on their own, for tests and other callers; wrenches are used as given.
struct ClosureLp {
  LpStatus status = LpStatus::failed;
  double s = 0.0;  // -infinity when infeasible
  int iterations = 0;
  bool retried = false;  // failed once and was tried again (see CheckResult::retries)
};
ClosureLp solve_closure_lp(const Eigen::MatrixXd& wrenches, const IpoptSettings& settings = {});
// `linf_edges_per_contact` as in CheckOptions (0: L1).
Ray shoot_ray(const Eigen::MatrixXd& wrenches, const Eigen::VectorXd& direction,
              const IpoptSettings& settings = {}, int linf_edges_per_contact = 0);
// Several rays in one Ipopt solve (an LP of independent blocks, one per direction): the same
// optima, at a fraction of the cost of one solve each. One infeasible ray makes every ray of
// the batch infeasible.
std::vector<Ray> shoot_rays(const Eigen::MatrixXd& wrenches, const std::vector<Eigen::VectorXd>& directions,
                            const IpoptSettings& settings = {}, int linf_edges_per_contact = 0);

}  // namespace holdfast::check
