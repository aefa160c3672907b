// The bounce posture NLP (17)–(20): folded joint-limit bounds, screened clearance constraints
// with analytic Jacobians (the solve and its re-check: bounce_solve.cpp). See
// docs/bounce-posture.md.
#include "hump/detail/bounce_posture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bounce_internal.hpp"
#include "displacement_bound.hpp"
#include "hump/robot/collision.hpp"
#include "hump/trajectory/closed_forms.hpp"

namespace hump {

using detail::pair_active;
using detail::pair_clearance;
using detail::ChainLink;
using detail::joint_chain;
using detail::point_displacement_bound;
using detail::point_displacement_weights;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Tolerance of the "direct movement within the true limits" check (rad).
constexpr double kLimitSlack = 1e-9;

std::string joint_label(int k) { return "joint " + std::to_string(k + 1); }

void require_size(const char* what, const Eigen::VectorXd& v, int n) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("BouncePostureProblem: ") + what + " has " +
                                std::to_string(v.size()) + " values, expected " +
                                std::to_string(n));
}

}  // namespace

BounceVariables bounce_variables(const RobotModel& robot, MovementType type,
                                 const Eigen::VectorXd& q0) {
  const int dof = robot.dof(), arm = robot.arm_dof();
  if (q0.size() != dof)
    throw std::invalid_argument("bounce_variables: θ₀ has " + std::to_string(q0.size()) +
                                " values, expected " + std::to_string(dof));
  const bool fingers = type == MovementType::kPick && robot.hand_kind == HandKind::kBarrett;
  const int n = type == MovementType::kMove ? dof : fingers ? arm + 1 : arm;
  BounceVariables v;
  v.map = Eigen::MatrixXd::Zero(dof, n);
  v.offset = Eigen::VectorXd::Zero(dof);
  for (int k = 0; k < arm; ++k) {
    v.map(k, k) = 1.0;
    v.names.push_back(joint_label(k));
  }
  switch (type) {
    case MovementType::kMove:
      for (int k = arm; k < dof; ++k) {
        v.map(k, k) = 1.0;
        v.names.push_back(joint_label(k));
      }
      break;
    case MovementType::kPlace:  // the hand holds the object: no finger motion at all
      v.offset.tail(robot.hand_dof()) = q0.tail(robot.hand_dof());
      break;
    case MovementType::kPick:  // spread 0 (offset), the three flexions on one variable
      if (robot.hand_kind != HandKind::kBarrett) break;  // fixed fingers: nothing to move
      for (int f = 0; f < 3; ++f) v.map(robot.finger_index(f), arm) = 1.0;
      v.names.push_back("fingers");
      break;
  }
  return v;
}

