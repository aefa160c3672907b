// Checks every backend applies the same way: problem data (bounds, starting point, sparsity),
// options, warm-start sizes, and the violation of bounds at a point. Internal to `solve`.
#pragma once

#include <Eigen/Core>
#include <string>

#include "hump/solve/solver.hpp"

namespace hump::detail {

/// Bounds at or beyond ±1e19 count as absent (IPOPT's nlp_*_bound_inf defaults).
inline constexpr double kBoundInfinity = 1e19;

/// The problem's static data, read once per solve.
struct NlpData {
  int n = 0, m = 0;
  Eigen::VectorXd x_lower, x_upper, g_lower, g_upper, x0;
  SparsityPattern jacobian, hessian;
};

/// Reads sizes, bounds, x0 and the structures (the Hessian's only when `with_hessian`).
NlpData read_nlp_data(const NlpProblem& problem, bool with_hessian);

/// Empty when the data is well formed, else a message naming the problem and the entry:
/// sizes, non-finite x0, NaN or crossed bounds, structure entries outside the matrix, a
/// Hessian entry above the diagonal.
std::string validate_nlp_data(const NlpData& data, const std::string& problem_name,
                              bool with_hessian);

/// Throws std::invalid_argument ("<solver>: …") on a malformed option.
void validate_options(const SolverOptions& options, const NlpProblem& problem,
                      const char* solver);
/// Throws std::invalid_argument when a warm start's vectors do not match n and m.
void validate_warm_start(const WarmStart& warm, int n, int m, const char* solver);

/// Largest violation of x_lower ≤ x ≤ x_upper and g_lower ≤ g ≤ g_upper (their units);
/// +inf when an entry is NaN or the sizes do not match.
double max_bound_violation(const Eigen::VectorXd& x, const Eigen::VectorXd& x_lower,
                           const Eigen::VectorXd& x_upper, const Eigen::VectorXd& g,
                           const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper);

}  // namespace hump::detail
