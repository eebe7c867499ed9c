// The quality measures under the L-infinity force norm (SPEC section 3, Force norm): each
// contact's normal force is at most 1, so the wrench set is the Minkowski sum S over contacts of
// conv(0, w_i1 .. w_ik), with support function h(u) = sum_i max(0, max_j u.w_ij).
//
//   Q1         min over unit u of h(u) when the set is force closure, else 0. The fast kernel
//              finds it by the inner polytope's support-point iteration on S (inner_polytope.h);
//              the hull kernel from the hull of the sums of one point per contact from
//              {0, w_i1 .. w_ik}, (k + 1)^m of them, refused past kMaxSumPoints.
//   Q2, Q3     the volume of S and Q1 / Q2, from that hull: only for sets of at most
//              kMaxSumPoints sums (volume_computed is false otherwise).
//   signed Q1  Q1 for a force-closure set; otherwise the L1 signed Q1 (minus the distance from
//              the origin to conv(W)), which ranks such sets: S always holds the origin, so its
//              own support function cannot tell how far a set is from force closure.
//   force closure: the same verdict as L1 (S and conv(W) span the same cone).
#pragma once

#include "holdfast/contact.h"
#include "holdfast/quality.h"

#include <Eigen/Core>

#include <stdexcept>

namespace holdfast {

// The largest number of sums whose hull is built: 9^4 (4 contacts of 8 edges in 3D), 3^8 (8
// contacts of a 2D model). The README's "Speed" gives the hull's time against m.
constexpr long long kMaxSumPoints = 6561;

// (edges_per_contact + 1)^contacts, saturated at kMaxSumPoints + 1.
long long sum_point_count(int contacts, int edges_per_contact);

// The sum over contacts of their longest edge wrench: no point of the sum is longer (the scale
// inner_sum_ball takes).
double sum_scale(const Eigen::MatrixXd& wrenches, int edges_per_contact);

// The sums of one point per contact from {0, w_i1 .. w_ik}, as columns. Throws
// std::invalid_argument naming the count when there are more than kMaxSumPoints.
Eigen::MatrixXd sum_points(const Eigen::MatrixXd& wrenches, int edges_per_contact);

// A force-closure set whose Q1 under linf the fast kernel cannot evaluate: a nearly flat set (held
// almost by friction alone, at mu 1e-5 and below) of more than kMaxSumPoints sums, on which both
// of its iterations meet degenerate geometry. Input beyond the kernel: evaluating it is refused
// by name (exit 2, ValueError), and a search ranks it below every set that resists
// (Problem::evaluate) and goes on.
class UnevaluableSet : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The measures of the columns of `wrenches` (grouped by contact, `edges_per_contact` each)
// under the L-infinity norm; `directions` as compute_quality gives them, for S. The hull kernel
// throws std::invalid_argument for sets of more than kMaxSumPoints sums; the fast kernel throws
// UnevaluableSet as said there.
Quality compute_linf_quality(const Eigen::MatrixXd& wrenches, int edges_per_contact,
                             QualityParts parts = QualityParts::all, Kernel kernel = Kernel::fast,
                             Directions* directions = nullptr);

// compute_quality under `norm`.
Quality compute_quality(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact, QualityParts parts,
                        Kernel kernel, Directions* directions = nullptr);

}  // namespace holdfast
