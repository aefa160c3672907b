// The via movement: minimum jerk through via-postures at given times (Flash & Hogan 1985).
// Minimising ∫|q⃛|² over functions that pass the vias gives q⁽⁶⁾ = 0 between them (quintics),
// and, since only the position is prescribed at a via, the boundary terms of the variation
// make q⃛ and q⁗ continuous there too: C⁴ pieces with a jump in q⁽⁵⁾. Six conditions per via
// (two positions, four continuities) and three at each end fix the 6(k+1) coefficients per
// joint: one linear system whose matrix depends only on the times, solved for all joints at
// once. docs/via-postures.md.
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "hump/trajectory/phase.hpp"

namespace hump {
namespace {

using Piece = Eigen::Matrix<double, Eigen::Dynamic, 6>;

// d^d/dx^d of x^j at x = 1: j!/(j−d)!, 0 for j < d.
double falling(int j, int d) {
  double f = 1.0;
  for (int i = 0; i < d; ++i) f *= (j - i);
  return j < d ? 0.0 : f;
}

void require_finite(const char* name, const Eigen::MatrixXd& m) {
  if (!m.allFinite()) throw std::invalid_argument(std::string("Phase::via: ") + name + " is not finite");
}

// Coefficients of every piece (normalized x per piece) for the given boundary values in τ
// units (v = q̇T, a = q̈T²).
std::vector<Piece> solve_pieces(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                                const Eigen::VectorXd& a0, const Eigen::VectorXd& q1,
                                const Eigen::VectorXd& v1, const Eigen::VectorXd& a1,
                                const Eigen::MatrixXd& vias, const Eigen::VectorXd& times) {
  const int k = static_cast<int>(times.size());
  const int pieces = k + 1;
  const Eigen::Index n = q0.size();
  Eigen::VectorXd knots(pieces + 1);
  knots[0] = 0.0;
  knots.segment(1, k) = times;
  knots[pieces] = 1.0;
  const int m = 6 * pieces;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, n);
  const auto col = [](int piece, int j) { return 6 * piece + j; };
  int row = 0;
  const double h0 = knots[1] - knots[0], hl = knots[pieces] - knots[pieces - 1];
  // Start: q, dq/dτ = (1/h) dp/dx, d²q/dτ² = (1/h²) d²p/dx² at x = 0.
  A(row, col(0, 0)) = 1.0;
  b.row(row++) = q0.transpose();
  A(row, col(0, 1)) = 1.0;
  b.row(row++) = (v0 * h0).transpose();
  A(row, col(0, 2)) = 2.0;
  b.row(row++) = (a0 * h0 * h0).transpose();
  // Interior knots: the via on both sides, derivatives 1–4 continuous (rows scaled by h_left^d).
  for (int i = 1; i < pieces; ++i) {
    const double hl_i = knots[i] - knots[i - 1], hr_i = knots[i + 1] - knots[i];
    for (int j = 0; j < 6; ++j) A(row, col(i - 1, j)) = 1.0;
    b.row(row++) = vias.col(i - 1).transpose();
    A(row, col(i, 0)) = 1.0;
    b.row(row++) = vias.col(i - 1).transpose();
    for (int d = 1; d <= 4; ++d) {
      for (int j = d; j < 6; ++j) A(row, col(i - 1, j)) = falling(j, d);
      A(row, col(i, d)) = -falling(d, d) * std::pow(hl_i / hr_i, d);
      ++row;  // right-hand side 0
    }
  }
  // End: x = 1 of the last piece.
  for (int d = 0; d <= 2; ++d) {
    for (int j = d; j < 6; ++j) A(row, col(pieces - 1, j)) = falling(j, d);
    if (d == 0) b.row(row) = q1.transpose();
    if (d == 1) b.row(row) = (v1 * hl).transpose();
    if (d == 2) b.row(row) = (a1 * hl * hl).transpose();
    ++row;
  }
  const Eigen::MatrixXd x = A.fullPivLu().solve(b);
  std::vector<Piece> out(static_cast<size_t>(pieces));
  for (int s = 0; s < pieces; ++s) {
    out[static_cast<size_t>(s)].resize(n, 6);
    for (int j = 0; j < 6; ++j) out[static_cast<size_t>(s)].col(j) = x.row(col(s, j)).transpose();
  }
  return out;
}

// ∫₀¹ p'''(x)² dx for one joint's quintic: p''' is quadratic, its square quartic, so three
// Gauss–Legendre points are exact.
double piece_jerk(const Eigen::Matrix<double, 1, 6>& c) {
  static const double r = std::sqrt(0.6) / 2.0;
  const double xs[3] = {0.5 - r, 0.5, 0.5 + r};
  const double ws[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double x = xs[i];
    const double j = 6.0 * c[3] + 24.0 * c[4] * x + 60.0 * c[5] * x * x;
    sum += ws[i] * j * j;
  }
  return sum;
}

}  // namespace