BounceSpec make_bounce_spec(const RobotModel& robot, const PlannerSettings& settings,
                            MovementType type, const Eigen::VectorXd& q0, int steps) {
  BounceSpec s;
  s.steps = steps;
  s.t_b = settings.bounce_time;
  s.lambda = settings.lambda;
  s.q_min = robot.q_min;
  s.q_max = robot.q_max;
  s.limit_margin = settings.limit_margin;
  s.variables = bounce_variables(robot, type, q0);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Construction: samples, folded bounds, screening, structure.

BouncePostureProblem::BouncePostureProblem(const Kinematics& kin, const ClearanceSet& clearances,
                                           const Phase& direct, const BounceSpec& spec)
    : kin_(kin), clearances_(clearances), spec_(spec) {
  const int dof = kin.dof();
  const BounceVariables& v = spec_.variables;
  if (direct.dof() != dof)
    throw std::invalid_argument("BouncePostureProblem: the direct phase has " +
                                std::to_string(direct.dof()) + " joints, the robot " +
                                std::to_string(dof));
  if (direct.kind() != PhaseKind::kDirect)
    throw std::invalid_argument("BouncePostureProblem: expected a direct phase (22), got " +
                                std::string(to_string(direct.kind())));
  if (spec_.steps < 1 || spec_.substeps < 1)
    throw std::invalid_argument("BouncePostureProblem: steps = " + std::to_string(spec_.steps) +
                                " and substeps = " + std::to_string(spec_.substeps) +
                                " should be ≥ 1");
  back_and_forth_exponent(spec_.t_b);  // throws unless 0 < t_b < 1
  require_size("q_min", spec_.q_min, dof);
  require_size("q_max", spec_.q_max, dof);
  require_size("variables.offset", v.offset, dof);
  if (v.dof() != dof || v.variables() < 1)
    throw std::invalid_argument("BouncePostureProblem: variables.map is " +
                                std::to_string(v.dof()) + " × " + std::to_string(v.variables()) +
                                ", expected " + std::to_string(dof) + " × (≥ 1)");
  for (int k = 0; k < dof; ++k) {
    int nonzeros = 0;
    for (int j = 0; j < v.variables(); ++j) {
      if (v.map(k, j) < 0.0)
        throw std::invalid_argument("BouncePostureProblem: variables.map(" + std::to_string(k) +
                                    ", " + std::to_string(j) + ") is negative");
      if (v.map(k, j) > 0.0) ++nonzeros;
    }
    if (nonzeros > 1)
      throw std::invalid_argument("BouncePostureProblem: joint " + std::to_string(k + 1) +
                                  " depends on more than one variable");
    if (!(std::isfinite(spec_.q_min[k]) && std::isfinite(spec_.q_max[k]) &&
          spec_.q_min[k] <= spec_.q_max[k]))
      throw std::invalid_argument("BouncePostureProblem: limits of joint " + std::to_string(k + 1) +
                                  " are not a finite interval");
  }
  lambda_ = spec_.lambda.size() == 0 ? Eigen::VectorXd::Ones(dof) : spec_.lambda;
  require_size("lambda", lambda_, dof);
  if ((lambda_.array() < 0.0).any())
    throw std::invalid_argument("BouncePostureProblem: λ must be ≥ 0");
  if (!(spec_.screening_margin >= 0.0) || !(spec_.working_band >= 0.0))
    throw std::invalid_argument(
        "BouncePostureProblem: screening_margin and working_band must be ≥ 0");

  // Constraint samples τ_j and the direct movement there.
  q0_ = direct.start_position();
  const int intervals = spec_.steps * spec_.substeps;
  const SampledTrajectory d = direct.sample(intervals);
  direct_ = d.q;
  for (int j = 0; j <= intervals; ++j) {
    const double tau = static_cast<double>(j) / intervals;
    tau_.push_back(tau);
    shape_.push_back(back_and_forth_shape(tau, spec_.t_b).s);
  }
  double peak = 0.0;
  for (double s : shape_) peak = std::max(peak, std::abs(s));
  // The full repair margin wherever the back-and-forth term is at least a quarter of its
  // peak, tapering to 0 at the ends, where it vanishes and no θ_b moves the composite.
  for (double s : shape_)
    floor_.push_back(peak > 0.0 ? spec_.constraint_floor * std::min(1.0, 4.0 * std::abs(s) / peak)
                                : 0.0);
  if (!(spec_.floor_slack >= 0.0))
    throw std::invalid_argument("BouncePostureProblem: floor_slack must be ≥ 0");

  fold_limits();
  map_bounds();
  screen();
  data_.assign(tau_.size(), kin_.make_data());
  if (clearances_.upright())
    for (int j = 1; j + 1 < samples(); ++j)
      if (shape_[j] > 0.0) upright_samples_.push_back(j);
  working_.resize(screened_.size());
  for (size_t r = 0; r < screened_.size(); ++r) working_[r] = static_cast<int>(r);
  build_structure();
}

// (18) at every sample and (20), folded into bounds on θ_b. The composite q_j = d_j + s_j·A
// (A = θ_b − θ₀, s_j ≥ 0) lies in [L, U] iff (L − d_j)/s_j ≤ A ≤ (U − d_j)/s_j where s_j > 0;
// where s_j = 0 it is the direct sample, independent of θ_b.
void BouncePostureProblem::fold_limits() {
  const int dof = kin_.dof();
  limit_lo_.resize(dof);
  limit_hi_.resize(dof);
  theta_lo_.resize(dof);
  theta_hi_.resize(dof);
  std::ostringstream why;
  for (int k = 0; k < dof; ++k) {
    const double m = spec_.q_min[k], M = spec_.q_max[k];
    const double d_min = direct_.row(k).minCoeff(), d_max = direct_.row(k).maxCoeff();
    // The margin, relaxed to the direct movement's own extreme (never past the true limit).
    limit_lo_[k] = std::max(m, std::min(m + spec_.limit_margin, d_min));
    limit_hi_[k] = std::min(M, std::max(M - spec_.limit_margin, d_max));
    double lo = limit_lo_[k], hi = limit_hi_[k];  // (20)
    for (int j = 0; j < samples(); ++j) {
      const double s = shape_[j], dj = direct_(k, j);
      if (s == 0.0) {
        if ((dj < m - kLimitSlack || dj > M + kLimitSlack) && setup_ == BounceSetup::kOk) {
          setup_ = BounceSetup::kDirectOutOfLimits;
          why << "the direct movement puts " << joint_label(k) << " at " << dj
              << " rad at τ = " << tau_[j] << ", outside its limits [" << m << ", " << M
              << "] rad, where no bounce can change it";
        }
        continue;
      }
      double lo_j = limit_lo_[k], hi_j = limit_hi_[k];
      if (spec_.keep_from_limits) {
        lo_j = std::max(lo_j, std::min(m + spec_.limit_margin, dj));
        hi_j = std::min(hi_j, std::max(M - spec_.limit_margin, dj));
      }
      double a = (lo_j - dj) / s, b = (hi_j - dj) / s;
      if (s < 0.0) std::swap(a, b);
      lo = std::max(lo, q0_[k] + a);
      hi = std::min(hi, q0_[k] + b);
    }
    theta_lo_[k] = lo;
    theta_hi_[k] = hi;
  }
  setup_message_ = why.str();
}

// Folded bounds → bounds on y; fixed joints must lie in theirs. Then the least-cost y.
void BouncePostureProblem::map_bounds() {
  const BounceVariables& v = spec_.variables;
  const int n = v.variables();
  y_lo_ = Eigen::VectorXd::Constant(n, -kInf);
  y_hi_ = Eigen::VectorXd::Constant(n, kInf);
  std::ostringstream why;
  for (int k = 0; k < v.dof(); ++k) {
    const int j = variable_of_joint(k);
    const double c_k = v.offset[k];
    if (j < 0) {
      // Fixed joint: θ_b,k = offset_k must satisfy its folded bounds.
      if (!(c_k >= theta_lo_[k] - 1e-12 && c_k <= theta_hi_[k] + 1e-12) && why.tellp() == 0)
        why << joint_label(k) << " is fixed at " << c_k
            << " rad in the bounce posture, outside the range [" << theta_lo_[k] << ", "
            << theta_hi_[k] << "] rad that keeps every sample within the joint limits";
      continue;
    }
    y_lo_[j] = std::max(y_lo_[j], (theta_lo_[k] - c_k) / v.map(k, j));
    y_hi_[j] = std::min(y_hi_[j], (theta_hi_[k] - c_k) / v.map(k, j));
  }
  for (int j = 0; j < n; ++j)
    if (y_lo_[j] > y_hi_[j] && why.tellp() == 0)
      why << "no value of " << v.names[static_cast<size_t>(j)]
          << " keeps every sample within the joint limits: its bounds are [" << y_lo_[j] << ", "
          << y_hi_[j] << "] rad";
  if (why.tellp() != 0 || setup_ != BounceSetup::kOk) {
    if (setup_ == BounceSetup::kOk) {
      setup_ = BounceSetup::kLimitsInfeasible;
      setup_message_ = why.str();
    }
    y_least_ = y0_ = variables_of(q0_);
    return;
  }
  // The cost is separable in y, so clamping each minimiser gives the bounded minimiser.
  y_least_ = variables_of(q0_).cwiseMax(y_lo_).cwiseMin(y_hi_);
  y0_ = y_least_;
  if (spec_.start_posture.size() != 0) {
    require_size("start_posture", spec_.start_posture, v.dof());
    set_start(variables_of(spec_.start_posture));
  }
}

int BouncePostureProblem::variable_of_joint(int k) const {
  const BounceVariables& v = spec_.variables;
  for (int c = 0; c < v.variables(); ++c)
    if (v.map(k, c) > 0.0) return c;
  return -1;
}

Eigen::VectorXd BouncePostureProblem::variables_of(const Eigen::VectorXd& theta_b) const {
  // Per variable: Σ λ m (θ_b − c) / Σ λ m² over its joints (plain mean if every λ is 0).
  const BounceVariables& v = spec_.variables;
  const int n = v.variables();
  Eigen::VectorXd num = Eigen::VectorXd::Zero(n), den = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd plain = Eigen::VectorXd::Zero(n), count = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < v.dof(); ++k) {
    const int j = variable_of_joint(k);
    if (j < 0) continue;
    const double m = v.map(k, j), e = theta_b[k] - v.offset[k];
    num[j] += lambda_[k] * m * e;
    den[j] += lambda_[k] * m * m;
    plain[j] += e / m;
    count[j] += 1.0;
  }
  Eigen::VectorXd y(n);
  for (int j = 0; j < n; ++j)
    y[j] = den[j] > 0.0 ? num[j] / den[j] : count[j] > 0.0 ? plain[j] / count[j] : 0.0;
  return y;
}

