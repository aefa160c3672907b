// Sampling-based baselines for the paper's comparison (issue 6): OMPL 1.5's RRT, RRTConnect,
// RRT*, PRM and PRM* in ARoS's arm joint space, with the state validity and the trajectory
// check on the true geometry (verify/true_geometry.hpp), a generic damped-least-squares IK for
// the goal (no human-likeness cost) and a trapezoidal time parametrization under the same
// ω_max and α_max as hump. Choices and measured times: docs/baselines.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hump/plan/problem.hpp"
#include "hump/robot/robot_model.hpp"
#include "hump/trajectory/joint_sample.hpp"
#include "hump/verify/true_geometry.hpp"

namespace hump {

enum class BaselinePlanner { kRrt, kRrtConnect, kRrtStar, kPrm, kPrmStar };

/// "rrt", "rrtconnect", "rrtstar", "prm", "prmstar".
const char* to_string(BaselinePlanner planner);
/// The planner of a name as to_string() spells it; empty for anything else.
std::optional<BaselinePlanner> baseline_planner_from_string(const std::string& name);
/// All five, in the order above.
std::vector<BaselinePlanner> all_baseline_planners();

// ---- Inverse kinematics ---------------------------------------------------------------------

struct IkOptions {
  double position_tolerance = 0.001;     ///< m, ‖p_P − p*‖
  double orientation_tolerance = 0.001;  ///< ‖x_H − x_t‖² + ‖z_H − z_t‖², as target_posture.hpp
  double damping = 0.05;                 ///< λ of (JJᵀ + λ²I)⁻¹ (m, or dimensionless per row)
  double max_step = 0.2;                 ///< rad, largest ‖Δθ‖ per iteration
  int max_iterations = 300;              ///< per restart
  int restarts = 50;                     ///< random restarts after the first try from the seed
  std::uint64_t seed = 1;                ///< of the restarts (std::mt19937_64)
  double clearance = 0.0;                ///< m, true-geometry distance the answer must keep
  double limit_margin = 0.0;             ///< rad, the joint limits shrunk by this
};

enum class IkStatus { kOk, kNoConvergence, kCollision };
const char* to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kNoConvergence;
  Eigen::VectorXd q;               ///< full posture (rad, size dof) when kOk
  double position_error = 0.0;     ///< m, of the best converged or closest answer
  double orientation_error = 0.0;
  int attempts = 0;                ///< tries (the seed first, then random restarts)
  int converged = 0;               ///< tries that reached the pose (within limits)
  bool ok() const { return status == IkStatus::kOk; }
};

/// Damped least squares on the palm pose: position and the two axes x_H, z_H (9 rows) over the
/// arm joints, the hand fixed at `hand`, clamped into the joint limits each step. First from
/// `seed_arm` (rad, size arm dof), then from uniform random arm postures (fixed seed). An answer
/// counts only when `geometry` finds it collision-free with options.clearance; kCollision when
/// every converged answer collided. `geometry` must describe the movement's scene state.
IkResult solve_ik(const RobotModel& robot, TrueGeometry& geometry, const Eigen::Isometry3d& X_WP,
                  const Eigen::VectorXd& hand, const Eigen::VectorXd& seed_arm,
                  const IkOptions& options = {});

// ---- Time parametrization -------------------------------------------------------------------

/// A waypoint path (rows: joints, size dof; columns: waypoints) timed segment by segment: along
/// each straight segment every joint follows the same trapezoidal (or triangular) profile of
/// the segment's path parameter, so they start and stop together and stay on the segment; the
/// profile's peak speed and acceleration are the largest for which no joint passes ω_max or
/// α_max. Rest at every waypoint.
class TimedPath {
 public:
  /// Throws std::invalid_argument for limits ≤ 0, size mismatches or fewer than 1 waypoint.
  TimedPath(Eigen::MatrixXd waypoints, const Eigen::VectorXd& omega_max,
            const Eigen::VectorXd& alpha_max);
  double duration() const { return start_.empty() ? 0.0 : start_.back() + length_.back(); }
  int segments() const { return static_cast<int>(length_.size()); }
  /// Position, velocity and acceleration at t (clamped to [0, duration]).
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const;
  /// Samples at n + 1 equal steps, n = ⌈duration / period⌉ (at least 1); qddd is left empty.
  SampledTrajectory sample(double period) const;
  const Eigen::MatrixXd& waypoints() const { return waypoints_; }

