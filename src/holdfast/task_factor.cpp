#include "holdfast/task_factor.h"

#include "holdfast/errors.h"
#include "holdfast/linf_quality.h"
#include "holdfast/quiet_qhull.h"
#include "holdfast/text_parsing.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace holdfast {

namespace {

// The wrenches of `in`, one a line, named `name` in the errors.
std::vector<std::vector<double>> read_task_lines(std::istream& in, const std::string& name) {
  LineReader reader(in, name);
  std::vector<std::vector<double>> wrenches;
  std::string line;
  std::size_t width = 0;
  while (reader.next(line)) {
    const long number = reader.line_number();
    const auto fields = split_fields(line, /*commas_separate=*/true);
    if (fields.size() != 3 && fields.size() != 6) {
      throw InputError(name, number,
                       "expected a wrench 'fx fy tz' (2D) or 'fx fy fz tx ty tz' (3D), found " +
                           std::to_string(fields.size()) + " fields");
    }
    if (width != 0 && fields.size() != width) {
      throw InputError(name, number,
                       std::to_string(fields.size()) + " fields where the lines before have " + std::to_string(width));
    }
    width = fields.size();
    std::vector<double> wrench;
    bool zero = true;
    for (const auto& field : fields) {
      wrench.push_back(parse_number(field, name, number, "task wrench component"));
      zero = zero && wrench.back() == 0.0;
    }
    if (zero) throw InputError(name, number, "a zero wrench: every factor would scale it");
    wrenches.push_back(std::move(wrench));
  }
  if (wrenches.empty()) throw InputError(name, 0, "no task wrench in the file");
  return wrenches;
}

}  // namespace

std::vector<std::vector<double>> read_task_wrenches(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError::cannot_open(path, "is a folder, not a task file");
  std::ifstream in(path);
  if (!in) throw InputError::cannot_open(path, "cannot open the task file");
  return read_task_lines(in, path);
}

bool is_inline_task(const std::string& text) {
  if (text.find_first_of("0123456789") == std::string::npos) return false;
  if (text.find_first_not_of(std::string("0123456789eE+-., \t") + kRowSeparator) != std::string::npos) return false;
  std::error_code ignored;
  return !std::filesystem::exists(text, ignored);
}

std::vector<std::vector<double>> parse_inline_task(const std::string& text, const std::string& name) {
  std::string lines = text;
  std::replace(lines.begin(), lines.end(), kRowSeparator, '\n');
  std::istringstream in(lines);
  return read_task_lines(in, name);
}

TaskDirection::TaskDirection(const Eigen::VectorXd& task) : largest(task.cwiseAbs().maxCoeff()) {
  if (!(largest > 0.0)) throw std::invalid_argument("task factor: a zero task wrench");
  unit = task / largest;
  relative = unit.norm();
  unit /= relative;
}

namespace {

// Tableau entries below this (the LP runs on W / its scale and a unit task) are zeros.
constexpr double kPivot = 1e-11;
// Reduced costs above minus this are not improving.
constexpr double kCost = 1e-13;
// Facets whose normal makes n.t below this fraction of |t| are parallel to the ray.
constexpr double kParallel = 1e-12;

// max s : s t = W a, G a <= 1, a >= 0, s >= 0, with W and t as given (scaled by the caller).
// `group` gives the inequality row of each column of W (one row for l1, one per contact for
// linf). Dense tableau, Bland's rule; the equality rows start with artificial variables at
// zero, which leave the basis at the first pivot on their row (at zero level, whatever the
// sign) and never return.
double ray_simplex(const Eigen::MatrixXd& wrenches, const Eigen::VectorXd& task, const std::vector<int>& group,
                   int groups) {
  const int d = static_cast<int>(wrenches.rows());
  const int n = static_cast<int>(wrenches.cols());
  const int rows = d + groups;
  const int columns = n + 1 + groups;  // a, s, the slacks
  const int s_column = n;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, columns);  // the original constraints
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  a.topLeftCorner(d, n) = wrenches;
  a.block(0, s_column, d, 1) = -task;
  for (int j = 0; j < n; ++j) a(d + group[j], j) = 1.0;
  for (int g = 0; g < groups; ++g) {
    a(d + g, n + 1 + g) = 1.0;
    b(d + g) = 1.0;
  }
  Eigen::MatrixXd tableau(rows, columns + 1);
  tableau.leftCols(columns) = a;
  tableau.col(columns) = b;
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(columns + 1);  // reduced costs, then -objective
  cost(s_column) = -1.0;
  std::vector<int> basis(static_cast<std::size_t>(rows));
  for (int i = 0; i < d; ++i) basis[i] = -1 - i;  // artificial i
  for (int g = 0; g < groups; ++g) basis[d + g] = n + 1 + g;

