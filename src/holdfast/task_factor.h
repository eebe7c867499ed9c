// The task factor (SPEC section 3): for task wrenches t_1 .. t_r, the largest s such that s t_j
// lies in the wrench set for every j: the fixture's safety factor against that task (1/s is the
// contact force needed per unit of task).
//
// The wrench set is the one the force norm bounds, with the forces' bound an inequality:
//   l1    conv(0, W): total normal force at most 1;
//   linf  the Minkowski sum over contacts of conv(0, w_i1 .. w_ik).
// Both hold the origin, so s = 0 always qualifies; r(t) = max { s : s t in the set } is a ray
// cast from the origin. A t outside the set's linear span, or pointing out of the set (the set is
// then not force closure "in that direction"), has r(t) = 0, and so has the factor. A set that is
// not force closure may still resist a task (contacts under a part hold its weight).
//
//   fast  the ray LP  max s : s t = W a, a >= 0, sum a <= 1 (l1) or sum_j a_ij <= 1 per contact
//         (linf), solved exactly by a dense simplex with Bland's rule (the LP has 3 or 6 equality
//         rows and one or m inequality rows), its basic solution recomputed from the original
//         data at the end. It handles sets that are flat or not force closure like any other.
//   hull  the qhull hull of conv(0, W) (l1) or of the (k + 1)^m sums (linf, refused past
//         kMaxSumPoints): r(t) = min over facets with n.t > 0 of offset / n.t. A flat set has no
//         hull: the fast kernel answers for it.
#pragma once

#include "holdfast/contact.h"
#include "holdfast/quality.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace holdfast {

// Reads a task file: one wrench a line, `fx fy tz` (2D) or `fx fy fz tx ty tz` (3D), white space
// or commas between; '#' comments and blank lines skipped. Throws InputError(file, line) for a
// line of another length, a field that is not a finite number, a zero wrench, or a file without
// any wrench.
std::vector<std::vector<double>> read_task_wrenches(const std::string& path);

// Task wrenches given inline, as Python's task=[[fx, fy, tz], ...] arrives: "fx,fy,tz;fx,fy,tz",
// ';' between wrenches. A text of numbers, commas, semicolons and blanks that names no file is
// inline (is_inline_task); its errors name `name` and the wrench's place as the line.
bool is_inline_task(const std::string& text);
std::vector<std::vector<double>> parse_inline_task(const std::string& text, const std::string& name);

struct TaskFactor {
  double factor = 0.0;
  int limiting = -1;  // the task wrench (column) that limits it: the lowest index among ties
};

// A task wrench t as a unit vector, and the ray along t from the ray along that unit: |t| is
// never formed, since its square overflows from components of 1e154 and vanishes below 1e-162,
// and |t| itself overflows near 1e308. Throws std::invalid_argument for a zero t.
struct TaskDirection {
  explicit TaskDirection(const Eigen::VectorXd& task);
  double ray_along_task(double ray_along_unit) const { return ray_along_unit / relative / largest; }
  double largest = 0.0;   // max |t_i|
  double relative = 1.0;  // |t| / largest, in [1, sqrt(6)]
  Eigen::VectorXd unit;
};

// r(t) for one task wrench t (in wrench space: torques already scaled), as described above.
// `edges_per_contact` groups W's columns for linf. The hull kernel throws std::invalid_argument
// for linf sets of more than kMaxSumPoints sums.
double task_ray(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact, const Eigen::VectorXd& task,
                Kernel kernel = Kernel::fast);

// The factor over the columns of `tasks`: min_j r(t_j), ties within 1e-12 relative to the lowest j.
TaskFactor task_factor(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact,
                       const Eigen::MatrixXd& tasks, Kernel kernel = Kernel::fast);

// Sets quality.task_factor and quality.task_wrench when `tasks` has columns.
void add_task_factor(Quality& quality, const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact,
                     const Eigen::MatrixXd& tasks, Kernel kernel);

}  // namespace holdfast
