// Contact wrenches with Coulomb friction cones (SPEC section 2), computed once per model and
// settings and then only gathered for each evaluated contact set.
#pragma once

#include "holdfast/contact.h"

#include <Eigen/Core>

#include <vector>

namespace holdfast {

// The friction-cone edges at a contact with inward unit `normal`, as columns:
//   mu = 0: the normal alone;  2D: n + mu t, n - mu t with t = (-n_y, n_x);
//   3D: n + mu (cos a_j t1 + sin a_j t2), a_j = 2 pi j / k, with t1 from the x axis when
//   |n_x| < 0.9 and from the y axis otherwise, t2 = n x t1.
// With ConeNorm::unit_edge every edge is divided by its length.
Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d& normal, int dimension, const ContactSettings& settings);

// Wrench w = (f, lambda (p - o) x f) of force f at point p: (f_x, f_y, lambda tau_z) in 2D,
// 6 components in 3D.
Eigen::VectorXd wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& point, int dimension,
                       const TorqueFrame& frame);

// The task wrenches of `settings` (its task lines, then its gravity through the frame's centroid)
// in wrench space, as columns: torques scaled by the frame's lambda as the contacts' are.
Eigen::MatrixXd task_wrenches(const ContactSettings& settings, int dimension, const TorqueFrame& frame);

class WrenchTable {
 public:
  WrenchTable(const std::vector<Contact>& contacts, int dimension, const ContactSettings& settings,
              const TorqueFrame& frame);
  // The table of the centre contacts of the model's elements `elements` alone (distinct ids in
  // range): gather() then takes element ids, of these elements only, and gives the columns the
  // table of every element gives, bit for bit. What evaluating a few sets of a scan of a million
  // triangles needs, instead of every element's wrenches. scale() is these elements' largest.
  static WrenchTable of_elements(const Model& model, const std::vector<int>& elements,
                                 const ContactSettings& settings, const TorqueFrame& frame);

  int dimension() const { return dimension_; }               // of the object: 2 or 3
  int wrench_dimension() const { return dimension_ == 2 ? 3 : 6; }
  int edges_per_contact() const { return edges_per_contact_; }
  int contact_count() const { return contact_count_; }
  double scale() const { return scale_; }  // the largest wrench norm
  const ContactSettings& settings() const { return settings_; }
  const TorqueFrame& frame() const { return frame_; }

  // wrench_dimension() x (contact_count() * edges_per_contact()): contact c owns the columns
  // c * edges_per_contact() .. (c + 1) * edges_per_contact() - 1 (the c-th of of_elements()'s
  // elements, not element c, in a table of some elements).
  const Eigen::MatrixXd& wrenches() const { return wrenches_; }
  // task_wrenches(settings(), dimension(), frame()): no columns without a task.
  const Eigen::MatrixXd& tasks() const { return tasks_; }

  // The unit direction of each contact's normal-force wrench (n, lambda (p - o) x n), one column
  // per contact: the swap heuristic compares these to decide which member a new point replaces.
  const Eigen::MatrixXd& normal_wrench_directions() const { return normal_directions_; }

  // The wrenches of `contacts` (element ids in a table of some elements), side by side, into
  // `out` (resized as needed).
  void gather(const std::vector<int>& contacts, Eigen::MatrixXd& out) const;

 private:
  int dimension_;
  int edges_per_contact_;
  int contact_count_;
  ContactSettings settings_;
  TorqueFrame frame_;
  Eigen::MatrixXd wrenches_;
  Eigen::MatrixXd normal_directions_;
  Eigen::MatrixXd tasks_;
  double scale_ = 0.0;
  std::vector<int> column_of_element_;  // of_elements(): element id -> contact (-1: not in it); else empty
};

}  // namespace holdfast