// Keeps the (sample, pair) combinations that some θ_b within the bounds could bring within the
// clearance: g(q) ≥ g(d_j) − D where D bounds the sphere centre's displacement (the signed
// distance is 1-Lipschitz). A pair with g(d_j) + D < 0 is short for every θ_b: a certificate
// of infeasibility.
void BouncePostureProblem::screen() {
  const int dof = kin_.dof(), n_spheres = static_cast<int>(clearances_.spheres().size());
  const int n_pairs = clearances_.size();
  displacement_ = Eigen::MatrixXd::Zero(samples(), n_spheres);
  weights_.setZero(static_cast<Eigen::Index>(samples()) * n_spheres, dof);
  direct_g_ = Eigen::MatrixXd::Constant(samples(), n_pairs, std::nan(""));
  screened_.clear();
  candidates_ = 0;
  if (setup_ != BounceSetup::kOk) return;  // no bounds to screen with

  // Largest |θ_b,k − θ₀,k| over the bounds, per joint.
  Eigen::VectorXd reach(dof);
  const BounceVariables& v = spec_.variables;
  for (int k = 0; k < dof; ++k) {
    const int j = variable_of_joint(k);
    if (j < 0) {
      reach[k] = std::abs(v.offset[k] - q0_[k]);
    } else {
      const double a = v.offset[k] + v.map(k, j) * y_lo_[j] - q0_[k];
      const double b = v.offset[k] + v.map(k, j) * y_hi_[j] - q0_[k];
      reach[k] = std::max(std::abs(a), std::abs(b));
    }
  }

  std::vector<std::vector<ChainLink>> chain_a(n_spheres), chain_b(n_spheres);
  for (int s = 0; s < n_spheres; ++s) {
    chain_a[s] = joint_chain(kin_, clearances_.spheres()[s].a.frame);
    chain_b[s] = joint_chain(kin_, clearances_.spheres()[s].b.frame);
  }

  KinematicsData data = kin_.make_data();
  std::ostringstream why;
  for (int j = 1; j + 1 < samples(); ++j) {
    kin_.forward(direct_.col(j), data);
    const Eigen::VectorXd move = std::abs(shape_[j]) * reach;
    for (int s = 0; s < n_spheres; ++s) {
      const CollisionSphere& sp = clearances_.spheres()[s];
      double bound = 0.0;
      double* w = weights_.row(static_cast<Eigen::Index>(j) * n_spheres + s).data();
      if (sp.u != 1.0) {
        const Eigen::Vector3d p = data.X_WF[sp.a.frame] * sp.a.offset_F;
        bound += std::abs(1.0 - sp.u) * point_displacement_bound(data, chain_a[s], p, move);
        point_displacement_weights(data, chain_a[s], p, move, std::abs(1.0 - sp.u), w);
      }
      if (sp.u != 0.0) {
        const Eigen::Vector3d p = data.X_WF[sp.b.frame] * sp.b.offset_F;
        bound += std::abs(sp.u) * point_displacement_bound(data, chain_b[s], p, move);
        point_displacement_weights(data, chain_b[s], p, move, std::abs(sp.u), w);
      }
      // Rounding allowance: the bound is a sum of norms of rounded vectors.
      displacement_(j, s) = bound * (1.0 + 1e-9) + 1e-12;
    }
    for (int k = 0; k < n_pairs; ++k) {
      const ClearancePair& p = clearances_.pairs()[k];
      // Self pairs (hand / upper arm) are left to the dense check of the composite.
      if (p.self() || !pair_active(p, tau_[j])) continue;
      ++candidates_;
      const double g =
          pair_clearance(clearances_, k, sphere_center(data, clearances_.spheres()[p.sphere]));
      direct_g_(j, k) = g;
      const double D = displacement_(j, p.sphere);
      const double required = floor_[j] + spec_.floor_slack;
      if (g + D < required && setup_ == BounceSetup::kOk) {
        setup_ = BounceSetup::kClearanceInfeasible;
        why << "no collision-free bounce posture: " << clearances_.pair_name(k)
            << " is short at τ = " << tau_[j] << " for every bounce posture within the bounds ("
            << "clearance " << g << " m on the direct movement, which the bounce can change by "
            << "at most " << D << " m; required " << required << " m)";
        setup_message_ = why.str();
      }
      if (g - D <= required + spec_.screening_margin) screened_.push_back({j, k});
    }
  }
}

