#include "holdfast/wrench.h"

#include "holdfast/text_parsing.h"

#include <Eigen/Geometry>

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace holdfast {

Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d& normal, int dimension, const ContactSettings& settings) {
  const double mu = settings.mu;
  if (mu == 0.0) return normal;
  Eigen::Matrix3Xd edges;
  if (dimension == 2) {
    const Eigen::Vector3d t(-normal.y(), normal.x(), 0.0);
    edges.resize(3, 2);
    edges.col(0) = normal + mu * t;
    edges.col(1) = normal - mu * t;
  } else {
    // A threshold, not an arg-min over components, so the basis cannot flip with rounding.
    const Eigen::Vector3d axis = std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = (axis - axis.dot(normal) * normal).normalized();
    const Eigen::Vector3d t2 = normal.cross(t1);
    const int k = settings.cone_edges;
    edges.resize(3, k);
    for (int j = 0; j < k; ++j) {
      const double a = 2.0 * M_PI * j / k;
      edges.col(j) = normal + mu * (std::cos(a) * t1 + std::sin(a) * t2);
    }
  }
  if (settings.cone_norm == ConeNorm::unit_edge) {
    for (Eigen::Index j = 0; j < edges.cols(); ++j) edges.col(j) /= edges.col(j).norm();
  }
  return edges;
}

Eigen::VectorXd wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& point, int dimension,
                       const TorqueFrame& frame) {
  const Eigen::Vector3d arm = point - frame.origin;
  if (dimension == 2) {
    Eigen::VectorXd w(3);
    w << force.x(), force.y(), frame.lambda * (arm.x() * force.y() - arm.y() * force.x());
    return w;
  }
  Eigen::VectorXd w(6);
  w << force, frame.lambda * arm.cross(force);
  return w;
}

WrenchTable::WrenchTable(const std::vector<Contact>& contacts, int dimension, const ContactSettings& settings,
                         const TorqueFrame& frame)
    : dimension_(dimension),
      edges_per_contact_(settings.mu == 0.0 ? 1 : (dimension == 2 ? 2 : settings.cone_edges)),
      contact_count_(static_cast<int>(contacts.size())),
      settings_(settings),
      frame_(frame) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("dimension must be 2 or 3");
  settings.validate();
  const int d = wrench_dimension();
  wrenches_.resize(d, static_cast<Eigen::Index>(contact_count_) * edges_per_contact_);
  normal_directions_.resize(d, contact_count_);
  for (int c = 0; c < contact_count_; ++c) {
    const Eigen::Matrix3Xd edges = cone_edges(contacts[c].normal, dimension, settings);
    for (int j = 0; j < edges_per_contact_; ++j) {
      wrenches_.col(static_cast<Eigen::Index>(c) * edges_per_contact_ + j) =
          wrench(edges.col(j), contacts[c].point, dimension, frame);
    }
    normal_directions_.col(c) = wrench(contacts[c].normal, contacts[c].point, dimension, frame).normalized();
  }
  tasks_ = task_wrenches(settings, dimension, frame);
  for (Eigen::Index j = 0; j < tasks_.cols(); ++j) {
    // The factor is about the contact wrenches' size (at most 1e50, below) over the task's: keep
    // it far from overflow, and the task's torque, scaled by lambda, finite.
    const double largest = tasks_.col(j).cwiseAbs().maxCoeff();
    if (largest >= 1e-250 && std::isfinite(largest)) continue;
    const bool weight = settings.gravity && j == tasks_.cols() - 1;
    throw std::invalid_argument((weight ? std::string("--gravity") : "--task, wrench " + std::to_string(j + 1)) +
                                ": too " + (largest < 1e-250 ? "small" : "large") +
                                " to compute with (largest component " + format_number(largest) +
                                " once torques are scaled by lambda; from 1e-250 up and finite): give it in other units");
  }
  scale_ = wrenches_.size() ? std::sqrt(wrenches_.colwise().squaredNorm().maxCoeff()) : 0.0;
  // The hull takes products of up to six components: keep them far from overflow.
  const double largest = wrenches_.size() ? wrenches_.cwiseAbs().maxCoeff() : 0.0;
  if (!(largest <= 1e50) || !normal_directions_.allFinite()) {
    throw std::invalid_argument("the contact wrenches are too large to compute with (largest component " +
                                format_number(largest) + ", at most 1e50): lower lambda");
  }
}

Eigen::MatrixXd task_wrenches(const ContactSettings& settings, int dimension, const TorqueFrame& frame) {
  const int d = dimension == 2 ? 3 : 6;
  const Eigen::Index count = static_cast<Eigen::Index>(settings.task.size()) + (settings.gravity ? 1 : 0);
  Eigen::MatrixXd tasks(d, count);
  for (std::size_t j = 0; j < settings.task.size(); ++j) {
    const auto& line = settings.task[j];
    if (static_cast<int>(line.size()) != d) throw std::invalid_argument("a task wrench of the wrong dimension");
    for (int i = 0; i < d; ++i) tasks(i, static_cast<Eigen::Index>(j)) = line[i] * (i < dimension ? 1.0 : frame.lambda);
  }
  if (settings.gravity) tasks.col(count - 1) = wrench(*settings.gravity, frame.centroid, dimension, frame);
  return tasks;
}

WrenchTable WrenchTable::of_elements(const Model& model, const std::vector<int>& elements,
                                     const ContactSettings& settings, const TorqueFrame& frame) {
  WrenchTable table(element_contacts(model, elements), model.dimension(), settings, frame);
  table.column_of_element_.assign(static_cast<std::size_t>(model.element_count()), -1);
  for (std::size_t c = 0; c < elements.size(); ++c) table.column_of_element_[elements[c]] = static_cast<int>(c);
  return table;
}

void WrenchTable::gather(const std::vector<int>& contacts, Eigen::MatrixXd& out) const {
  const int k = edges_per_contact_;
  out.resize(wrenches_.rows(), static_cast<Eigen::Index>(contacts.size()) * k);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    assert(column_of_element_.empty() || static_cast<std::size_t>(contacts[i]) < column_of_element_.size());
    const int contact = column_of_element_.empty() ? contacts[i] : column_of_element_[contacts[i]];
    assert(contact >= 0 && contact < contact_count_);
    out.middleCols(static_cast<Eigen::Index>(i) * k, k) = wrenches_.middleCols(static_cast<Eigen::Index>(contact) * k, k);
  }
}

}  // namespace holdfast
