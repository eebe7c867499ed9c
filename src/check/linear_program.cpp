#include "check/linear_program.h"

#include <holdfast/name_table.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace holdfast::check {
namespace {

// Ipopt reads a bound at or beyond 1e19 (nlp_lower_bound_inf, nlp_upper_bound_inf) as none.
constexpr double kIpoptInfinity = 1e19;

double ipopt_bound(double bound) { return std::max(-kIpoptInfinity, std::min(kIpoptInfinity, bound)); }

// The LP as Ipopt's TNLP: a linear objective and linear equality constraints, so the gradient
// and Jacobian are constant and the Hessian of the Lagrangian is zero (no entries at all).
class LinearTnlp : public Ipopt::TNLP {
 public:
  LinearTnlp(const LinearProgram& lp, LpSolution& solution, const std::atomic<bool>* cancel)
      : lp_(lp), solution_(solution), cancel_(cancel) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Ipopt::Index>(lp_.cost.size());
    m = static_cast<Ipopt::Index>(lp_.equality_rhs.size());
    nnz_jac_g = static_cast<Ipopt::Index>(lp_.equality_matrix.nonZeros());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (Ipopt::Index j = 0; j < n; ++j) {
      x_l[j] = ipopt_bound(lp_.lower[j]);
      x_u[j] = ipopt_bound(lp_.upper[j]);
    }
    for (Ipopt::Index i = 0; i < m; ++i) g_l[i] = g_u[i] = lp_.equality_rhs[i];
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    // A primal start only; Ipopt asks for no more unless warm_start_init_point is set.
    if (init_z || init_lambda) return false;
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = lp_.start;
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    obj_value = lp_.cost.dot(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* grad_f) override {
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = lp_.cost;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m) = lp_.equality_matrix * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* columns, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    for (Eigen::Index row = 0; row < lp_.equality_matrix.outerSize(); ++row) {
      for (Matrix::InnerIterator entry(lp_.equality_matrix, row); entry; ++entry, ++k) {
        if (values) {
          values[k] = entry.value();
        } else {
          rows[k] = static_cast<Ipopt::Index>(entry.row());
          columns[k] = static_cast<Ipopt::Index>(entry.col());
        }
      }
    }
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number*, bool,
              Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;  // no entries: nothing to fill, in the structure call or after
  }

  // Called by Ipopt after each iteration: false stops the solve (User_Requested_Stop).
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    return cancel_ == nullptr || !cancel_->load();
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    solution_.multipliers = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    solution_.objective = obj_value;
  }

 private:
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  const LinearProgram& lp_;
  LpSolution& solution_;
  const std::atomic<bool>* cancel_;
};

LpStatus status_of(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return LpStatus::optimal;
    case Ipopt::Solved_To_Acceptable_Level:
      return LpStatus::acceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return LpStatus::infeasible;
    case Ipopt::User_Requested_Stop:
      return LpStatus::cancelled;
    default:
      return LpStatus::failed;
  }
}

// MUMPS 5 (sequential) is not thread-safe, and Ipopt 3.11 does not guard it (3.14 does).
std::mutex& mumps_lock() {
  static std::mutex lock;
  return lock;
}

