#include "hump/plan/target_posture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "hump/robot/collision.hpp"
#include "hump/scene/clearance.hpp"

namespace hump {

namespace {

// Slack of the re-check after a solve, in the constraints' units (m, dimensionless).
constexpr double kCheckSlack = 1e-6;
// Constraint generation: a pair joins the solve once its g falls below this (m) at the start
// or at an answer; at most this many solves.
constexpr double kScreenDistance = 0.05;
constexpr int kMaxRounds = 8;

Eigen::Isometry3d translated(const Eigen::Isometry3d& X_WT, const LinearMotion& motion, double sign,
                             const char* what) {
  const double norm = motion.direction_T.norm();
  if (!(norm > 0.0) || !std::isfinite(norm))
    throw std::invalid_argument(std::string(what) + ": direction must be a non-zero vector");
  if (!(motion.distance >= 0.0))
    throw std::invalid_argument(std::string(what) + ": distance " +
                                std::to_string(motion.distance) + " m must be ≥ 0");
  Eigen::Isometry3d X = X_WT;
  X.translation() += sign * motion.distance * (X_WT.linear() * motion.direction_T / norm);
  return X;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

bool pose_holds(const TargetPostureCheck& c, const PlannerSettings& s) {
  // The position box allows each component tol/√3 (+ the solver's violation), so the norm
  // gets √3 times the slack.
  return c.position_error <= s.position_tolerance + std::sqrt(3.0) * kCheckSlack &&
         c.orientation_error <= s.orientation_tolerance + kCheckSlack &&
         c.limit_violation <= kCheckSlack && c.tilt_excess <= kCheckSlack;
}

bool clearances_hold(const TargetPostureCheck& c) { return c.min_clearance >= -kCheckSlack; }

std::string describe(const TargetPostureCheck& c, const ClearanceSet& set) {
  std::string s = "position error " + fmt(c.position_error * 1e3) + " mm, orientation error " +
                  fmt(c.orientation_error);
  if (c.min_clearance_pair >= 0)
    s += ", smallest clearance " + fmt(c.min_clearance * 1e3) + " mm (" +
         set.pair_name(c.min_clearance_pair) + ")";
  if (c.limit_violation > 0.0) s += ", joint limits exceeded by " + fmt(c.limit_violation) + " rad";
  if (c.tilt_excess > 0.0)
    s += ", " + set.upright()->object + " tilts " + fmt(c.tilt * 180.0 / std::numbers::pi) +
         " deg, more than its " + fmt(set.upright()->max_tilt * 180.0 / std::numbers::pi);
  return s;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

// A URDF robot's self pairs: every sphere of one link of a pair against every sphere of the
// other, and what the hand holds (spheres from robot_spheres on) against every link off the
// hand. Two spheres that overlap at the home posture, or at a posture of
// shapes.clear_postures, are left out: sphere models of links a joint or two apart often do
// (the UR5's wrist_2_link and its force sensor), where the true shapes keep clear; verify
// checks those pairs on the true shapes.
void add_self_pairs(const RobotModel& robot, const Kinematics& kin, ClearanceSet& set,
                    int robot_spheres, int total, double clearance) {
  // The sphere centres at home and at every posture known clear of self-collision.
  std::vector<KinematicsData> clear;
  kin.forward(robot.home, clear.emplace_back(kin.make_data()));
  for (const Eigen::VectorXd& q : robot.shapes.clear_postures)
    if (q.size() == robot.dof()) kin.forward(q, clear.emplace_back(kin.make_data()));
  const std::vector<CollisionSphere>& spheres = set.spheres();
  auto overlap_where_clear = [&](int s, int t) {
    return std::any_of(clear.begin(), clear.end(), [&](const KinematicsData& d) {
      return (sphere_center(d, spheres[s]) - sphere_center(d, spheres[t])).norm() <
             spheres[s].radius + spheres[t].radius + clearance;
    });
  };
  for (const auto& [first, second] : robot.shapes.self_pairs)
    for (int s = 0; s < robot_spheres; ++s) {
      if (spheres[s].link != first) continue;
      for (int t = 0; t < robot_spheres; ++t) {
        if (spheres[t].link != second || overlap_where_clear(s, t)) continue;
        ClearancePair pair{s, 0, clearance};
        pair.other_sphere = t;
        set.add_pair(pair);
      }
    }
  for (int s = robot_spheres; s < total; ++s)
    for (int t = 0; t < robot_spheres; ++t) {
      if (kin.is_hand_frame(spheres[t].a.frame)) continue;
      ClearancePair pair{s, 0, clearance};
      pair.other_sphere = t;
      set.add_pair(pair);
    }
}

}  // namespace

// ---- Required palm poses --------------------------------------------------------------------

Eigen::Isometry3d palm_pose_for_target(const Eigen::Isometry3d& X_WT, double palm_distance) {
  Eigen::Isometry3d X_WP = X_WT;
  X_WP.translation() -= palm_distance * X_WT.linear().col(2);
  return X_WP;
}

Eigen::Isometry3d approach_start_pose(const Eigen::Isometry3d& X_WT, const LinearMotion& approach) {
  return translated(X_WT, approach, -1.0, "approach_start_pose");
}

Eigen::Isometry3d retreat_end_pose(const Eigen::Isometry3d& X_WT, const LinearMotion& retreat) {
  return translated(X_WT, retreat, +1.0, "retreat_end_pose");
}

// ---- Clearance pairs ------------------------------------------------------------------------

namespace {

// Room (m) a posture keeps from the clearance a held sphere has at a required palm pose: the
// posture reaches the pose only within the position tolerance.
constexpr double kHeldSupportSlack = 5e-4;

// The clearance of a held sphere (fixed in the palm frame) from a support: ζ, but no more than
// it has at each of `palm_poses`, less the slack; negative where the sphere already overlaps
// the support there (it may go no deeper than it must).
double held_support_clearance(const CollisionSphere& sphere, const Obstacle& support,
                              const std::vector<Eigen::Isometry3d>& palm_poses, double clearance) {
  const Eigen::Vector3d centre_P = (1.0 - sphere.u) * sphere.a.offset_F + sphere.u * sphere.b.offset_F;
  for (const Eigen::Isometry3d& X_WP : palm_poses) {
    const double room =
        signed_distance(support.shape, support.X_WO, X_WP * centre_P).distance - sphere.radius;
    clearance = std::min(clearance, room - kHeldSupportSlack);
  }
  return clearance;
}

}  // namespace

ClearanceSet make_target_clearances(const RobotModel& robot, const Scene& scene,
                                    const TargetClearanceSpec& spec,
                                    const PlannerSettings& settings) {
  const double obstacle_clearance = spec.obstacle_clearance.value_or(settings.obstacle_clearance);
  for (double c : {obstacle_clearance, settings.body_clearance, settings.target_clearance})
    if (!(c >= 0.0) || !std::isfinite(c))
      throw std::invalid_argument("make_target_clearances: clearance " + std::to_string(c) +
                                  " m must be finite and ≥ 0");
  if (!spec.target_object.empty() && scene.find_object(spec.target_object) == nullptr)
    throw std::invalid_argument("make_target_clearances: no object '" + spec.target_object +
                                "' in the scene");
  if (!spec.target_object.empty() && spec.target_object == spec.held_object)
    throw std::invalid_argument("make_target_clearances: '" + spec.target_object +
                                "' cannot be both the target and the held object");

  const Kinematics kin(robot);
  std::vector<CollisionSphere> spheres = make_collision_spheres(robot, kin);
  const int robot_spheres = static_cast<int>(spheres.size());
  // Palm and finger spheres hang on the palm frame or beyond (hand_body starts at the wrist).
  std::vector<bool> on_hand(spheres.size(), false);
  for (int s = 0; s < robot_spheres; ++s)
    on_hand[s] = kin.is_hand_frame(spheres[s].a.frame) && kin.is_hand_frame(spheres[s].b.frame);
  spheres.insert(spheres.end(), spec.held_spheres.begin(), spec.held_spheres.end());

  std::vector<Obstacle> obstacles = scene_obstacles(scene, robot, spec.target_object, true);
  if (!spec.held_object.empty())
    std::erase_if(obstacles, [&](const Obstacle& o) {
      return o.kind == ObstacleKind::kObject && o.name == spec.held_object;
    });

  ClearanceSet set(std::move(spheres), obstacles);
  set.set_upright(spec.held_upright);
  const int total = static_cast<int>(set.spheres().size());
  for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
    const Obstacle& obstacle = obstacles[o];
    const Object* object = scene.find_object(obstacle.name);
    const bool support = object != nullptr && object->support;
    for (int s = 0; s < total; ++s) {
      const bool held = s >= robot_spheres;
      switch (obstacle.kind) {
        case ObstacleKind::kObject:
          if (held && support && spec.held_on_support) continue;
          set.add_pair({s, o,
                        held && support ? held_support_clearance(set.spheres()[s], obstacle,
                                                                 spec.held_support_poses,
                                                                 obstacle_clearance)
                                        : obstacle_clearance});
          break;
        case ObstacleKind::kBody:
          set.add_pair({s, o, settings.body_clearance});
          break;
        case ObstacleKind::kTarget:
          // The hand closes on the target: its palm and fingers may come near (the grip keeps
          // them off, hand_posture.hpp) but not into it; the rest of the arm keeps ζ.
          set.add_pair(
              {s, o,
               !held && on_hand[s] && spec.grasping_target ? 0.0 : settings.target_clearance});
          break;
      }
    }
  }
  if (robot.is_chain()) {
    add_self_pairs(robot, kin, set, robot_spheres, total, settings.self_clearance);
    return set;
  }
  // The hand, and what it holds, against the upper arm: the arm's own links that are not
  // neighbours (the random stress found hand_body 8 mm into upper_arm on true geometry).
  const int elbow = kin.key_frame(kElbow), wrist = kin.key_frame(kWrist);
  for (int s = 0; s < total; ++s) {
    const CollisionSphere& hand = set.spheres()[s];
    if (std::min(hand.a.frame, hand.b.frame) < wrist) continue;
    for (int t = 0; t < robot_spheres; ++t) {
      const CollisionSphere& arm = set.spheres()[t];
      if (std::max(arm.a.frame, arm.b.frame) > elbow) continue;
      ClearancePair pair{s, 0, settings.self_clearance};
      pair.other_sphere = t;
      set.add_pair(pair);
    }
  }
  return set;
}

// ---- The NLP --------------------------------------------------------------------------------

TargetPostureProblem::TargetPostureProblem(const RobotModel& robot, const Eigen::VectorXd& start,
                                           const Eigen::VectorXd& hand,
                                           const Eigen::Isometry3d& X_WP, ClearanceSet clearances,
                                           const PlannerSettings& settings)
    : kin_(robot),
      data_(kin_.make_data()),
      clearances_(std::move(clearances)),
      n_(robot.arm_dof()),
      X_WP_(X_WP) {
  const int dof = robot.dof();
  if (start.size() != dof)
    throw std::invalid_argument("TargetPostureProblem: start posture has " +
                                std::to_string(start.size()) + " values, expected " +
                                std::to_string(dof));
  if (hand.size() != robot.hand_dof())
    throw std::invalid_argument("TargetPostureProblem: hand posture has " +
                                std::to_string(hand.size()) + " values, expected " +
                                std::to_string(robot.hand_dof()));
  if (!(settings.position_tolerance > 0.0) || !(settings.orientation_tolerance > 0.0))
    throw std::invalid_argument(
        "TargetPostureProblem: position and orientation tolerances must be > 0");
  if (!(settings.limit_margin >= 0.0))
    throw std::invalid_argument("TargetPostureProblem: limit_margin must be ≥ 0");
  const Eigen::Index lambda_size = settings.lambda.size();
  if (lambda_size != 0 && lambda_size != dof && lambda_size != n_)
    throw std::invalid_argument("TargetPostureProblem: lambda has " + std::to_string(lambda_size) +
                                " values, expected " + std::to_string(dof) + ", " +
                                std::to_string(n_) + " or none");
  lambda_ = lambda_size == 0 ? Eigen::VectorXd::Ones(n_) : settings.lambda.head(n_).eval();
  for (int k = 0; k < n_; ++k)
    if (!(lambda_[k] >= 0.0))
      throw std::invalid_argument("TargetPostureProblem: lambda[" + std::to_string(k) +
                                  "] = " + std::to_string(lambda_[k]) + " must be ≥ 0");
  lower_ = robot.q_min.head(n_).array() + settings.limit_margin;
  upper_ = robot.q_max.head(n_).array() - settings.limit_margin;
  for (int k = 0; k < n_; ++k)
    if (!(lower_[k] <= upper_[k]))
      throw std::invalid_argument("TargetPostureProblem: joint " + std::to_string(k) +
                                  " has no range left inside the limit margin");
  start_arm_ = start.head(n_);
  initial_arm_ = start_arm_;
  hand_ = hand;
  position_tolerance_ = settings.position_tolerance;
  clearance_margin_ = settings.target_clearance_margin;
  orientation_tolerance_ = settings.orientation_tolerance;
  q_.resize(dof);
  g_clear_.resize(clearances_.size());
  J_clear_.resize(clearances_.size(), dof);
  new_point(clamp_to_bounds(initial_arm_));
}

void TargetPostureProblem::bounds(Eigen::Ref<Eigen::VectorXd> x_lower,
                                  Eigen::Ref<Eigen::VectorXd> x_upper,
                                  Eigen::Ref<Eigen::VectorXd> g_lower,
                                  Eigen::Ref<Eigen::VectorXd> g_upper) const {
  x_lower = lower_;
  x_upper = upper_;
  const double box = position_tolerance_ / std::sqrt(3.0);
  g_lower.head<3>().setConstant(-box);
  g_upper.head<3>().setConstant(box);
  g_lower[kOrientationRow] = -kNlpInfinity;
  g_upper[kOrientationRow] = orientation_tolerance_;
  g_lower.segment(kFirstClearanceRow, clearances_.size()).setConstant(clearance_margin_);
  g_upper.segment(kFirstClearanceRow, clearances_.size()).setConstant(kNlpInfinity);
  if (upright_row() >= 0) {
    g_lower[upright_row()] = 0.0;
    g_upper[upright_row()] = kNlpInfinity;
  }
}

void TargetPostureProblem::initial_point(Eigen::Ref<Eigen::VectorXd> x0) const {
  x0 = clamp_to_bounds(initial_arm_);
}

SparsityPattern TargetPostureProblem::jacobian_structure() const {
  SparsityPattern p;
  const int m = num_constraints();
  p.rows.reserve(static_cast<size_t>(m * n_));
  p.cols.reserve(static_cast<size_t>(m * n_));
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < n_; ++c) {
      p.rows.push_back(r);
      p.cols.push_back(c);
    }
  return p;
}

void TargetPostureProblem::new_point(const Eigen::VectorXd& x) {
  x_ = x;
  q_ << x, hand_;
  kin_.forward(q_, data_);
  p_P_ = kin_.point(data_, kPalm);
  const auto R_WP = data_.X_WF[kin_.palm_frame()].linear();
  x_H_ = R_WP.col(0);
  z_H_ = R_WP.col(2);
  clearances_ready_ = false;
}

void TargetPostureProblem::ensure_clearances() {
  if (clearances_ready_) return;
  clearances_.evaluate(kin_, data_, g_clear_, J_clear_);
  clearances_ready_ = true;
}

double TargetPostureProblem::objective() {
  return (lambda_.array() * (x_ - start_arm_).array().square()).sum();
}

void TargetPostureProblem::gradient(Eigen::Ref<Eigen::VectorXd> grad) {
  grad = 2.0 * lambda_.cwiseProduct(x_ - start_arm_);
}

void TargetPostureProblem::constraints(Eigen::Ref<Eigen::VectorXd> g) {
  const auto R_WT = X_WP_.linear();
  g.head<3>() = p_P_ - X_WP_.translation();
  g[kOrientationRow] = (x_H_ - R_WT.col(0)).squaredNorm() + (z_H_ - R_WT.col(2)).squaredNorm();
  if (clearances_.size() > 0) {
    ensure_clearances();
    g.segment(kFirstClearanceRow, clearances_.size()) = g_clear_;
  }
  if (upright_row() >= 0) g[upright_row()] = clearances_.upright_value(data_);
}

void TargetPostureProblem::jacobian_values(Eigen::Ref<Eigen::VectorXd> values) {
  const int dof = static_cast<int>(q_.size());
  Eigen::Matrix3Xd J_p(3, dof), J_x(3, dof), J_z(3, dof);
  kin_.key_point_jacobian(data_, kPalm, J_p);
  kin_.axis_jacobian(data_, kin_.palm_frame(), x_H_, J_x);
  kin_.axis_jacobian(data_, kin_.palm_frame(), z_H_, J_z);
  const auto R_WT = X_WP_.linear();
  // Rows in the order of jacobian_structure(): dense, row-major, arm columns only.
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
      values.data(), num_constraints(), n_);
  J.topRows<3>() = J_p.leftCols(n_);
  J.row(kOrientationRow) = 2.0 * (x_H_ - R_WT.col(0)).transpose() * J_x.leftCols(n_) +
                           2.0 * (z_H_ - R_WT.col(2)).transpose() * J_z.leftCols(n_);
  if (clearances_.size() > 0) {
    ensure_clearances();
    J.middleRows(kFirstClearanceRow, clearances_.size()) = J_clear_.leftCols(n_);
  }
  if (upright_row() >= 0) {
    Eigen::RowVectorXd row(dof);
    clearances_.upright_gradient(kin_, data_, row);
    J.row(upright_row()) = row.head(n_);
  }
}