void BouncePostureProblem::build_structure() {
  const int n_spheres = static_cast<int>(clearances_.spheres().size());
  const BounceVariables& v = spec_.variables;
  // Variables that move each sphere: those driving a joint of its chains.
  std::vector<std::vector<int>> sphere_columns(n_spheres);
  for (int s = 0; s < n_spheres; ++s) {
    const CollisionSphere& sp = clearances_.spheres()[s];
    std::vector<bool> joint_used(static_cast<size_t>(kin_.dof()), false);
    if (sp.u != 1.0)
      for (const ChainLink& l : joint_chain(kin_, sp.a.frame)) joint_used[l.joint] = true;
    if (sp.u != 0.0)
      for (const ChainLink& l : joint_chain(kin_, sp.b.frame)) joint_used[l.joint] = true;
    for (int c = 0; c < v.variables(); ++c)
      for (int k = 0; k < kin_.dof(); ++k)
        if (joint_used[k] && v.map(k, c) > 0.0) {
          sphere_columns[s].push_back(c);
          break;
        }
  }
  pair_columns_.assign(static_cast<size_t>(clearances_.size()), {});
  for (int k = 0; k < clearances_.size(); ++k)
    pair_columns_[k] = sphere_columns[clearances_.pairs()[k].sphere];
  if (clearances_.upright()) {
    std::vector<bool> joint_used(static_cast<size_t>(kin_.dof()), false);
    for (const ChainLink& l : joint_chain(kin_, clearances_.upright()->frame)) joint_used[l.joint] = true;
    for (int c = 0; c < v.variables(); ++c)
      for (int k = 0; k < kin_.dof(); ++k)
        if (joint_used[k] && v.map(k, c) > 0.0) {
          upright_columns_.push_back(c);
          break;
        }
  }
  update_working_structure();
}

