// Small NLPs with known solutions, for the solve tests and bench/solve_bench.cpp.
// Every problem evaluates only at the point of its last new_point(), as real problems do.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "hump/solve/nlp.hpp"

namespace hump::test {

/// Hock–Schittkowski 71: min x1 x4 (x1 + x2 + x3) + x3
///   s.t. x1 x2 x3 x4 ≥ 25,  Σ xi² = sum_squares (40),  1 ≤ xi ≤ 5;  start (1, 5, 5, 1).
/// f* = 17.0140173 at x* ≈ (1, 4.7430, 3.8211, 1.3794).
class Hs71 : public NlpProblem {
 public:
  Eigen::Vector4d start{1.0, 5.0, 5.0, 1.0};
  double sum_squares = 40.0;
  double gradient_error = 0.0;  ///< added to ∂f/∂x2 (index 1): a deliberately wrong derivative
  double jacobian_error = 0.0;  ///< added to ∂g0/∂x4 (row 0, col 3)

  int num_variables() const override { return 4; }
  int num_constraints() const override { return 2; }
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd> gl, Eigen::Ref<Eigen::VectorXd> gu) const override {
    xl.setConstant(1.0);
    xu.setConstant(5.0);
    gl << 25.0, sum_squares;
    gu << kNlpInfinity, sum_squares;
  }
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 = start; }
  SparsityPattern jacobian_structure() const override {
    SparsityPattern p;  // dense 2 x 4, row-major
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 4; ++c) {
        p.rows.push_back(r);
        p.cols.push_back(c);
      }
    return p;
  }
  void new_point(const Eigen::VectorXd& x) override { x_ = x; }
  double objective() override { return x_[0] * x_[3] * (x_[0] + x_[1] + x_[2]) + x_[2]; }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override {
    const double s = x_[0] + x_[1] + x_[2];
    g << x_[3] * s + x_[0] * x_[3], x_[0] * x_[3] + gradient_error, x_[0] * x_[3] + 1.0, x_[0] * s;
  }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override { g << x_.prod(), x_.squaredNorm(); }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override {
    v << x_[1] * x_[2] * x_[3], x_[0] * x_[2] * x_[3], x_[0] * x_[1] * x_[3],
        x_[0] * x_[1] * x_[2] + jacobian_error, 2.0 * x_[0], 2.0 * x_[1], 2.0 * x_[2], 2.0 * x_[3];
  }
  bool has_hessian() const override { return true; }
  SparsityPattern hessian_structure() const override {
    SparsityPattern p;  // full lower triangle, row by row
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c <= r; ++c) {
        p.rows.push_back(r);
        p.cols.push_back(c);
      }
    return p;
  }
  void hessian_values(double sigma, const Eigen::VectorXd& lambda,
                      Eigen::Ref<Eigen::VectorXd> v) override {
    const Eigen::VectorXd& x = x_;
    const double l0 = lambda[0];
    const double l1 = lambda[1];
    // Order: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3).
    v << sigma * 2.0 * x[3] + l1 * 2.0,                         //
        sigma * x[3] + l0 * x[2] * x[3],                        //
        l1 * 2.0,                                               //
        sigma * x[3] + l0 * x[1] * x[3],                        //
        l0 * x[0] * x[3],                                       //
        l1 * 2.0,                                               //
        sigma * (2.0 * x[0] + x[1] + x[2]) + l0 * x[1] * x[2],  //
        sigma * x[0] + l0 * x[0] * x[2],                        //
        sigma * x[0] + l0 * x[0] * x[1],                        //
        l1 * 2.0;
  }
  std::string name() const override { return "hs71"; }

 protected:
  Eigen::VectorXd x_;
};

/// min Σ (x_i − c_i)²  s.t. l ≤ x ≤ u only; the solution is clamp(c, l, u), and the bound
/// multiplier of an active bound is |2 (bound − c_i)|. Exact Hessian 2 I.
class BoundedQuadratic : public NlpProblem {
 public:
  Eigen::VectorXd center, lower, upper, start;

  BoundedQuadratic() {
    center = Eigen::Vector3d(-2.0, 0.5, 3.0);
    lower = Eigen::Vector3d(-1.0, -1.0, -1.0);
    upper = Eigen::Vector3d(1.0, 1.0, 1.0);
    start = Eigen::Vector3d::Zero();
  }
  int num_variables() const override { return static_cast<int>(center.size()); }
  int num_constraints() const override { return 0; }
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) const override {
    xl = lower;
    xu = upper;
  }
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 = start; }
  SparsityPattern jacobian_structure() const override { return {}; }
  void new_point(const Eigen::VectorXd& x) override { x_ = x; }
  double objective() override { return (x_ - center).squaredNorm(); }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override { g = 2.0 * (x_ - center); }
  void constraints(Eigen::Ref<Eigen::VectorXd>) override {}
  void jacobian_values(Eigen::Ref<Eigen::VectorXd>) override {}
  bool has_hessian() const override { return true; }
  SparsityPattern hessian_structure() const override {
    SparsityPattern p;
    for (int i = 0; i < num_variables(); ++i) {
      p.rows.push_back(i);
      p.cols.push_back(i);
    }
    return p;
  }
  void hessian_values(double sigma, const Eigen::VectorXd&,
                      Eigen::Ref<Eigen::VectorXd> v) override {
    v.setConstant(2.0 * sigma);
  }
  std::string name() const override { return "bounded_quadratic"; }

 private:
  Eigen::VectorXd x_;
};