std::string TargetPostureProblem::constraint_name(int index) const {
  if (index >= 0 && index < 3) return std::string("palm position ") + "xyz"[index];
  if (index == kOrientationRow) return "palm orientation";
  const int k = index - kFirstClearanceRow;
  if (k >= 0 && k < clearances_.size()) return "clearance " + clearances_.pair_name(k);
  if (index == upright_row()) return clearances_.upright()->object + " upright";
  return {};
}

void TargetPostureProblem::set_initial_arm(const Eigen::VectorXd& x0) {
  if (x0.size() != n_)
    throw std::invalid_argument("TargetPostureProblem: initial arm posture has " +
                                std::to_string(x0.size()) + " values, expected " +
                                std::to_string(n_));
  initial_arm_ = x0;
}

Eigen::VectorXd TargetPostureProblem::posture(const Eigen::VectorXd& x) const {
  Eigen::VectorXd q(n_ + hand_.size());
  q << x, hand_;
  return q;
}

Eigen::VectorXd TargetPostureProblem::clamp_to_bounds(const Eigen::VectorXd& x) const {
  return x.cwiseMax(lower_).cwiseMin(upper_);
}

TargetPostureCheck TargetPostureProblem::check(const Eigen::VectorXd& x) const {
  TargetPostureCheck c;
  KinematicsData data = kin_.make_data();
  kin_.forward(posture(x), data);
  const auto R_WP = data.X_WF[kin_.palm_frame()].linear();
  const auto R_WT = X_WP_.linear();
  c.position_error = (kin_.point(data, kPalm) - X_WP_.translation()).norm();
  c.orientation_error =
      (R_WP.col(0) - R_WT.col(0)).squaredNorm() + (R_WP.col(2) - R_WT.col(2)).squaredNorm();
  c.min_clearance = std::numeric_limits<double>::infinity();
  if (clearances_.size() > 0) {
    Eigen::VectorXd g(clearances_.size());
    clearances_.evaluate(data, g);
    Eigen::Index k = 0;
    c.min_clearance = g.minCoeff(&k);
    c.min_clearance_pair = static_cast<int>(k);
  }
  c.limit_violation = std::max({0.0, (lower_ - x).maxCoeff(), (x - upper_).maxCoeff()});
  if (clearances_.upright()) {
    c.tilt = clearances_.tilt(data);
    c.tilt_excess = std::max(0.0, c.tilt - clearances_.upright()->max_tilt);
  }
  return c;
}

