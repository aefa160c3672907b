// Closed-form phases. Direct (22), approach ((26)'s start, a smooth stop) and retreat (29) are quintics in
// τ = t/T, stored as monomial coefficients (rad); the back-and-forth term (14) is added from
// its scalar shape (closed_forms.cpp). Derivations in docs/trajectory.md.
#include "hump/trajectory/phase.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hump/trajectory/closed_forms.hpp"

namespace hump {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// τ-power rows whose dot products with the coefficients give q and T^k·d^kq/dt^k.
struct PowerRows {
  Vector6d p0, p1, p2, p3;
};

PowerRows power_rows(double tau) {
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau;
  PowerRows r;
  r.p0 << 1.0, tau, t2, t3, t4, t5;
  r.p1 << 0.0, 1.0, 2.0 * tau, 3.0 * t2, 4.0 * t3, 5.0 * t4;
  r.p2 << 0.0, 0.0, 2.0, 6.0 * tau, 12.0 * t2, 20.0 * t3;
  r.p3 << 0.0, 0.0, 0.0, 6.0, 24.0 * tau, 60.0 * t2;
  return r;
}

// out += f·a, where f may be ±∞ (a singular limit of the back-and-forth shape): joints with
// zero amplitude then stay finite instead of turning into 0·∞ = NaN.
void add_scaled(Eigen::VectorXd& out, const Eigen::VectorXd& a, double f) {
  if (std::isfinite(f)) {
    out.noalias() += f * a;
    return;
  }
  for (Eigen::Index k = 0; k < out.size(); ++k)
    if (a[k] != 0.0) out[k] += f * a[k];
}

double scaled(double a, double f) { return a == 0.0 ? 0.0 : a * f; }

void check_vector(const char* what, const char* name, const Eigen::VectorXd& v, Eigen::Index dof) {
  if (v.size() != dof)
    throw std::invalid_argument(std::string("Phase::") + what + ": " + name + " has " +
                                std::to_string(v.size()) + " joints, expected " +
                                std::to_string(dof));
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      throw std::invalid_argument(std::string("Phase::") + what + ": " + name + "[" +
                                  std::to_string(k) + "] = " + std::to_string(v[k]) +
                                  " is not finite");
}

}  // namespace

JointState JointState::at_rest(const Eigen::VectorXd& q) {
  return {q, Eigen::VectorXd::Zero(q.size()), Eigen::VectorXd::Zero(q.size())};
}

std::string_view to_string(PhaseKind kind) {
  switch (kind) {
    case PhaseKind::kDirect:
      return "direct";
    case PhaseKind::kBackAndForth:
      return "back_and_forth";
    case PhaseKind::kComposite:
      return "composite";
    case PhaseKind::kApproach:
      return "approach";
    case PhaseKind::kRetreat:
      return "retreat";
    case PhaseKind::kVia:
      return "via";
  }
  return "unknown";
}

Phase Phase::direct(const JointState& start, const JointState& target, double duration) {
  return make(PhaseKind::kDirect, start, target, std::nullopt, duration);
}

Phase Phase::back_and_forth(const Eigen::VectorXd& q0, const Bounce& bounce, double duration) {
  return make(PhaseKind::kBackAndForth, JointState::at_rest(q0), JointState::at_rest(q0), bounce,
              duration);
}

Phase Phase::composite(const JointState& start, const JointState& target, const Bounce& bounce,
                       double duration) {
  return make(PhaseKind::kComposite, start, target, bounce, duration);
}

Phase Phase::approach(const Eigen::VectorXd& q0, const Eigen::VectorXd& q_app, double duration) {
  return make(PhaseKind::kApproach, JointState::at_rest(q0), JointState::at_rest(q_app),
              std::nullopt, duration);
}

Phase Phase::retreat(const Eigen::VectorXd& q0, const Eigen::VectorXd& q_ret, double duration) {
  return make(PhaseKind::kRetreat, JointState::at_rest(q0), JointState::at_rest(q_ret),
              std::nullopt, duration);
}