/// Rosenbrock's valley, no constraints, no bounds: min (1 − x)² + 100 (y − x²)², x* = (1, 1).
class Rosenbrock : public NlpProblem {
 public:
  Eigen::Vector2d start{-1.2, 1.0};
  int num_variables() const override { return 2; }
  int num_constraints() const override { return 0; }
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) const override {
    xl.setConstant(-kNlpInfinity);
    xu.setConstant(kNlpInfinity);
  }
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 = start; }
  SparsityPattern jacobian_structure() const override { return {}; }
  void new_point(const Eigen::VectorXd& x) override { x_ = x; }
  double objective() override {
    const double a = 1.0 - x_[0];
    const double b = x_[1] - x_[0] * x_[0];
    return a * a + 100.0 * b * b;
  }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override {
    const double b = x_[1] - x_[0] * x_[0];
    g << -2.0 * (1.0 - x_[0]) - 400.0 * x_[0] * b, 200.0 * b;
  }
  void constraints(Eigen::Ref<Eigen::VectorXd>) override {}
  void jacobian_values(Eigen::Ref<Eigen::VectorXd>) override {}
  std::string name() const override { return "rosenbrock"; }

 protected:
  Eigen::VectorXd x_;
};

/// x1 + x2 ≥ 3 with 0 ≤ x ≤ 1: no feasible point.
class InfeasibleLinear : public NlpProblem {
 public:
  int num_variables() const override { return 2; }
  int num_constraints() const override { return 1; }
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd> gl, Eigen::Ref<Eigen::VectorXd> gu) const override {
    xl.setZero();
    xu.setOnes();
    gl << 3.0;
    gu << kNlpInfinity;
  }
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0.setConstant(0.5); }
  SparsityPattern jacobian_structure() const override { return {{0, 0}, {0, 1}}; }
  void new_point(const Eigen::VectorXd& x) override { x_ = x; }
  double objective() override { return x_.squaredNorm(); }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override { g = 2.0 * x_; }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override { g << x_.sum(); }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override { v << 1.0, 1.0; }
  std::string name() const override { return "infeasible_linear"; }

 private:
  Eigen::VectorXd x_;
};

/// 7 variables, m half-spaces a_iᵀ x ≤ b_i around the feasible origin (a_i random unit
/// vectors, b_i ∈ [0.5, 1.5]), objective ½‖x − c‖² with c outside the polytope, so several
/// constraints are active. Dense Jacobian m × 7. Seeded: the same m gives the same problem.
class HalfSpaces : public NlpProblem {
 public:
  explicit HalfSpaces(int constraints, unsigned seed = 7) : a_(constraints, 7), b_(constraints) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> offset(0.5, 1.5);
    for (int i = 0; i < constraints; ++i) {
      for (int j = 0; j < 7; ++j) a_(i, j) = normal(rng);
      a_.row(i).normalize();
      b_[i] = offset(rng);
    }
    c_ = Eigen::VectorXd::LinSpaced(7, 1.0, 3.0);
  }
  int num_variables() const override { return 7; }
  int num_constraints() const override { return static_cast<int>(b_.size()); }
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd> gl, Eigen::Ref<Eigen::VectorXd> gu) const override {
    xl.setConstant(-10.0);
    xu.setConstant(10.0);
    gl.setConstant(-kNlpInfinity);
    gu = b_;
  }
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0.setZero(); }
  SparsityPattern jacobian_structure() const override {
    SparsityPattern p;
    for (int i = 0; i < num_constraints(); ++i)
      for (int j = 0; j < 7; ++j) {
        p.rows.push_back(i);
        p.cols.push_back(j);
      }
    return p;
  }
  void new_point(const Eigen::VectorXd& x) override { x_ = x; }
  double objective() override { return 0.5 * (x_ - c_).squaredNorm(); }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override { g = x_ - c_; }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override { g = a_ * x_; }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override {
    // Row-major order of jacobian_structure().
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>>(v.data(), a_.rows(), 7) =
        a_;
  }
  std::string name() const override { return "half_spaces"; }

 private:
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_, c_, x_;
};

}  // namespace hump::test
