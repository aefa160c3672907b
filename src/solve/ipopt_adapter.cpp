#include "ipopt_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hump::detail {
namespace {

// IPOPT's nlp_lower_bound_inf / nlp_upper_bound_inf defaults.
constexpr double kIpoptInfinity = 1e19;

using ConstMap = Eigen::Map<const Eigen::VectorXd>;
using Map = Eigen::Map<Eigen::VectorXd>;

// Violation of lower ≤ v ≤ upper, entry by entry; NaN counts as infinite.
double violation(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                 const Eigen::VectorXd& upper) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) return std::numeric_limits<double>::infinity();
    if (lower[i] > -kIpoptInfinity) worst = std::max(worst, lower[i] - v[i]);
    if (upper[i] < kIpoptInfinity) worst = std::max(worst, v[i] - upper[i]);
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

double max_bound_violation(const Eigen::VectorXd& x, const Eigen::VectorXd& x_lower,
                           const Eigen::VectorXd& x_upper, const Eigen::VectorXd& g,
                           const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper) {
  if (x.size() != x_lower.size() || g.size() != g_lower.size())
    return std::numeric_limits<double>::infinity();
  return std::max(violation(x, x_lower, x_upper), violation(g, g_lower, g_upper));
}

IpoptAdapter::IpoptAdapter(NlpProblem& problem, bool exact_hessian, const WarmStart* warm)
    : problem_(problem), exact_hessian_(exact_hessian), warm_(warm) {
  n_ = problem_.num_variables();
  m_ = problem_.num_constraints();
  if (n_ <= 0 || m_ < 0) return;  // validate() reports it
  x_lower_.resize(n_);
  x_upper_.resize(n_);
  g_lower_.resize(m_);
  g_upper_.resize(m_);
  x0_.resize(n_);
  problem_.bounds(x_lower_, x_upper_, g_lower_, g_upper_);
  problem_.initial_point(x0_);
  jacobian_ = problem_.jacobian_structure();
  if (exact_hessian_) hessian_ = problem_.hessian_structure();
  x_.resize(n_);
  lambda_.resize(m_);
}

std::string IpoptAdapter::validate() const {
  const std::string prefix = "problem '" + problem_.name() + "': ";
  if (n_ <= 0 || m_ < 0)
    return prefix + "num_variables() = " + std::to_string(n_) + " should be > 0 and " +
           "num_constraints() = " + std::to_string(m_) + " should be >= 0";
  for (Eigen::Index i = 0; i < n_; ++i)
    if (!std::isfinite(x0_[i]))
      return prefix + "initial_point()[" + std::to_string(i) + "] = " + std::to_string(x0_[i]) +
             " should be finite";
  for (const std::string& message :
       {check_bounds("variable", x_lower_, x_upper_),
        check_bounds("constraint", g_lower_, g_upper_),
        check_pattern("jacobian_structure()", jacobian_, m_, n_, false),
        exact_hessian_ ? check_pattern("hessian_structure()", hessian_, n_, n_, true)
                       : std::string()}) {
    if (!message.empty()) return prefix + message;
  }
  return {};
}

void IpoptAdapter::set_time_limit(std::chrono::steady_clock::time_point start, double seconds) {
  start_ = start;
  time_limit_s_ = seconds;
}

template <class Body>
bool IpoptAdapter::guarded(Body&& body) noexcept {
  if (error_) return false;  // a callback threw: leave the problem alone from here on
  try {
    return body();
  } catch (...) {
    error_ = std::current_exception();
    return false;
  }
}

void IpoptAdapter::sync_point(const Number* x, bool new_x) {
  if (!new_x && has_point_) return;
  x_ = ConstMap(x, n_);
  has_point_ = true;
  ++new_point_calls_;
  problem_.new_point(x_);
}

bool IpoptAdapter::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                IndexStyleEnum& index_style) {
  n = n_;
  m = m_;
  nnz_jac_g = jacobian_.nonzeros();
  nnz_h_lag = exact_hessian_ ? hessian_.nonzeros() : 0;
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                   Number* g_u) {
  Map(x_l, n) = x_lower_;
  Map(x_u, n) = x_upper_;
  Map(g_l, m) = g_lower_;
  Map(g_u, m) = g_upper_;
  return true;
}