Phase Phase::via(const JointState& start, const JointState& target, const Eigen::MatrixXd& vias,
                 const Eigen::VectorXd& via_times, double duration) {
  if (!(duration > 0.0 && std::isfinite(duration)))
    throw std::invalid_argument("Phase::via: duration T = " + std::to_string(duration) +
                                " s should be positive and finite");
  const Eigen::Index n = start.q.size();
  if (n == 0) throw std::invalid_argument("Phase::via: no joints");
  for (const Eigen::VectorXd* v : {&start.qd, &start.qdd, &target.q, &target.qd, &target.qdd})
    if (v->size() != n)
      throw std::invalid_argument("Phase::via: the boundary states need " + std::to_string(n) +
                                  " joints each");
  if (vias.cols() != via_times.size() || (vias.cols() > 0 && vias.rows() != n))
    throw std::invalid_argument("Phase::via: " + std::to_string(vias.cols()) + " via-postures of " +
                                std::to_string(vias.rows()) + " joints for " +
                                std::to_string(via_times.size()) + " times and " +
                                std::to_string(n) + " joints");
  require_finite("a boundary state", start.q);
  require_finite("a boundary state", start.qd);
  require_finite("a boundary state", start.qdd);
  require_finite("a boundary state", target.q);
  require_finite("a boundary state", target.qd);
  require_finite("a boundary state", target.qdd);
  require_finite("a via-posture", vias);
  // A via closer than this to its neighbour in τ makes the system needlessly ill-conditioned.
  constexpr double kMinGap = 1e-6;
  double previous = 0.0;
  for (Eigen::Index i = 0; i < via_times.size(); ++i) {
    if (!(via_times[i] >= previous + kMinGap && via_times[i] <= 1.0 - kMinGap))
      throw std::invalid_argument("Phase::via: via time " + std::to_string(via_times[i]) +
                                  " should increase strictly within (0, 1)");
    previous = via_times[i];
  }
  Phase p;
  p.kind_ = PhaseKind::kVia;
  p.duration_ = duration;
  p.q0_ = start.q;
  p.q_target_ = target.q;
  p.qd0_ = start.qd;
  p.qdd0_ = start.qdd;
  p.qd_target_ = target.qd;
  p.qdd_target_ = target.qdd;
  p.via_q_ = vias.cols() > 0 ? vias : Eigen::MatrixXd(n, 0);
  p.via_tau_ = via_times;
  p.coeffs_.setZero(n, 6);
  const double T = duration;
  p.pieces_ = std::make_shared<const std::vector<Piece>>(
      solve_pieces(start.q, start.qd * T, start.qdd * (T * T), target.q, target.qd * T,
                   target.qdd * (T * T), p.via_q_, via_times));
  return p;
}

const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>>& Phase::via_pieces() const {
  static const std::vector<Piece> none;
  return pieces_ ? *pieces_ : none;
}

int Phase::piece_of(double tau, double& x) const {
  const int k = static_cast<int>(via_tau_.size());
  int s = 0;
  while (s < k && tau > via_tau_[s]) ++s;
  const double lo = s == 0 ? 0.0 : via_tau_[s - 1];
  const double hi = s == k ? 1.0 : via_tau_[s];
  x = std::min(1.0, std::max(0.0, (tau - lo) / (hi - lo)));
  return s;
}

double Phase::squared_jerk_integral() const {
  double sum = 0.0;
  if (kind_ == PhaseKind::kVia) {
    const int k = static_cast<int>(via_tau_.size());
    for (int s = 0; s <= k; ++s) {
      const double h = (s == k ? 1.0 : via_tau_[s]) - (s == 0 ? 0.0 : via_tau_[s - 1]);
      const Piece& c = (*pieces_)[static_cast<size_t>(s)];
      for (Eigen::Index j = 0; j < c.rows(); ++j) sum += piece_jerk(c.row(j)) / std::pow(h, 5);
    }
    return sum;
  }
  if (!bounce_) {
    for (Eigen::Index j = 0; j < coeffs_.rows(); ++j) sum += piece_jerk(coeffs_.row(j));
    return sum;
  }
  // With a back-and-forth term: not a polynomial; 3-point Gauss on 400 intervals (τ-units jerk
  // = T³ q⃛).
  const int intervals = 400;
  static const double r = std::sqrt(0.6) / 2.0;
  const double xs[3] = {0.5 - r, 0.5, 0.5 + r};
  const double ws[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  JointSample s;
  const double T3 = duration_ * duration_ * duration_;
  for (int i = 0; i < intervals; ++i)
    for (int g = 0; g < 3; ++g) {
      evaluate(duration_ * (i + xs[g]) / intervals, s);
      sum += ws[g] / intervals * (s.qddd * T3).squaredNorm();
    }
  return sum;
}

}  // namespace hump