Phase Phase::make(PhaseKind kind, const JointState& start, const JointState& target,
                  const std::optional<Bounce>& bounce, double duration) {
  const std::string name(to_string(kind));
  if (!(duration > 0.0 && std::isfinite(duration)))
    throw std::invalid_argument("Phase::" + name + ": duration T = " + std::to_string(duration) +
                                " s should be positive and finite");
  const Eigen::Index n = start.q.size();
  if (n == 0) throw std::invalid_argument("Phase::" + name + ": no joints");
  const char* what = name.c_str();
  check_vector(what, "start.q", start.q, n);
  check_vector(what, "start.qd", start.qd, n);
  check_vector(what, "start.qdd", start.qdd, n);
  check_vector(what, "target.q", target.q, n);
  check_vector(what, "target.qd", target.qd, n);
  check_vector(what, "target.qdd", target.qdd, n);
  if (bounce) {
    check_vector(what, "bounce.q", bounce->q, n);
    back_and_forth_exponent(bounce->t_b);  // throws unless 0 < t_b < 1
  }

  Phase p;
  p.kind_ = kind;
  p.duration_ = duration;
  p.q0_ = start.q;
  p.q_target_ = target.q;
  p.qd0_ = start.qd;
  p.qdd0_ = start.qdd;
  p.qd_target_ = target.qd;
  p.qdd_target_ = target.qdd;
  p.bounce_ = bounce;
  if (bounce) p.amplitude_ = bounce->q - start.q;

  const double T = duration;
  const Eigen::VectorXd delta = target.q - start.q;
  auto& c = p.coeffs_;
  c.setZero(n, 6);
  c.col(0) = start.q;
  switch (kind) {
    case PhaseKind::kDirect:
    case PhaseKind::kComposite: {
      // (22) expanded in monomials; v = ωT and a = αT² are the BCs in τ units.
      const Eigen::VectorXd v0 = start.qd * T, v1 = target.qd * T;
      const Eigen::VectorXd a0 = start.qdd * (T * T), a1 = target.qdd * (T * T);
      c.col(1) = v0;
      c.col(2) = 0.5 * a0;
      c.col(3) = 10.0 * delta - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
      c.col(4) = -15.0 * delta + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
      c.col(5) = 6.0 * delta - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
      break;
    }
    case PhaseKind::kBackAndForth:
      p.q_target_ = start.q;  // it returns to θ₀
      break;
    case PhaseKind::kApproach:  // (26)'s start, a smooth stop: Δ(5τ/4 + 5τ³/2 − 5τ⁴ + 9τ⁵/4)
      c.col(1) = 1.25 * delta;
      c.col(3) = 2.5 * delta;
      c.col(4) = -5.0 * delta;
      c.col(5) = 2.25 * delta;
      break;
    case PhaseKind::kRetreat:  // (29): ⅓Δ(5τ⁴ − 2τ⁵)
      c.col(4) = (5.0 / 3.0) * delta;
      c.col(5) = (-2.0 / 3.0) * delta;
      break;
    case PhaseKind::kVia:  // built by Phase::via (via_phase.cpp), never here
      throw std::logic_error("Phase::make: a via phase is built by Phase::via");
  }
  return p;
}

Phase Phase::with_duration(double duration) const {
  if (kind_ == PhaseKind::kVia)
    return via(JointState{q0_, qd0_, qdd0_}, JointState{q_target_, qd_target_, qdd_target_}, via_q_,
               via_tau_, duration);
  return make(kind_, JointState{q0_, qd0_, qdd0_}, JointState{q_target_, qd_target_, qdd_target_},
              bounce_, duration);
}

double Phase::normalized_time(double t) const {
  const double slack = 1e-12 * duration_;
  if (!(t >= -slack && t <= duration_ + slack))
    throw std::out_of_range("Phase::evaluate: t = " + std::to_string(t) +
                            " s is outside [0, T = " + std::to_string(duration_) + " s]");
  if (t <= 0.0) return 0.0;
  if (t >= duration_) return 1.0;
  return t / duration_;
}

