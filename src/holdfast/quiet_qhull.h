// qhull run on the columns of a matrix with its messages kept off standard output and error
// (qhull prints warnings and errors there by default): one place for the kernel and the tests.
#pragma once

#include <Eigen/Core>

#include <libqhullcpp/Qhull.h>

#include <sstream>

namespace holdfast {

class QuietQhull {
 public:
  // Throws orgQhull::QhullError as runQhull does (a flat or too small set, say).
  QuietQhull(const Eigen::MatrixXd& points, const char* options) {
    qhull_.setErrorStream(&quiet_);
    qhull_.setOutputStream(&quiet_);
    qhull_.runQhull("", static_cast<int>(points.rows()), static_cast<int>(points.cols()), points.data(), options);
  }
  QuietQhull(const QuietQhull&) = delete;
  QuietQhull& operator=(const QuietQhull&) = delete;

  orgQhull::Qhull& qhull() { return qhull_; }

 private:
  std::ostringstream quiet_;  // declared first: it outlives the qhull that writes to it
  orgQhull::Qhull qhull_;
};

}  // namespace holdfast