// Built when a solver asks (once per solve), not per working set: the constructor's working
// set of every screened row (thousands on the toy pick's repair) was built and thrown away.
SparsityPattern BouncePostureProblem::jacobian_structure() const {
  SparsityPattern structure;
  for (int r = 0; r < clearance_rows(); ++r)
    for (int c : pair_columns_[working(r).pair]) {
      structure.rows.push_back(r);
      structure.cols.push_back(c);
    }
  for (int r = clearance_rows(); r < num_constraints(); ++r)
    for (int c : upright_columns_) {
      structure.rows.push_back(r);
      structure.cols.push_back(c);
    }
  return structure;
}

void BouncePostureProblem::update_working_structure() {
  std::vector<bool> used(tau_.size(), false);
  for (int r = 0; r < clearance_rows(); ++r) used[working(r).sample] = true;
  for (int j : upright_samples_) used[j] = true;
  active_samples_.clear();
  for (int j = 0; j < samples(); ++j)
    if (used[j]) active_samples_.push_back(j);
  // The frames the working rows read: their spheres' (both ends) and the upright frame.
  std::vector<int> leaves;
  for (int r = 0; r < clearance_rows(); ++r) {
    const CollisionSphere& sp = clearances_.spheres()[clearances_.pairs()[working(r).pair].sphere];
    leaves.push_back(sp.a.frame);
    leaves.push_back(sp.b.frame);
  }
  if (!upright_samples_.empty()) leaves.push_back(clearances_.upright()->frame);
  frames_used_ = kin_.frames_up_to(leaves);
  y_ = Eigen::VectorXd();  // forget the cached point
  jacobian_current_ = false;
}

