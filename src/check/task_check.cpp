#include "check/task_check.h"

#include "check/lp_check.h"

#include <holdfast/task_factor.h>

#include <algorithm>
#include <cmath>

namespace holdfast::check {

TaskCheck check_task_factor(const Eigen::MatrixXd& wrenches, const Eigen::MatrixXd& tasks, double claimed_factor,
                            int linf_edges_per_contact, const IpoptSettings& settings) {
  TaskCheck check;
  check.claimed_factor = claimed_factor;
  Eigen::MatrixXd points = wrenches;
  if (linf_edges_per_contact == 0) {  // sum a <= 1: a zero column carries the slack
    points.resize(wrenches.rows(), wrenches.cols() + 1);
    points.leftCols(wrenches.cols()) = wrenches;
    points.col(wrenches.cols()).setZero();
  }
  std::vector<Eigen::VectorXd> directions;
  std::vector<TaskDirection> units;
  for (Eigen::Index j = 0; j < tasks.cols(); ++j) {
    units.emplace_back(tasks.col(j));
    directions.push_back(units.back().unit);
  }
  const std::vector<Ray> rays = directions.empty() ? std::vector<Ray>{}
                                                   : shoot_rays(points, directions, settings, linf_edges_per_contact);
  if (!rays.empty() && rays.front().status == LpStatus::cancelled) {  // one batch: every ray was stopped
    check.cancelled = true;
    return check;
  }
  const double scale = wrenches.size() ? std::sqrt(wrenches.colwise().squaredNorm().maxCoeff()) : 0.0;
  double floor = 0.0;
  for (std::size_t j = 0; j < rays.size(); ++j) {
    // The LP shoots along t / |t|: r(t) is its distance over |t|.
    const double ray = units[j].ray_along_task(std::max(0.0, rays[j].distance));
    check.rays.push_back(ray);
    check.statuses.push_back(rays[j].status);
    if (check.lp_wrench < 0 || ray < check.lp_factor - 1e-12 * check.lp_factor) {
      check.lp_factor = ray;
      check.lp_wrench = static_cast<int>(j);
    }
    floor = std::max(floor, units[j].ray_along_task(1e-8 * scale));
  }
  check.disagreement = check.lp_factor - claimed_factor;
  check.tolerance = std::max(1e-7 * claimed_factor, floor);
  check.agrees = std::abs(check.disagreement) <= check.tolerance;
  return check;
}

}  // namespace holdfast::check
