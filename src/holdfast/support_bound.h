// Upper bounds on a set's signed Q1 without evaluating it, for pruning searches.
//
// Signed Q1 = min over unit u of h(u), with h(u) = max over the set's wrenches of u.w, and the
// support value of a union is the largest of its members'. So for stored unit directions U,
//   signed Q1(T) <= min over u in U of max over contacts c in T of h_c(u),
// where h_c(u) is the support value of contact c's cone edges alone. A set whose bound cannot
// beat the best so far (Problem::may_beat) needs no exact evaluation. Under the L-infinity force
// norm the support of the Minkowski sum is the sum of the members' (each at least 0), so
//   Q1(T) <= min over u in U of sum over c in T of max(0, h_c(u)),
// the exact support value along u: leaving member i out and putting j in is h_T - h_i + h_j. The bound never decides
// for a set: it only rules sets out, so a pruned search chooses what the plain one does.
#pragma once

#include "holdfast/quality.h"
#include "holdfast/wrench.h"

#include <Eigen/Core>

#include <vector>

namespace holdfast {

class SupportBounds {
 public:
  explicit SupportBounds(const WrenchTable& table) : table_(table) {}

  // Replaces the stored directions (unit vectors of the wrench space).
  void set_directions(const Directions& directions);
  int direction_count() const { return static_cast<int>(directions_.cols()); }
  const Eigen::MatrixXd& directions() const { return directions_; }

  // h_c(u_k) for every stored direction k, into `out` (resized). Counted as one bound evaluation.
  void contact_supports(int contact, Eigen::VectorXd& out) const;
  // The same for many contacts at once: column i of `out` holds contact `contacts[i]`'s values.
  void contact_supports(const std::vector<int>& contacts, Eigen::MatrixXd& out) const;

  long long bound_evaluations() const { return bound_evaluations_; }

 private:
  const WrenchTable& table_;
  Eigen::MatrixXd directions_;  // one unit direction per column
  mutable Eigen::MatrixXd products_;
  mutable long long bound_evaluations_ = 0;
};

// The bound of a set from its members' support values (one column per member, one row per
// direction): min over rows of the max over columns, with member `left_out` (if >= 0) left out
// and the column `added` (if non-null) put in.
// Under ForceNorm::linf, the sum over columns of the values clamped at 0 instead of the max.
double support_bound(const Eigen::MatrixXd& member_supports, int left_out, const Eigen::VectorXd* added,
                     ForceNorm norm = ForceNorm::l1);

}  // namespace holdfast