void set_options(Ipopt::OptionsList& options, const IpoptSettings& settings) {
  // Silence: no output at all, and no banner even if a journal were attached.
  options.SetIntegerValue("print_level", 0);
  options.SetStringValue("sb", "yes");
  // Stop only when the KKT conditions hold to `tolerance`, each part on its own as well as in
  // the scaled sum, so that the objective is accurate to about that much.
  options.SetNumericValue("tol", settings.tolerance);
  options.SetNumericValue("constr_viol_tol", settings.tolerance);
  options.SetNumericValue("dual_inf_tol", settings.tolerance);
  options.SetNumericValue("compl_inf_tol", settings.tolerance);
  options.SetNumericValue("acceptable_tol", settings.acceptable_tolerance);
  options.SetNumericValue("acceptable_constr_viol_tol", settings.acceptable_tolerance);
  options.SetNumericValue("acceptable_dual_inf_tol", settings.acceptable_tolerance);
  options.SetNumericValue("acceptable_compl_inf_tol", settings.acceptable_tolerance);
  options.SetIntegerValue("max_iter", settings.max_iterations);
  options.SetNumericValue("max_cpu_time", settings.max_seconds);
  // The default 1e-8 relaxes every bound (a_i >= -1e-8 instead of 0), which moves an LP's optimum
  // by about as much: the check needs the LP exactly as written.
  options.SetNumericValue("bound_relax_factor", 0.0);
  // Linear problem: derivatives never change, and Ipopt may evaluate them once.
  options.SetStringValue("hessian_constant", "yes");
  options.SetStringValue("jac_c_constant", "yes");
  options.SetStringValue("jac_d_constant", "yes");
  // Ipopt's default path-following (monotone Fiacco-McCormick barrier updates), not the faster
  // options it offers for LPs: Mehrotra's predictor-corrector took 30 % fewer iterations but
  // diverged (s -> -1e21) on a force-closure LP whose wrenches have rank 5 in 6D, and left rays
  // only "acceptable"; the adaptive mu strategy stopped on that LP with a "search direction too
  // small". The monotone strategy solved every LP of the measurements.
  // (Mehrotra's algorithm needs the adaptive strategy: Ipopt refuses it with monotone.)
  options.SetStringValue("mu_strategy", settings.mehrotra ? "adaptive" : "monotone");
  options.SetStringValue("mehrotra_algorithm", settings.mehrotra ? "yes" : "no");
  // Approximate minimum degree. A ray LP's primal variables each sit in the d + 1 rows of their
  // block: eliminated first, they leave a small dense block per ray. MUMPS's automatic choice
  // (METIS here) ordered otherwise and made a 41-contact 3D check 30 times slower (58 s, not 1.8 s).
  options.SetIntegerValue("mumps_pivot_order", 0);
}

}  // namespace

void LinearProgram::validate() const {
  const Eigen::Index n = cost.size();
  if (equality_matrix.cols() != n || equality_matrix.rows() != equality_rhs.size() || lower.size() != n ||
      upper.size() != n || start.size() != n) {
    throw std::invalid_argument("linear program: the sizes of cost, matrix, right-hand side, bounds and start differ");
  }
  if (n == 0) throw std::invalid_argument("linear program: no variables");
}

void IpoptSettings::validate() const {
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    throw std::invalid_argument("Ipopt tolerance must be in (0, 1), got " + std::to_string(tolerance));
  }
  if (!(acceptable_tolerance >= tolerance && acceptable_tolerance < 1.0)) {
    throw std::invalid_argument("Ipopt acceptable tolerance must be in [tolerance, 1), got " +
                                std::to_string(acceptable_tolerance));
  }
  if (max_iterations < 1) {
    throw std::invalid_argument("Ipopt iteration limit must be >= 1, got " + std::to_string(max_iterations));
  }
  if (!(max_seconds > 0.0)) {
    throw std::invalid_argument("Ipopt time limit must be > 0 s, got " + std::to_string(max_seconds));
  }
}

std::string to_string(LpStatus status) {
  static const NameTable<LpStatus> names("LP status", {{LpStatus::optimal, "optimal"},
                                                       {LpStatus::acceptable, "acceptable"},
                                                       {LpStatus::infeasible, "infeasible"},
                                                       {LpStatus::failed, "failed"},
                                                       {LpStatus::skipped, "skipped"},
                                                       {LpStatus::cancelled, "cancelled"}});
  return names.to_string(status);
}

LpSolution solve_linear_program(const LinearProgram& lp, const IpoptSettings& settings) {
  lp.validate();
  settings.validate();
  LpSolution solution;
  solution.x = lp.start;
  solution.multipliers = Eigen::VectorXd::Zero(lp.equality_rhs.size());
  // Cancelled already: no Ipopt at all (nor a wait for another thread's solve).
  if (settings.cancel != nullptr && settings.cancel->load()) {
    solution.status = LpStatus::cancelled;
    solution.ipopt_status = static_cast<int>(Ipopt::User_Requested_Stop);
    return solution;
  }

  std::lock_guard<std::mutex> guard(mumps_lock());
  // No console journal at all (create_console_out = false): nothing can reach standard output.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  set_options(*app->Options(), settings);
  // "" skips the options file: an ipopt.opt in the working folder must not change the check.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("Ipopt refused the LP check's options");
  }
  const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new LinearTnlp(lp, solution, settings.cancel);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  solution.ipopt_status = static_cast<int>(status);
  solution.status = status_of(status);
  if (const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics(); Ipopt::IsValid(statistics)) {
    solution.iterations = statistics->IterationCount();
  }
  return solution;
}

}  // namespace holdfast::check