void BouncePostureProblem::set_working_set(std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  for (int i : indices)
    if (i < 0 || i >= static_cast<int>(screened_.size()))
      throw std::out_of_range("BouncePostureProblem::set_working_set: index " + std::to_string(i) +
                              " outside [0, " + std::to_string(screened_.size()) + ")");
  working_ = std::move(indices);
  update_working_structure();
}

void BouncePostureProblem::set_start(const Eigen::VectorXd& y) {
  if (y.size() != num_variables())
    throw std::invalid_argument("BouncePostureProblem::set_start: y has " +
                                std::to_string(y.size()) + " values, expected " +
                                std::to_string(num_variables()));
  y0_ = y.cwiseMax(y_lo_).cwiseMin(y_hi_);
}

Eigen::VectorXd BouncePostureProblem::screened_clearances(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd theta_b = bounce_posture(y);
  Eigen::VectorXd g(static_cast<Eigen::Index>(screened_.size()));
  KinematicsData data = kin_.make_data();
  int current = -1;
  for (size_t r = 0; r < screened_.size(); ++r) {
    const BounceConstraint& c = screened_[r];  // ordered by sample
    if (c.sample != current) kin_.forward(composite(c.sample, theta_b), data);
    current = c.sample;
    g[static_cast<Eigen::Index>(r)] = pair_clearance(
        clearances_, c.pair,
        sphere_center(data, clearances_.spheres()[clearances_.pairs()[c.pair].sphere]));
  }
  return g;
}

Eigen::VectorXd BouncePostureProblem::upright_values(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd theta_b = bounce_posture(y);
  Eigen::VectorXd c(static_cast<Eigen::Index>(upright_samples_.size()));
  KinematicsData data = kin_.make_data();
  for (size_t i = 0; i < upright_samples_.size(); ++i) {
    kin_.forward(composite(upright_samples_[i], theta_b), data);
    c[static_cast<Eigen::Index>(i)] = clearances_.upright_value(data);
  }
  return c;
}

double BouncePostureProblem::displacement_at(int sample, int sphere,
                                             const Eigen::VectorXd& theta_b) const {
  const auto n_spheres = static_cast<Eigen::Index>(clearances_.spheres().size());
  const double moved = std::abs(shape_[sample]) *
                       weights_.row(sample * n_spheres + sphere).dot((theta_b - q0_).cwiseAbs());
  // Rounding allowance, as for displacement_bound.
  return moved * (1.0 + 1e-9) + 1e-12;
}