  const int max_pivots = 50 * (rows + columns);
  for (int pivot = 0;; ++pivot) {
    if (pivot > max_pivots) throw std::runtime_error("task factor: the ray LP's simplex did not terminate");
    int entering = -1;
    for (int j = 0; j < columns; ++j) {
      if (cost(j) < -kCost) {
        entering = j;
        break;
      }
    }
    if (entering < 0) break;
    int leaving = -1;
    for (int i = 0; i < d && leaving < 0; ++i) {
      if (basis[i] < 0 && std::abs(tableau(i, entering)) > kPivot) leaving = i;
    }
    if (leaving < 0) {
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < rows; ++i) {
        if (basis[i] < 0 || tableau(i, entering) <= kPivot) continue;
        const double ratio = std::max(tableau(i, columns), 0.0) / tableau(i, entering);
        if (leaving < 0 || ratio < best || (ratio == best && basis[i] < basis[leaving])) {
          best = ratio;
          leaving = i;
        }
      }
    }
    if (leaving < 0) throw std::runtime_error("task factor: the ray LP is unbounded (a zero task wrench?)");
    tableau.row(leaving) /= tableau(leaving, entering);
    for (int i = 0; i < rows; ++i) {
      if (i != leaving && tableau(i, entering) != 0.0) {
        tableau.row(i) -= tableau(i, entering) * tableau.row(leaving);
      }
    }
    cost -= cost(entering) * tableau.row(leaving).transpose();
    basis[leaving] = entering;
  }

  // The basic solution again from the original data, free of the pivots' rounding.
  int s_row = -1;
  Eigen::MatrixXd basic(rows, rows);
  for (int i = 0; i < rows; ++i) {
    if (basis[i] < 0) {
      basic.col(i) = Eigen::VectorXd::Unit(rows, -1 - basis[i]);
    } else {
      basic.col(i) = a.col(basis[i]);
    }
    if (basis[i] == s_column) s_row = i;
  }
  if (s_row < 0) return 0.0;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(basic);
  if (lu.isInvertible()) {
    const Eigen::VectorXd x = lu.solve(b);
    if (x.allFinite() && x.minCoeff() >= -1e-9) return std::max(x(s_row), 0.0);
  }
  return std::max(tableau(s_row, columns), 0.0);
}

double simplex_ray(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact,
                   const Eigen::VectorXd& task) {
  const TaskDirection direction(task);
  const double scale = wrenches.size() ? std::sqrt(wrenches.colwise().squaredNorm().maxCoeff()) : 0.0;
  if (!(scale > 0.0)) return 0.0;
  std::vector<int> group(static_cast<std::size_t>(wrenches.cols()), 0);
  int groups = 1;
  if (norm == ForceNorm::linf && edges_per_contact > 0) {
    for (Eigen::Index j = 0; j < wrenches.cols(); ++j) group[j] = static_cast<int>(j / edges_per_contact);
    groups = static_cast<int>((wrenches.cols() + edges_per_contact - 1) / edges_per_contact);
  }
  const Eigen::MatrixXd scaled = wrenches / scale;
  return direction.ray_along_task(ray_simplex(scaled, direction.unit, group, groups) * scale);
}

