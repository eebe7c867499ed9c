// An independent check of the task factor (task_factor.h) by linear programming: one ray LP per
// task wrench t (Ipopt, shoot_rays of lp_check.h), sharing nothing with the kernel's simplex or
// hull but the wrenches:  r(t) = max s : s t = W a, a >= 0, sum a <= 1 (l1: the ray LP on W with
// a zero column, whose weight takes the slack) or sum_j a_ij <= 1 per contact (linf).
#pragma once

#include "check/linear_program.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace holdfast::check {

struct TaskCheck {
  std::vector<double> rays;   // r(t_j) by the LP (its dual value: an upper bound), per task wrench
  std::vector<LpStatus> statuses;
  double lp_factor = 0.0;     // min_j r(t_j)
  int lp_wrench = -1;         // its j (lowest among ties within 1e-12 relative)
  double claimed_factor = 0.0;
  double disagreement = 0.0;  // lp_factor - claimed_factor
  // max(1e-7 * claimed, 1e-8 * the largest wrench norm / |t|): Ipopt's dual bound on a ray that
  // leaves a flat set at once lands up to ~1e-9 of the scale above 0 (measured in the tests).
  double tolerance = 0.0;
  bool agrees = false;
  bool cancelled = false;     // settings.cancel stopped the LP: nothing above is measured, and it does not agree
};

// `tasks` in wrench space (torques scaled), as columns; `linf_edges_per_contact` as in
// CheckOptions (0: l1).
TaskCheck check_task_factor(const Eigen::MatrixXd& wrenches, const Eigen::MatrixXd& tasks, double claimed_factor,
                            int linf_edges_per_contact = 0, const IpoptSettings& settings = {});

}  // namespace holdfast::check