Eigen::VectorXd BouncePostureProblem::screened_excess(const Eigen::VectorXd& y,
                                                      double exact_below) const {
  const Eigen::VectorXd theta_b = bounce_posture(y);
  const Eigen::VectorXd change = (theta_b - q0_).cwiseAbs();
  const auto n_spheres = static_cast<Eigen::Index>(clearances_.spheres().size());
  Eigen::VectorXd g(static_cast<Eigen::Index>(screened_.size()));
  KinematicsData data = kin_.make_data();
  int current = -1;
  for (size_t r = 0; r < screened_.size(); ++r) {
    const BounceConstraint& c = screened_[r];  // ordered by sample
    const int sphere = clearances_.pairs()[c.pair].sphere;
    // g is 1-Lipschitz in the sphere's centre: g ≥ g(d_j) − how far the centre moved.
    const double moved = std::abs(shape_[c.sample]) *
                         weights_.row(c.sample * n_spheres + sphere).dot(change);
    const double lower = direct_g_(c.sample, c.pair) - (moved * (1.0 + 1e-9) + 1e-12) -
                         floor_[c.sample];
    if (lower > exact_below) {
      g[static_cast<Eigen::Index>(r)] = lower;
      continue;
    }
    if (c.sample != current) kin_.forward(composite(c.sample, theta_b), data);
    current = c.sample;
    g[static_cast<Eigen::Index>(r)] =
        pair_clearance(clearances_, c.pair, sphere_center(data, clearances_.spheres()[sphere])) -
        floor_[c.sample];
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// NLP callbacks.

void BouncePostureProblem::bounds(Eigen::Ref<Eigen::VectorXd> x_lower,
                                  Eigen::Ref<Eigen::VectorXd> x_upper,
                                  Eigen::Ref<Eigen::VectorXd> g_lower,
                                  Eigen::Ref<Eigen::VectorXd> g_upper) const {
  x_lower = y_lo_;
  x_upper = y_hi_;
  for (int r = 0; r < clearance_rows(); ++r)
    g_lower[r] = floor_[working(r).sample] + spec_.floor_slack;
  for (int r = clearance_rows(); r < num_constraints(); ++r) g_lower[r] = spec_.floor_slack;
  g_upper.setConstant(kNlpInfinity);
}

Eigen::VectorXd BouncePostureProblem::composite(int sample, const Eigen::VectorXd& theta_b) const {
  return direct_.col(sample) + shape_[sample] * (theta_b - q0_);
}

void BouncePostureProblem::new_point(const Eigen::VectorXd& y) {
  if (y.size() != num_variables())
    throw std::invalid_argument("BouncePostureProblem::new_point: y has " +
                                std::to_string(y.size()) + " values, expected " +
                                std::to_string(num_variables()));
  y_ = y;
  theta_b_ = bounce_posture(y);
  for (int j : active_samples_) kin_.forward(composite(j, theta_b_), data_[j], frames_used_);
  g_.resize(num_constraints());
  distance_gradients_.resize(static_cast<size_t>(clearance_rows()));
  for (int r = 0; r < clearance_rows(); ++r) {
    const BounceConstraint& c = working(r);
    const ClearancePair& p = clearances_.pairs()[c.pair];
    const Obstacle& o = clearances_.obstacles()[p.obstacle];
    const CollisionSphere& sp = clearances_.spheres()[p.sphere];
    // pair_clearance, keeping the distance's gradient for the Jacobian at this point.
    const SignedDistance sd = signed_distance(o.shape, o.X_WO, sphere_center(data_[c.sample], sp));
    g_[r] = sd.distance - sp.radius - p.clearance;
    distance_gradients_[static_cast<size_t>(r)] = sd.gradient;
  }
  for (size_t i = 0; i < upright_samples_.size(); ++i)
    g_[clearance_rows() + static_cast<int>(i)] = clearances_.upright_value(data_[upright_samples_[i]]);
  jacobian_current_ = false;
}

double BouncePostureProblem::objective() {
  // (16) over the joints that depend on y: the fixed ones add a constant.
  double f = 0.0;
  for (int k = 0; k < kin_.dof(); ++k)
    if (spec_.variables.map.row(k).any()) {
      const double e = theta_b_[k] - q0_[k];
      f += lambda_[k] * e * e;
    }
  return f;
}

void BouncePostureProblem::gradient(Eigen::Ref<Eigen::VectorXd> grad) {
  const Eigen::VectorXd w = 2.0 * lambda_.cwiseProduct(theta_b_ - q0_);
  grad = spec_.variables.map.transpose() * w;
}

void BouncePostureProblem::constraints(Eigen::Ref<Eigen::VectorXd> g) { g = g_; }

void BouncePostureProblem::evaluate_jacobians() {
  const int dof = kin_.dof();
  g_rows_.resize(static_cast<size_t>(num_constraints()));
  for (size_t i = 0; i < upright_samples_.size(); ++i) {
    const int j = upright_samples_[i];
    Eigen::RowVectorXd row(dof);
    clearances_.upright_gradient(kin_, data_[j], row);
    g_rows_[static_cast<size_t>(clearance_rows()) + i] = shape_[j] * row;  // dq_j/dθ_b = s_j·I
  }
  // One sphere Jacobian per (sample, sphere): a sphere's rows against several obstacles
  // share it. Rows are in sample order, so the cache holds one sample's spheres at a time.
  const auto n_spheres = clearances_.spheres().size();
  sphere_jacobians_.resize(n_spheres, Eigen::Matrix3Xd(3, dof));
  sphere_jacobian_sample_.assign(n_spheres, -1);
  for (int r = 0; r < clearance_rows(); ++r) {
    const BounceConstraint& c = working(r);
    const ClearancePair& p = clearances_.pairs()[c.pair];
    const auto s = static_cast<size_t>(p.sphere);
    Eigen::Matrix3Xd& Js = sphere_jacobians_[s];
    if (sphere_jacobian_sample_[s] != c.sample) {
      sphere_jacobian(kin_, data_[c.sample], clearances_.spheres()[s], Js);
      sphere_jacobian_sample_[s] = c.sample;
    }
    // dg/dθ_b = ∇dᵀ · J_centre(q_j) · s_j   (dq_j/dθ_b = s_j·I), ∇d kept by new_point
    g_rows_[r] = shape_[c.sample] * (distance_gradients_[static_cast<size_t>(r)].transpose() * Js);
  }
  jacobian_current_ = true;
}

void BouncePostureProblem::jacobian_values(Eigen::Ref<Eigen::VectorXd> values) {
  if (!jacobian_current_) evaluate_jacobians();
  const Eigen::MatrixXd& M = spec_.variables.map;
  Eigen::Index e = 0;
  for (int r = 0; r < clearance_rows(); ++r)
    for (int c : pair_columns_[working(r).pair])
      values[e++] = g_rows_[r].dot(M.col(c));  // chain rule through θ_b = offset + M·y
  for (int r = clearance_rows(); r < num_constraints(); ++r)
    for (int c : upright_columns_) values[e++] = g_rows_[r].dot(M.col(c));
}

std::string BouncePostureProblem::constraint_name(int index) const {
  std::ostringstream out;
  if (index >= clearance_rows()) {
    const int j = upright_samples_.at(static_cast<size_t>(index - clearance_rows()));
    out << clearances_.upright()->object << " upright at sample " << j << " (τ = " << tau_[j] << ")";
    return out.str();
  }
  const BounceConstraint& c = working(index);
  out << "clearance " << clearances_.pair_name(c.pair) << " at sample " << c.sample
      << " (τ = " << tau_[c.sample] << ")";
  return out.str();
}

double BouncePostureProblem::displacement_bound(int sample, int sphere) const {
  return displacement_(sample, sphere);
}

double BouncePostureProblem::direct_clearance(int sample, int pair) const {
  return direct_g_(sample, pair);
}

}  // namespace hump