// conv(0, W) (l1) or the sums (linf): the points whose hull is the wrench set.
Eigen::MatrixXd set_points(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact) {
  if (norm == ForceNorm::linf) return sum_points(wrenches, edges_per_contact);  // holds the zero sum
  Eigen::MatrixXd points(wrenches.rows(), wrenches.cols() + 1);
  points.col(0).setZero();
  points.rightCols(wrenches.cols()) = wrenches;
  return points;
}

bool spans(const Eigen::MatrixXd& points) {
  if (points.cols() < points.rows() + 1) return false;
  const Eigen::MatrixXd centred = points.colwise() - points.rowwise().mean();
  const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  return singular(singular.size() - 1) > 1e-12 * singular(0);
}

// r(t_j) for every column of `tasks` from one hull.
std::vector<double> hull_rays(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact,
                              const Eigen::MatrixXd& tasks) {
  std::vector<double> rays;
  const Eigen::MatrixXd points = set_points(wrenches, norm, edges_per_contact);
  if (!spans(points)) {  // no hull: see the header
    for (Eigen::Index j = 0; j < tasks.cols(); ++j) rays.push_back(simplex_ray(wrenches, norm, edges_per_contact, tasks.col(j)));
    return rays;
  }
  const double scale = std::sqrt(points.colwise().squaredNorm().maxCoeff());
  std::optional<QuietQhull> hull;
  try {
    hull.emplace(points, "");
  } catch (const orgQhull::QhullError& error) {
    throw std::runtime_error(std::string("task factor: qhull failed: ") + error.what());
  }
  orgQhull::Qhull& qhull = hull->qhull();
  for (Eigen::Index j = 0; j < tasks.cols(); ++j) {
    const TaskDirection direction(tasks.col(j));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& facet : qhull.facetList()) {
      const Eigen::Map<const Eigen::VectorXd> normal(facet.hyperplane().coordinates(), points.rows());
      const double along = normal.dot(direction.unit);
      if (along <= kParallel) continue;
      double offset = -facet.hyperplane().offset();  // the origin is `offset` inside the facet's plane
      if (offset <= 1e-12 * scale) offset = 0.0;     // a facet through the origin
      best = std::min(best, offset / along);
    }
    rays.push_back(std::isfinite(best) ? direction.ray_along_task(best) : 0.0);
  }
  return rays;
}

}  // namespace

double task_ray(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact, const Eigen::VectorXd& task,
                Kernel kernel) {
  if (wrenches.cols() == 0) return 0.0;
  if (kernel == Kernel::hull) return hull_rays(wrenches, norm, edges_per_contact, task).front();
  return simplex_ray(wrenches, norm, edges_per_contact, task);
}

TaskFactor task_factor(const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact,
                       const Eigen::MatrixXd& tasks, Kernel kernel) {
  TaskFactor result;
  if (wrenches.cols() == 0 || tasks.cols() == 0) return {0.0, tasks.cols() ? 0 : -1};
  std::vector<double> rays;
  if (kernel == Kernel::hull) rays = hull_rays(wrenches, norm, edges_per_contact, tasks);
  for (Eigen::Index j = 0; j < tasks.cols(); ++j) {
    const double ray = kernel == Kernel::hull ? rays[static_cast<std::size_t>(j)]
                                              : simplex_ray(wrenches, norm, edges_per_contact, tasks.col(j));
    if (result.limiting < 0 || ray < result.factor - 1e-12 * std::abs(result.factor)) {
      result.factor = ray;
      result.limiting = static_cast<int>(j);
    }
  }
  return result;
}

void add_task_factor(Quality& quality, const Eigen::MatrixXd& wrenches, ForceNorm norm, int edges_per_contact,
                     const Eigen::MatrixXd& tasks, Kernel kernel) {
  if (tasks.cols() == 0) return;
  const TaskFactor factor = task_factor(wrenches, norm, edges_per_contact, tasks, kernel);
  quality.task_factor = factor.factor;
  quality.task_wrench = factor.limiting;
}

}  // namespace holdfast
