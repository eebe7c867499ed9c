// A sparse linear program solved by Ipopt's interior-point method, for the LP check of Q1.
// Ipopt's headers stay in linear_program.cpp, so code including this header needs no Ipopt.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <atomic>
#include <string>

namespace holdfast::check {

// minimise cost . x  subject to  equality_matrix x = equality_rhs,  lower <= x <= upper
// (a bound of +-infinity means none).
struct LinearProgram {
  Eigen::VectorXd cost;
  Eigen::SparseMatrix<double, Eigen::RowMajor> equality_matrix;  // m x n
  Eigen::VectorXd equality_rhs;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  Eigen::VectorXd start;  // Ipopt moves it inside the bounds (bound_push) before the first step

  // Throws std::invalid_argument when the sizes do not fit together.
  void validate() const;
};

// The Ipopt options that matter for an LP; the README's "LP check" says why each default is
// what it is.
struct IpoptSettings {
  double tolerance = 1e-13;            // tol, and each of its parts (constr_viol, dual_inf, compl_inf)
  double acceptable_tolerance = 1e-9;  // acceptable_tol: accepted (and reported) when tol stalls
  int max_iterations = 300;            // max_iter
  double max_seconds = 60.0;           // max_cpu_time of one LP
  bool mehrotra = false;               // mehrotra_algorithm: faster, less robust (linear_program.cpp)
  // Set to true from elsewhere (a signal handler, another thread) to stop the solve at its next
  // iteration, with LpStatus::cancelled; null: never.
  const std::atomic<bool>* cancel = nullptr;

  void validate() const;  // throws std::invalid_argument naming the bad value
};

enum class LpStatus {
  optimal,     // Ipopt's Solve_Succeeded: converged to `tolerance`
  acceptable,  // Solved_To_Acceptable_Level: converged to `acceptable_tolerance` only
  infeasible,  // Infeasible_Problem_Detected: no x satisfies the constraints
  failed,      // anything else (iteration or time limit, numerical trouble)
  skipped,     // not solved: the caller knew the answer without it
  cancelled,   // stopped by IpoptSettings::cancel before it converged: its x means nothing
};
std::string to_string(LpStatus status);

struct LpSolution {
  LpStatus status = LpStatus::failed;
  int ipopt_status = 0;       // Ipopt's ApplicationReturnStatus, for messages
  Eigen::VectorXd x;          // the last iterate, whatever the status
  // Multipliers of the equality rows in Ipopt's convention: cost + A^T multipliers = z_L - z_U,
  // with the bound multipliers z_L, z_U >= 0.
  Eigen::VectorXd multipliers;
  double objective = 0.0;
  int iterations = 0;
  bool retried = false;       // set by callers that solved it again after a failure
};

// Solves `lp` with a fresh IpoptApplication, silently: no console output, no options file.
// Thread-safe: MUMPS, Ipopt 3.11's only linear solver, is not, so solves are serialised on one
// process-wide lock.
LpSolution solve_linear_program(const LinearProgram& lp, const IpoptSettings& settings);

}  // namespace holdfast::check
