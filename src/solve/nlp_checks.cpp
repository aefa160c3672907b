#include "nlp_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hump::detail {
namespace {

// Violation of lower ≤ v ≤ upper, entry by entry; NaN counts as infinite.
double violation(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                 const Eigen::VectorXd& upper) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) return std::numeric_limits<double>::infinity();
    if (lower[i] > -kBoundInfinity) worst = std::max(worst, lower[i] - v[i]);
    if (upper[i] < kBoundInfinity) worst = std::max(worst, v[i] - upper[i]);
  }
  return worst;
}

std::string check_pattern(const char* what, const SparsityPattern& p, int rows, int cols,
                          bool lower_triangle) {
  if (p.rows.size() != p.cols.size())
    return std::string(what) + ": rows has " + std::to_string(p.rows.size()) +
           " entries but cols has " + std::to_string(p.cols.size());
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const int r = p.rows[k];
    const int c = p.cols[k];
    if (r < 0 || r >= rows || c < 0 || c >= cols)
      return std::string(what) + " entry " + std::to_string(k) + " at (" + std::to_string(r) +
             ", " + std::to_string(c) + ") is outside the " + std::to_string(rows) + " x " +
             std::to_string(cols) + " matrix";
    if (lower_triangle && c > r)
      return std::string(what) + " entry " + std::to_string(k) + " at (" + std::to_string(r) +
             ", " + std::to_string(c) + ") is above the diagonal; give the lower triangle only";
  }
  return {};
}

std::string check_bounds(const char* what, const Eigen::VectorXd& lower,
                         const Eigen::VectorXd& upper) {
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || lower[i] > upper[i])
      return std::string(what) + " " + std::to_string(i) + ": lower bound " +
             std::to_string(lower[i]) + " should be <= upper bound " + std::to_string(upper[i]);
  }
  return {};
}

}  // namespace

NlpData read_nlp_data(const NlpProblem& problem, bool with_hessian) {
  NlpData d;
  d.n = problem.num_variables();
  d.m = problem.num_constraints();
  if (d.n <= 0 || d.m < 0) return d;  // validate_nlp_data reports it
  d.x_lower.resize(d.n);
  d.x_upper.resize(d.n);
  d.g_lower.resize(d.m);
  d.g_upper.resize(d.m);
  d.x0.resize(d.n);
  problem.bounds(d.x_lower, d.x_upper, d.g_lower, d.g_upper);
  problem.initial_point(d.x0);
  d.jacobian = problem.jacobian_structure();
  if (with_hessian) d.hessian = problem.hessian_structure();
  return d;
}

std::string validate_nlp_data(const NlpData& d, const std::string& problem_name,
                              bool with_hessian) {
  const std::string prefix = "problem '" + problem_name + "': ";
  if (d.n <= 0 || d.m < 0)
    return prefix + "num_variables() = " + std::to_string(d.n) + " should be > 0 and " +
           "num_constraints() = " + std::to_string(d.m) + " should be >= 0";
  for (Eigen::Index i = 0; i < d.n; ++i)
    if (!std::isfinite(d.x0[i]))
      return prefix + "initial_point()[" + std::to_string(i) + "] = " + std::to_string(d.x0[i]) +
             " should be finite";
  for (const std::string& message :
       {check_bounds("variable", d.x_lower, d.x_upper),
        check_bounds("constraint", d.g_lower, d.g_upper),
        check_pattern("jacobian_structure()", d.jacobian, d.m, d.n, false),
        with_hessian ? check_pattern("hessian_structure()", d.hessian, d.n, d.n, true)
                     : std::string()}) {
    if (!message.empty()) return prefix + message;
  }
  return {};
}

void validate_options(const SolverOptions& o, const NlpProblem& problem, const char* solver) {
  const auto positive = [](double v) { return v > 0.0 && !std::isnan(v); };
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(std::string(solver) + ": " + what);
  };
  if (!positive(o.tolerance) || !std::isfinite(o.tolerance))
    fail("tolerance = " + std::to_string(o.tolerance) + " should be finite and > 0");
  if (!positive(o.acceptable_tolerance) || !std::isfinite(o.acceptable_tolerance))
    fail("acceptable_tolerance = " + std::to_string(o.acceptable_tolerance) +
         " should be finite and > 0");
  if (!positive(o.constraint_tolerance) || !std::isfinite(o.constraint_tolerance))
    fail("constraint_tolerance = " + std::to_string(o.constraint_tolerance) +
         " should be finite and > 0");
  if (o.max_iterations < 0)
    fail("max_iterations = " + std::to_string(o.max_iterations) + " should be >= 0");
  if (!positive(o.max_wall_time))
    fail("max_wall_time = " + std::to_string(o.max_wall_time) + " s should be > 0");
  if (!positive(o.mu_init) || !std::isfinite(o.mu_init))
    fail("mu_init = " + std::to_string(o.mu_init) + " should be finite and > 0");
  if (!(o.dense_mu_init >= 0.0) || !std::isfinite(o.dense_mu_init))
    fail("dense_mu_init = " + std::to_string(o.dense_mu_init) +
         " should be finite and >= 0 (0: mu_init)");
  if (!(o.dense_elastic_init >= 0.0) || !std::isfinite(o.dense_elastic_init))
    fail("dense_elastic_init = " + std::to_string(o.dense_elastic_init) +
         " should be finite and >= 0 (0: the default 1)");
  if (o.print_level < 0 || o.print_level > 12)
    fail("print_level = " + std::to_string(o.print_level) + " should be in [0, 12]");
  if (!positive(o.derivative_test_tolerance))
    fail("derivative_test_tolerance = " + std::to_string(o.derivative_test_tolerance) +
         " should be > 0");
  if (o.hessian == HessianMode::kExact && !problem.has_hessian())
    fail("HessianMode::kExact but problem '" + problem.name() + "' has no Hessian");
}

void validate_warm_start(const WarmStart& w, int n, int m, const char* solver) {
  const auto check = [&](const char* what, const Eigen::VectorXd& v, int expected) {
    if (v.size() != expected)
      throw std::invalid_argument(std::string(solver) + ": warm start " + what + " has " +
                                  std::to_string(v.size()) + " entries, expected " +
                                  std::to_string(expected));
  };
  check("multipliers_xl", w.multipliers_xl, n);
  check("multipliers_xu", w.multipliers_xu, n);
  check("multipliers_g", w.multipliers_g, m);
}

double max_bound_violation(const Eigen::VectorXd& x, const Eigen::VectorXd& x_lower,
                           const Eigen::VectorXd& x_upper, const Eigen::VectorXd& g,
                           const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper) {
  if (x.size() != x_lower.size() || g.size() != g_lower.size())
    return std::numeric_limits<double>::infinity();
  return std::max(violation(x, x_lower, x_upper), violation(g, g_lower, g_upper));
}

}  // namespace hump::detail