 private:
  Eigen::MatrixXd waypoints_;
  std::vector<double> start_, length_;      // s, per segment
  std::vector<double> ramp_, peak_, accel_;  // s, 1/s, 1/s² of the path parameter
};

// ---- Trajectory check -----------------------------------------------------------------------

struct BaselineCheckOptions {
  double sample_period = 1e-3;       ///< s
  double distance_tolerance = 0.0;   ///< m, below: a collision
  double slack = 1e-9;               ///< on position (rad), velocity, acceleration limits
};

/// The smallest true-geometry distance to one obstacle (scene object, body part, or "self").
struct BaselineDistance {
  std::string obstacle;
  double distance = std::numeric_limits<double>::infinity();  ///< m
  std::string part;  ///< robot side
  double time = 0.0; ///< s
};

struct BaselineCheck {
  int samples = 0;
  std::vector<BaselineDistance> distances;
  double min_distance = std::numeric_limits<double>::infinity();
  double peak_velocity_ratio = 0.0;      ///< max |q̇_k| / ω_max,k
  double peak_acceleration_ratio = 0.0;  ///< max |q̈_k| / α_max,k
  double worst_limit_excess = 0.0;       ///< rad, largest excursion past q_min/q_max
  std::vector<std::string> violations;   ///< one line each; empty when clean
  bool clean() const { return violations.empty(); }
};

/// Resamples `path` at options.sample_period and checks every sample on `geometry` (every
/// active pair, by obstacle) and against the robot's position, velocity and acceleration limits.
BaselineCheck check_baseline_trajectory(const RobotModel& robot, TrueGeometry& geometry,
                                        const TimedPath& path,
                                        const BaselineCheckOptions& options = {});

// ---- Planning one movement ------------------------------------------------------------------

struct BaselineOptions {
  double time_limit = 5.0;          ///< s per OMPL solve
  std::uint32_t seed = 1;           ///< ompl::RNG::setSeed before each solve (> 0); IK's too
  /// m: every state the planner accepts keeps this true-geometry distance; with the motion
  /// resolution below it makes every point between checked states collision-free.
  double validity_margin = 0.003;
  /// rad, ‖Δθ‖ between checked states of a motion; ≤ 0: 2·validity_margin / L (docs/baselines.md).
  double motion_resolution = 0.0;
  bool simplify = true;             ///< SimpleSetup::simplifySolution() without a time limit
  double sample_period = 1e-3;      ///< s, of BaselineResult::samples
  IkOptions ik;                     ///< seed and clearance are taken from above
  /// Start posture (rad, size dof); problem.start_posture when empty.
  std::optional<Eigen::VectorXd> start;
};

struct BaselineResult {
  BaselinePlanner planner = BaselinePlanner::kRrtConnect;
  std::string movement;
  bool ok = false;
  std::string failure;  ///< why not, when !ok ("goal IK: …", "planner: …", …)
  Eigen::VectorXd start, goal;   ///< rad, size dof
  Eigen::Isometry3d X_WP_goal = Eigen::Isometry3d::Identity();  ///< the goal palm pose (if any)
  Eigen::MatrixXd raw_path;      ///< OMPL's path, arm + hand rows, before simplification
  std::optional<TimedPath> path; ///< simplified, with the hand segment, timed
  SampledTrajectory samples;     ///< path sampled at options.sample_period
  IkResult ik;
  double motion_resolution = 0.0;  ///< rad, the one used
  double ik_ms = 0.0, planning_ms = 0.0, simplification_ms = 0.0, timing_ms = 0.0;
  /// IK + planning + simplification + timing (ms): the paper's solve time.
  double total_ms() const { return ik_ms + planning_ms + simplification_ms + timing_ms; }
  int validity_checks = 0;  ///< states the validity checker saw (IK's not counted)
};

/// L (m/rad) of docs/baselines.md: no point of the robot moves more than L·‖Δθ‖ for a step Δθ of
/// the arm joints: L = ‖r‖, r_k a bound on how far a robot point can be from joint k's axis.
double baseline_displacement_bound(const RobotModel& robot);

/// Plans movement `movement` of problem.task with `planner`: a move to a target or a posture,
/// or a pick's transport to its pre-grasp pose (the approach start, pre-shaped hand; the grasp
/// itself and places are not baselined yet and fail with a reason). Never throws for what
/// the scene does (unreachable, in collision, no path): the reason is in failure. Throws
/// std::invalid_argument for a movement index out of range or a wrong start size.
BaselineResult plan_baseline(const Problem& problem, int movement, BaselinePlanner planner,
                             const BaselineOptions& options = {});

}  // namespace hump
