#include "holdfast/support_bound.h"

#include <algorithm>
#include <limits>

namespace holdfast {

void SupportBounds::set_directions(const Directions& directions) {
  directions_.resize(table_.wrench_dimension(), static_cast<Eigen::Index>(directions.size()));
  for (std::size_t k = 0; k < directions.size(); ++k) directions_.col(static_cast<Eigen::Index>(k)) = directions[k];
}

void SupportBounds::contact_supports(int contact, Eigen::VectorXd& out) const {
  ++bound_evaluations_;
  const int edges = table_.edges_per_contact();
  products_.noalias() = directions_.transpose() * table_.wrenches().middleCols(static_cast<Eigen::Index>(contact) * edges, edges);
  out = products_.rowwise().maxCoeff();
}

void SupportBounds::contact_supports(const std::vector<int>& contacts, Eigen::MatrixXd& out) const {
  out.resize(directions_.cols(), static_cast<Eigen::Index>(contacts.size()));
  Eigen::VectorXd column;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    contact_supports(contacts[i], column);
    out.col(static_cast<Eigen::Index>(i)) = column;
  }
}

double support_bound(const Eigen::MatrixXd& member_supports, int left_out, const Eigen::VectorXd* added,
                     ForceNorm norm) {
  double bound = std::numeric_limits<double>::infinity();
  if (norm == ForceNorm::linf) {
    for (Eigen::Index k = 0; k < member_supports.rows(); ++k) {
      double height = added ? std::max(0.0, (*added)(k)) : 0.0;
      for (Eigen::Index c = 0; c < member_supports.cols(); ++c) {
        if (c != left_out) height += std::max(0.0, member_supports(k, c));
      }
      bound = std::min(bound, height);
    }
    return bound;
  }
  for (Eigen::Index k = 0; k < member_supports.rows(); ++k) {
    double height = added ? (*added)(k) : -std::numeric_limits<double>::infinity();
    for (Eigen::Index c = 0; c < member_supports.cols(); ++c) {
      if (c != left_out) height = std::max(height, member_supports(k, c));
    }
    bound = std::min(bound, height);
  }
  return bound;
}

}  // namespace holdfast