// ---- Solving --------------------------------------------------------------------------------

std::string_view to_string(TargetPostureStatus status) {
  switch (status) {
    case TargetPostureStatus::kOk:
      return "ok";
    case TargetPostureStatus::kUnreachable:
      return "unreachable";
    case TargetPostureStatus::kCollision:
      return "collision";
    case TargetPostureStatus::kSolverFailed:
      return "solver_failed";
  }
  return "unknown";
}

double arm_reach(const RobotModel& robot) {
  // Frame i's origin sits √(a_i² + d_i²) from frame i−1's, whatever the joint angles; the
  // shoulder is frame 1's origin.
  double reach = 0.0;
  if (robot.is_chain()) {
    // Chain frames: the palm's path back to the first joint's frame (the shoulder, which no
    // joint moves); each frame's origin sits ‖origin‖ from its parent's, plus a prismatic
    // joint's travel.
    const int shoulder = [&] {
      for (std::size_t i = 0; i < robot.chain.size(); ++i)
        if (robot.chain[i].variable >= 0) return static_cast<int>(i);
      return 0;
    }();
    for (int i = static_cast<int>(robot.chain.size()) - 1; i > shoulder; i = robot.chain[i].parent) {
      const ChainFrame& f = robot.chain[static_cast<std::size_t>(i)];
      reach += f.origin.translation().norm();
      if (f.type == JointType::kPrismatic)
        reach += std::max(std::abs(robot.q_min[f.variable]), std::abs(robot.q_max[f.variable]));
      if (f.parent < 0) break;
    }
    return reach;
  }
  for (int i = 1; i < robot.arm_dof(); ++i) reach += std::hypot(robot.arm[i].a, robot.arm[i].d);
  return reach;
}