void Phase::evaluate(double t, JointSample& out) const {
  const double tau = normalized_time(t);
  const double T = duration_;
  const Eigen::Index n = q0_.size();
  out.t = t;
  out.q.resize(n);
  out.qd.resize(n);
  out.qdd.resize(n);
  out.qddd.resize(n);
  if (kind_ == PhaseKind::kVia) {
    double x = 0.0;
    const int s = piece_of(tau, x);
    const double hT = T * ((s == static_cast<int>(via_tau_.size()) ? 1.0 : via_tau_[s]) - (s == 0 ? 0.0 : via_tau_[s - 1]));
    const PowerRows r = power_rows(x);
    const auto& c = (*pieces_)[static_cast<size_t>(s)];
    out.q.noalias() = c * r.p0;
    out.qd.noalias() = c * (r.p1 / hT);
    out.qdd.noalias() = c * (r.p2 / (hT * hT));
    out.qddd.noalias() = c * (r.p3 / (hT * hT * hT));
    return;
  }
  const PowerRows r = power_rows(tau);
  out.q.noalias() = coeffs_ * r.p0;
  out.qd.noalias() = coeffs_ * (r.p1 / T);
  out.qdd.noalias() = coeffs_ * (r.p2 / (T * T));
  out.qddd.noalias() = coeffs_ * (r.p3 / (T * T * T));
  if (bounce_) {
    const ShapeDerivatives s = back_and_forth_shape(tau, bounce_->t_b);
    add_scaled(out.q, amplitude_, s.s);
    add_scaled(out.qd, amplitude_, s.ds / T);
    add_scaled(out.qdd, amplitude_, s.d2s / (T * T));
    add_scaled(out.qddd, amplitude_, s.d3s / (T * T * T));
  }
}

JointSample Phase::evaluate(double t) const {
  JointSample out;
  evaluate(t, out);
  return out;
}

JointMotion Phase::evaluate_joint(int joint, double t) const {
  if (joint < 0 || joint >= dof())
    throw std::out_of_range("Phase::evaluate_joint: joint " + std::to_string(joint) +
                            " is not in [0, " + std::to_string(dof()) + ")");
  const double tau = normalized_time(t);
  const double T = duration_;
  if (kind_ == PhaseKind::kVia) {
    JointSample s;
    evaluate(t, s);
    return {s.q[joint], s.qd[joint], s.qdd[joint], s.qddd[joint]};
  }
  const PowerRows r = power_rows(tau);
  const auto c = coeffs_.row(joint).transpose();
  JointMotion m;
  m.q = c.dot(r.p0);
  m.qd = c.dot(r.p1) / T;
  m.qdd = c.dot(r.p2) / (T * T);
  m.qddd = c.dot(r.p3) / (T * T * T);
  if (bounce_) {
    const ShapeDerivatives s = back_and_forth_shape(tau, bounce_->t_b);
    const double a = amplitude_[joint];
    m.q += scaled(a, s.s);
    m.qd += scaled(a, s.ds / T);
    m.qdd += scaled(a, s.d2s / (T * T));
    m.qddd += scaled(a, s.d3s / (T * T * T));
  }
  return m;
}

JointState Phase::start_state() const { return evaluate(0.0).state(); }

JointState Phase::end_state() const { return evaluate(duration_).state(); }

SampledTrajectory Phase::sample(int steps) const {
  if (steps < 1)
    throw std::invalid_argument("Phase::sample: steps = " + std::to_string(steps) +
                                " should be at least 1");
  Eigen::VectorXd times(steps + 1);
  // i/steps first, so that the last sample is exactly T.
  for (int i = 0; i <= steps; ++i)
    times[i] = duration_ * (static_cast<double>(i) / static_cast<double>(steps));
  return sample_at(times);
}

SampledTrajectory Phase::sample_at(const Eigen::VectorXd& times) const {
  const Eigen::Index m = times.size();
  const Eigen::Index n = q0_.size();
  SampledTrajectory s;
  s.t = times;
  s.q.resize(n, m);
  s.qd.resize(n, m);
  s.qdd.resize(n, m);
  s.qddd.resize(n, m);
  JointSample x;
  for (Eigen::Index j = 0; j < m; ++j) {
    evaluate(times[j], x);
    s.q.col(j) = x.q;
    s.qd.col(j) = x.qd;
    s.qdd.col(j) = x.qdd;
    s.qddd.col(j) = x.qddd;
  }
  return s;
}

}  // namespace hump
