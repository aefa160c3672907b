// A nonlinear program, free of any solver's types:
//   minimise f(x)  subject to  x_l ≤ x ≤ x_u,  g_l ≤ g(x) ≤ g_u.
// The constraint Jacobian is sparse with a fixed structure, given once (rows/cols), then its
// values in the same order. Solvers call new_point(x) whenever x changes, before evaluating
// anything at it, so a problem computes shared work (kinematics) once per point.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace hump {

/// Bound meaning "no bound" (IPOPT treats |bound| ≥ 1e19 as infinite).
inline constexpr double kNlpInfinity = 1e20;

/// Sparse matrix structure: entry k is at (rows[k], cols[k]), 0-based.
struct SparsityPattern {
  std::vector<int> rows;
  std::vector<int> cols;
  int nonzeros() const { return static_cast<int>(rows.size()); }
};

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  /// Sizes: x_l, x_u of num_variables(); g_l, g_u of num_constraints(). Use ±kNlpInfinity.
  virtual void bounds(Eigen::Ref<Eigen::VectorXd> x_lower, Eigen::Ref<Eigen::VectorXd> x_upper,
                      Eigen::Ref<Eigen::VectorXd> g_lower,
                      Eigen::Ref<Eigen::VectorXd> g_upper) const = 0;
  /// Starting point of the solve.
  virtual void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const = 0;
  /// Structure of dg/dx; called once per solve, before any value.
  virtual SparsityPattern jacobian_structure() const = 0;

  /// x changed: recompute what the evaluations below share. Called before them at every new x.
  virtual void new_point(const Eigen::VectorXd& x) = 0;
  /// At the point of the last new_point():
  virtual double objective() = 0;
  virtual void gradient(Eigen::Ref<Eigen::VectorXd> grad) = 0;
  virtual void constraints(Eigen::Ref<Eigen::VectorXd> g) = 0;
  /// Values of dg/dx in the order of jacobian_structure().
  virtual void jacobian_values(Eigen::Ref<Eigen::VectorXd> values) = 0;

  /// Optional exact Hessian of the Lagrangian σ∇²f + Σ λ_i ∇²g_i, lower triangle only.
  virtual bool has_hessian() const { return false; }
  virtual SparsityPattern hessian_structure() const { return {}; }
  virtual void hessian_values(double /*sigma*/, const Eigen::VectorXd& /*lambda*/,
                              Eigen::Ref<Eigen::VectorXd> /*values*/) {}

  /// Names for messages and logs (e.g. "clearance palm#3 / bottle at step 7").
  virtual std::string name() const { return "nlp"; }
  virtual std::string constraint_name(int /*index*/) const { return {}; }
};

}  // namespace hump