bool IpoptAdapter::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                                      Number* z_U, Index m, bool init_lambda, Number* lambda) {
  return guarded([&] {
    if (init_x) Map(x, n) = x0_;
    if ((init_z || init_lambda) && warm_ == nullptr)
      throw std::logic_error("IpoptAdapter: IPOPT asked for multipliers but no warm start given");
    if (init_z) {
      Map(z_L, n) = warm_->multipliers_xl;
      Map(z_U, n) = warm_->multipliers_xu;
    }
    if (init_lambda) Map(lambda, m) = warm_->multipliers_g;
    return true;
  });
}

bool IpoptAdapter::eval_f(Index /*n*/, const Number* x, bool new_x, Number& obj_value) {
  return guarded([&] {
    sync_point(x, new_x);
    obj_value = problem_.objective();
    return true;
  });
}

bool IpoptAdapter::eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) {
  return guarded([&] {
    sync_point(x, new_x);
    problem_.gradient(Map(grad_f, n));
    return true;
  });
}

bool IpoptAdapter::eval_g(Index /*n*/, const Number* x, bool new_x, Index m, Number* g) {
  return guarded([&] {
    sync_point(x, new_x);
    problem_.constraints(Map(g, m));
    return true;
  });
}

bool IpoptAdapter::eval_jac_g(Index /*n*/, const Number* x, bool new_x, Index /*m*/, Index nele_jac,
                              Index* iRow, Index* jCol, Number* values) {
  return guarded([&] {
    if (values == nullptr) {  // structure only, in the order the values will come
      std::copy(jacobian_.rows.begin(), jacobian_.rows.end(), iRow);
      std::copy(jacobian_.cols.begin(), jacobian_.cols.end(), jCol);
      return true;
    }
    sync_point(x, new_x);
    problem_.jacobian_values(Map(values, nele_jac));
    return true;
  });
}

bool IpoptAdapter::eval_h(Index /*n*/, const Number* x, bool new_x, Number obj_factor, Index m,
                          const Number* lambda, bool /*new_lambda*/, Index nele_hess, Index* iRow,
                          Index* jCol, Number* values) {
  if (!exact_hessian_) return false;  // limited-memory: IPOPT should never ask
  return guarded([&] {
    if (values == nullptr) {
      std::copy(hessian_.rows.begin(), hessian_.rows.end(), iRow);
      std::copy(hessian_.cols.begin(), hessian_.cols.end(), jCol);
      return true;
    }
    sync_point(x, new_x);
    lambda_ = ConstMap(lambda, m);
    problem_.hessian_values(obj_factor, lambda_, Map(values, nele_hess));
    return true;
  });
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x,
                                     const Number* z_L, const Number* z_U, Index m, const Number* g,
                                     const Number* lambda, Number obj_value,
                                     const Ipopt::IpoptData* /*ip_data*/,
                                     Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  // Copies only (no problem call), so this runs even after a callback threw.
  try {
    sol_x_ = ConstMap(x, n);
    sol_z_l_ = ConstMap(z_L, n);
    sol_z_u_ = ConstMap(z_U, n);
    sol_g_ = ConstMap(g, m);
    sol_lambda_ = ConstMap(lambda, m);
    sol_f_ = obj_value;
    has_solution_ = true;
  } catch (...) {
    if (!error_) error_ = std::current_exception();
  }
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Index iter,
                                         Number /*obj_value*/, Number /*inf_pr*/, Number /*inf_du*/,
                                         Number /*mu*/, Number /*d_norm*/,
                                         Number /*regularization_size*/, Number /*alpha_du*/,
                                         Number /*alpha_pr*/, Index /*ls_trials*/,
                                         const Ipopt::IpoptData* /*ip_data*/,
                                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  iterations_ = std::max(iterations_, static_cast<int>(iter));
  if (error_) return false;  // stop as soon as IPOPT lets us
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
  if (elapsed.count() > time_limit_s_) {
    stopped_by_time_ = true;
    return false;
  }
  return true;
}

}  // namespace hump::detail