TargetPostureResult solve_target_posture(const TargetPostureRequest& request,
                                         const PlannerSettings& settings) {
  const auto started = std::chrono::steady_clock::now();
  if (request.robot == nullptr)
    throw std::invalid_argument("solve_target_posture: request.robot is null");
  const RobotModel& robot = *request.robot;

  // The full problem: every pair. It judges the answer; the solves use a subset of its pairs.
  TargetPostureProblem full(robot, request.start, request.hand, request.X_WP, request.clearances,
                            settings);
  if (request.initial_arm && request.initial_arm->size() != robot.arm_dof())
    throw std::invalid_argument("solve_target_posture: initial_arm has " +
                                std::to_string(request.initial_arm->size()) + " values, expected " +
                                std::to_string(robot.arm_dof()));
  const Eigen::VectorXd initial = full.clamp_to_bounds(
      request.initial_arm ? *request.initial_arm : request.start.head(robot.arm_dof()).eval());

  TargetPostureResult result;
  result.record.name = full.name();
  result.record.phase = request.phase;
  result.record.variables = full.num_variables();
  result.record.constraints = full.num_constraints();
  const auto finish = [&](TargetPostureStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.total_ms = elapsed_ms(started);
    return result;
  };

  // A cheap geometric test first: the palm cannot be farther from the shoulder than the arm
  // is long.
  {
    const Kinematics kin(robot);
    KinematicsData data = kin.make_data();
    kin.forward(request.start, data);
    const double distance = (request.X_WP.translation() - kin.point(data, kShoulder)).norm();
    const double reach = arm_reach(robot);
    if (distance > reach + settings.position_tolerance) {
      const std::string why = "required palm position is " + fmt(distance) +
                              " m from the shoulder; the arm reaches " + fmt(reach) + " m";
      result.solve.status = result.record.status = SolveStatus::kInfeasible;
      result.solve.message = "not solved: " + why;
      result.beyond_reach = true;
      return finish(TargetPostureStatus::kUnreachable, why);
    }
  }

  // Constraint generation: solve with the pairs that are near (g < kScreenDistance) at the
  // start; after each solve add the pairs near at its answer, until the answer clears every
  // pair. A feasible optimum of the smaller problem is one of the full problem, and far pairs
  // only slow IPOPT down (each inactive row still carries a slack and a barrier term).
  const ClearanceSet& all = request.clearances;
  std::vector<bool> active(static_cast<size_t>(all.size()), false);
  // g of every pair at arm joints x.
  const auto pair_values = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd g(all.size());
    const Kinematics& kin = full.kinematics();
    KinematicsData data = kin.make_data();
    kin.forward(full.posture(x), data);
    all.evaluate(data, g);
    return g;
  };
  const auto add_near_pairs = [&](const Eigen::VectorXd& x) {
    int added = 0;
    if (all.size() == 0) return added;
    const Eigen::VectorXd g = pair_values(x);
    for (int k = 0; k < all.size(); ++k)
      if (g[k] < kScreenDistance && !active[static_cast<size_t>(k)]) {
        active[static_cast<size_t>(k)] = true;
        ++added;
      }
    return added;
  };
  const auto left_out_keep_margin = [&](const Eigen::VectorXd& x) {
    if (all.size() == 0) return true;
    const Eigen::VectorXd g = pair_values(x);
    for (int k = 0; k < all.size(); ++k)
      if (!active[static_cast<size_t>(k)] && g[k] < settings.target_clearance_margin - kCheckSlack)
        return false;
    return true;
  };
  std::string solver_error;  // set when a solve ended in a problem or solver error
  // The constraint generation from initial arm joints x0: true when an answer passed the
  // re-check (result.posture set). Pairs stay active across calls.
  const auto solve_rounds = [&](const Eigen::VectorXd& x0) {
    add_near_pairs(x0);
    for (int round = 0; round < kMaxRounds; ++round) {
      ClearanceSet subset = all.without_pairs();
      for (int k = 0; k < all.size(); ++k)
        if (active[static_cast<size_t>(k)]) subset.add_pair(all.pairs()[static_cast<size_t>(k)]);
      TargetPostureProblem problem(robot, request.start, request.hand, request.X_WP,
                                   std::move(subset), settings);
      problem.set_initial_arm(x0);
      result.solve = solve(problem, settings.target_solver);
      const SolveResult& solve = result.solve;
      ++result.rounds;
      result.active_pairs = problem.clearances().size();
      result.record.status = solve.status;
      result.record.iterations += solve.iterations;
      result.record.objective = solve.objective;
      result.record.max_violation = solve.max_violation;
      result.record.solve_ms += solve.solve_ms;
      result.record.backend = solve.backend;
      result.record.fallbacks += solve.fallback ? 1 : 0;
      if (solve.status == SolveStatus::kProblemError || solve.status == SolveStatus::kSolverError ||
          solve.x.size() != full.num_variables()) {
        solver_error =
            "solver status " + std::string(to_string(solve.status)) + ": " + solve.message;
        return false;
      }
      // Never trust the solver's word alone: re-check pose, limits and every pair at its x.
      const Eigen::VectorXd x = full.clamp_to_bounds(solve.x);
      result.check = full.check(x);
      if (!succeeded(solve.status) || !pose_holds(result.check, settings)) break;
      // A pair left out of the solve must keep the margin too (the answer may have moved near
      // it; without this the 1 mm margin held only for the pairs near the start posture).
      if (clearances_hold(result.check) && left_out_keep_margin(x)) {
        result.posture = full.posture(x);
        return true;
      }
      if (add_near_pairs(x) == 0) break;  // a pair of the subset itself fails the re-check
    }
    return false;
  };
  if (solve_rounds(initial)) return finish(TargetPostureStatus::kOk, {});
  if (!solver_error.empty()) return finish(TargetPostureStatus::kSolverFailed, solver_error);
  // What the last solve with clearances ended in: the record describes the same solve.
  const auto last_failure = [&] {
    return "solver status " + std::string(to_string(result.solve.status)) +
           (succeeded(result.solve.status) ? " but the re-check failed" : "") +
           "; at its end: " + describe(result.check, all);
  };
  const std::string main_failure = last_failure();

  // Diagnosis: can the pose be reached within the joint limits at all, clearances aside?
  TargetPostureProblem pose_only(robot, request.start, request.hand, request.X_WP,
                                 all.without_pairs(), settings);
  pose_only.set_initial_arm(initial);
  const SolveResult pose_solve = solve(pose_only, settings.target_solver);
  const bool pose_reachable =
      succeeded(pose_solve.status) && pose_solve.x.size() == pose_only.num_variables() &&
      pose_holds(pose_only.check(pose_only.clamp_to_bounds(pose_solve.x)), settings);
  if (pose_reachable) {
    // A local solve from the start may stall far from the pose behind an obstacle (T1O2TY's
    // place transport: 283 mm off) where the posture that reaches the pose nearly clears it:
    // the same problem again from that posture. The objective is unchanged (distance to θ₀).
    // `solve`, `check`, `record` and the message then all describe this last try.
    const Eigen::VectorXd reaching = full.clamp_to_bounds(pose_solve.x);
    if (solve_rounds(reaching)) return finish(TargetPostureStatus::kOk, {});
    // Name the obstacle in the way: the worst pair at the posture that reaches the pose.
    const TargetPostureCheck blocked = full.check(reaching);
    std::string culprit;
    if (blocked.min_clearance_pair >= 0)
      culprit = "; reaching it leaves " + all.pair_name(blocked.min_clearance_pair) + " at " +
                fmt(blocked.min_clearance * 1e3) + " mm of its clearance";
    return finish(TargetPostureStatus::kCollision,
                  "the pose is reachable within the joint limits, but not with the clearances" +
                      culprit + " (from the posture that reaches it: " + last_failure() + ")");
  }
  if (pose_solve.status == SolveStatus::kInfeasible ||
      pose_solve.status == SolveStatus::kNumericalError)
    return finish(TargetPostureStatus::kUnreachable,
                  "no posture within the joint limits reaches the pose (solver status " +
                      std::string(to_string(pose_solve.status)) + " without clearances; " +
                      main_failure + ")");
  return finish(TargetPostureStatus::kSolverFailed, main_failure +
                                                         "; without clearances: solver status " +
                                                         std::string(to_string(pose_solve.status)));
}

}  // namespace hump
