// The LPs of the check through Ipopt: the ray LP r(u) = max t (batched, several directions in
// one solve), its dual bounds, and the force-closure LP; each retried on Ipopt's failures. The
// descent over rays and the verdict are lp_check.cpp's.
#pragma once

#include "check/lp_check.h"

#include <Eigen/Core>

#include <vector>

namespace holdfast::check {

// Ray k for each unit direction k, from one batched LP of `wrenches` (scaled as they are given);
// `group` > 0: L-infinity with that many edges per contact.
std::vector<Ray> solve_rays(const Eigen::MatrixXd& wrenches, const std::vector<Eigen::VectorXd>& directions,
                            const IpoptSettings& settings, int group);

}  // namespace holdfast::check
