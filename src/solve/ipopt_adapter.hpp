// Internal: the thin layer between an NlpProblem and IPOPT's TNLP. Not installed; IPOPT's
// types stay out of include/.
//
// Rules (docs/solver.md):
// - The problem's static data (sizes, bounds, x0, sparsity) is read once, at construction.
// - new_point(x) is called exactly when IPOPT says new_x (and before the very first
//   evaluation), so the problem recomputes shared work once per point.
// - Every callback catches; the first exception is kept, every later callback returns false
//   without touching the problem, and solve_ipopt rethrows it after the solve.
#pragma once

#include <Eigen/Core>
#include <IpTNLP.hpp>
#include <chrono>
#include <exception>
#include <limits>
#include <string>

#include "hump/solve/nlp.hpp"
#include "hump/solve/solver.hpp"
#include "nlp_checks.hpp"

namespace hump::detail {

class IpoptAdapter final : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  /// Reads the problem's sizes, bounds, x0 and sparsity (once). `warm` may be null; it must
  /// outlive the adapter. Exceptions from the problem propagate.
  IpoptAdapter(NlpProblem& problem, bool exact_hessian, const WarmStart* warm);

  /// Empty when the static data is usable; otherwise what is wrong, naming the index.
  std::string validate() const;

  /// The wall-clock budget counted from `start`; past it intermediate_callback stops IPOPT.
  void set_time_limit(std::chrono::steady_clock::time_point start, double seconds);

  // --- Ipopt::TNLP ---
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
              const Number* lambda, bool new_lambda, Index nele_hess, Index* iRow, Index* jCol,
              Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number* g, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number d_norm, Number regularization_size,
                             Number alpha_du, Number alpha_pr, Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // --- what the solve left behind ---
  /// The first exception a callback threw, or null.
  const std::exception_ptr& error() const { return error_; }
  bool stopped_by_time() const { return stopped_by_time_; }
  /// Last iteration number IPOPT reported to intermediate_callback (0 before the first).
  int iterations() const { return iterations_; }
  /// How often new_point() was called (tests and diagnostics).
  long new_point_calls() const { return new_point_calls_; }
  bool has_solution() const { return has_solution_; }

  const Eigen::VectorXd& initial_x() const { return x0_; }
  const Eigen::VectorXd& x_lower() const { return x_lower_; }
  const Eigen::VectorXd& x_upper() const { return x_upper_; }
  const Eigen::VectorXd& g_lower() const { return g_lower_; }
  const Eigen::VectorXd& g_upper() const { return g_upper_; }
  /// Filled by finalize_solution (has_solution()).
  const Eigen::VectorXd& solution_x() const { return sol_x_; }
  const Eigen::VectorXd& solution_g() const { return sol_g_; }
  const Eigen::VectorXd& solution_z_lower() const { return sol_z_l_; }
  const Eigen::VectorXd& solution_z_upper() const { return sol_z_u_; }
  const Eigen::VectorXd& solution_lambda() const { return sol_lambda_; }
  double solution_objective() const { return sol_f_; }

 private:
  // Runs body; converts an exception into `false` and keeps the first one.
  template <class Body>
  bool guarded(Body&& body) noexcept;
  // Calls new_point when IPOPT says the point is new, or when none was set yet.
  void sync_point(const Number* x, bool new_x);

  NlpProblem& problem_;
  const bool exact_hessian_;
  const WarmStart* warm_;

  int n_ = 0;
  int m_ = 0;
  Eigen::VectorXd x_lower_, x_upper_, g_lower_, g_upper_, x0_;
  SparsityPattern jacobian_;
  SparsityPattern hessian_;

  Eigen::VectorXd x_;       // the point of the last new_point()
  Eigen::VectorXd lambda_;  // workspace for hessian_values()
  bool has_point_ = false;
  long new_point_calls_ = 0;

  std::exception_ptr error_;
  std::chrono::steady_clock::time_point start_{};
  double time_limit_s_ = std::numeric_limits<double>::infinity();
  bool stopped_by_time_ = false;
  int iterations_ = 0;

  bool has_solution_ = false;
  Eigen::VectorXd sol_x_, sol_g_, sol_z_l_, sol_z_u_, sol_lambda_;
  double sol_f_ = 0.0;
};

}  // namespace hump::detail
