// The arm target posture (ATP) of the paper's "TP selection", problem (8)–(11): with the hand
// posture fixed, find the arm joints θ (rad) closest to the start posture θ₀ in the weighted
// sense of (7) that put the palm on a required pose, clear every obstacle and stay inside the
// joint limits. NLP, statuses and measured numbers: docs/target-posture.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hump/detail/collision_set.hpp"
#include "hump/plan/plan_result.hpp"
#include "hump/plan/problem.hpp"
#include "hump/plan/settings.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/solve/nlp.hpp"
#include "hump/solve/solver.hpp"

namespace hump {

// ---- Required palm poses --------------------------------------------------------------------

/// The palm pose X_WP that puts the hand on a target frame T: the same axes (x_H = x_t,
/// z_H = z_t) and the origin `palm_distance` (m) back along the approach axis,
/// p* = p_T − palm_distance·z_t. A grasp uses PowerGrasp::palm_distance (dFH); a plain move,
/// whose target is the palm frame itself, uses 0.
Eigen::Isometry3d palm_pose_for_target(const Eigen::Isometry3d& X_WT, double palm_distance);

/// The target frame where an approach that ends at X_WT begins: translated by
/// −distance·R_WT·direction_T, orientation unchanged. Throws std::invalid_argument for a zero
/// direction or a negative distance (the direction is normalised).
Eigen::Isometry3d approach_start_pose(const Eigen::Isometry3d& X_WT, const LinearMotion& approach);

/// The target frame where a retreat that starts at X_WT ends: translated by
/// +distance·R_WT·direction_T, orientation unchanged. Same checks as approach_start_pose.
Eigen::Isometry3d retreat_end_pose(const Eigen::Isometry3d& X_WT, const LinearMotion& retreat);

// ---- Clearance pairs (10) -------------------------------------------------------------------

/// Which sphere–obstacle pairs a target posture must clear, beyond "every robot sphere against
/// every scene object (ζ_obs) and the body (body clearance)".
struct TargetClearanceSpec {
  /// The object about to be grasped: its pairs keep settings.target_clearance. Empty: none.
  std::string target_object;
  /// The posture grasps the target: palm and finger spheres (frames at or beyond the palm)
  /// keep clearance 0 from it (no penetration of the planner's conservative model); the wrist,
  /// forearm and upper arm still keep the target clearance.
  bool grasping_target = false;
  /// An object held in the hand: left out of the obstacles; `held_spheres` (fixed in the palm
  /// frame, e.g. from cover_held_object) are added to the robot's and clear everything else.
  std::string held_object;
  std::vector<CollisionSphere> held_spheres;
  /// The held object rests on a support at this posture (the end of a place): its spheres skip
  /// the scene's supports (the table) instead of keeping ζ_obs from them.
  bool held_on_support = false;
  /// Palm poses (world) the held object must be allowed where it is: its pairs with the
  /// scene's supports keep no more clearance than it has from them at each of these poses (a
  /// transport that ends where a place's sideways approach starts just above the table, or
  /// starts where a pick's sideways retreat ended). Empty: ζ_obs, as from any object.
  std::vector<Eigen::Isometry3d> held_support_poses;
  /// Per-movement override of settings.obstacle_clearance (m).
  std::optional<double> obstacle_clearance;
  /// The held object's upright constraint (ClearanceSet::upright()), if it has one.
  std::optional<UprightConstraint> held_upright;
};

/// The robot's covering spheres (+ held spheres) against the scene's objects and the robot's
/// body, with the pairs of `spec`.
ClearanceSet make_target_clearances(const RobotModel& robot, const Scene& scene,
                                    const TargetClearanceSpec& spec,
                                    const PlannerSettings& settings);

// ---- The NLP --------------------------------------------------------------------------------

/// What a target posture achieves, measured at given arm joints.
struct TargetPostureCheck {
  double position_error = 0.0;     ///< ‖p_P − p*‖ (m)
  double orientation_error = 0.0;  ///< ‖x_H − x_t‖² + ‖z_H − z_t‖² (dimensionless)
  double min_clearance = 0.0;      ///< smallest g = d − r − ζ over the pairs (m); +∞ if none
  int min_clearance_pair = -1;     ///< its pair index, −1 if none
  double limit_violation = 0.0;    ///< largest excursion past the shrunk joint limits (rad)
  /// The held object's tilt from world up (rad) and how far it exceeds its max_tilt (rad, ≥ 0);
  /// 0 without an upright constraint.
  double tilt = 0.0;
  double tilt_excess = 0.0;
};

/// Problem (8)–(11) over the n arm joints (rad); the hand posture is a fixed parameter.
///   objective (7):  Σ_k λ_k (θ₀,k − θ_k)²                                   (rad²)
///   rows 0–2 (9):   −tol_p/√3 ≤ (p_P(θ) − p*)_i ≤ tol_p/√3                   (m)
///   row 3 (9):      ‖x_H(θ) − x_t‖² + ‖z_H(θ) − z_t‖² ≤ tol_o                (dimensionless)
///   rows 4… (10):   g_k(θ) = d_k − r_k − ζ_k ≥ margin, one per clearance pair (m)
///   last row:       u_z(θ) − cos(max_tilt) ≥ 0 when the held object is kept upright
///   bounds (11):    q_min + margin ≤ θ ≤ q_max − margin                      (rad)
/// The box on the position error keeps ‖p_P − p*‖ ≤ tol_p. Jacobian rows are dense over the
/// arm joints. Kinematics are computed once per new_point; constraint values and Jacobians on
/// first use at that point.
class TargetPostureProblem final : public NlpProblem {
 public:
  static constexpr int kPositionRow = 0;
  static constexpr int kOrientationRow = 3;
  static constexpr int kFirstClearanceRow = 4;

  /// start: θ₀ (rad, size dof; its arm part is the cost's reference). hand: the fixed hand
  /// posture (rad, size 4). X_WP: the required palm pose. settings: λ (size dof, arm dof or
  /// empty = all 1), tolerances, limit margin. Throws std::invalid_argument on wrong sizes,
  /// negative λ or tolerances, or limits that the margin leaves empty.
  TargetPostureProblem(const RobotModel& robot, const Eigen::VectorXd& start,
                       const Eigen::VectorXd& hand, const Eigen::Isometry3d& X_WP,
                       ClearanceSet clearances, const PlannerSettings& settings);

  int num_variables() const override { return n_; }
  int num_constraints() const override {
    return kFirstClearanceRow + clearances_.size() + (clearances_.upright() ? 1 : 0);
  }
  /// The upright row's index, −1 without one.
  int upright_row() const {
    return clearances_.upright() ? kFirstClearanceRow + clearances_.size() : -1;
  }
  void bounds(Eigen::Ref<Eigen::VectorXd> x_lower, Eigen::Ref<Eigen::VectorXd> x_upper,
              Eigen::Ref<Eigen::VectorXd> g_lower,
              Eigen::Ref<Eigen::VectorXd> g_upper) const override;
  /// The solve's start: θ₀'s arm part (or set_initial_arm()), clamped into the bounds.
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override;
  SparsityPattern jacobian_structure() const override;

  void new_point(const Eigen::VectorXd& x) override;
  double objective() override;
  void gradient(Eigen::Ref<Eigen::VectorXd> grad) override;
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override;
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> values) override;

  /// Exact Hessian of the objective only: not offered (the constraints' are not coded).
  bool has_hessian() const override { return false; }

  std::string name() const override { return "target posture"; }
  std::string constraint_name(int index) const override;

  /// Start the solve from these arm joints (rad, size n) instead of θ₀'s arm part.
  void set_initial_arm(const Eigen::VectorXd& x0);
  /// Full posture (rad, size dof): arm joints x, then the fixed hand.
  Eigen::VectorXd posture(const Eigen::VectorXd& x) const;
  /// Pose error, clearances and limits at arm joints x (independent of new_point's cache).
  TargetPostureCheck check(const Eigen::VectorXd& x) const;
  /// Arm joints x moved into the bounds (rad).
  Eigen::VectorXd clamp_to_bounds(const Eigen::VectorXd& x) const;

  const ClearanceSet& clearances() const { return clearances_; }
  const Kinematics& kinematics() const { return kin_; }
  const Eigen::Isometry3d& required_palm_pose() const { return X_WP_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  void ensure_clearances();

  Kinematics kin_;
  KinematicsData data_;
  ClearanceSet clearances_;
  int n_ = 0;
  Eigen::VectorXd start_arm_, initial_arm_, hand_, lambda_, lower_, upper_;
  Eigen::Isometry3d X_WP_;
  double position_tolerance_ = 0.0, orientation_tolerance_ = 0.0, clearance_margin_ = 0.0;

  // Cache at the point of the last new_point().
  Eigen::VectorXd x_, q_;
  Eigen::Vector3d p_P_, x_H_, z_H_;
  bool clearances_ready_ = false;
  Eigen::VectorXd g_clear_;
  Eigen::MatrixXd J_clear_;  // pairs × dof
};

// ---- Solving --------------------------------------------------------------------------------

enum class TargetPostureStatus {
  kOk,             ///< solved and re-checked: pose within tolerance, clear, inside the limits
  kUnreachable,    ///< farther than the arm reaches, or no posture meets the pose and limits
  kCollision,      ///< the pose is reachable within the limits, but not with the clearances
  kSolverFailed,   ///< the solver stopped without a verified answer (iterations, time, …)
};

/// "ok", "unreachable", "collision", "solver_failed".
std::string_view to_string(TargetPostureStatus status);

struct TargetPostureRequest {
  const RobotModel* robot = nullptr;  ///< not owned; must outlive the call
  Eigen::VectorXd start;              ///< θ₀ (rad, size dof)
  Eigen::VectorXd hand;               ///< fixed hand posture of the target (rad, size 4)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< required palm pose
  ClearanceSet clearances{{}, {}};    ///< pairs (10), e.g. from make_target_clearances
  std::string phase;                  ///< "transport", "approach", "retreat" (for the record)
  std::optional<Eigen::VectorXd> initial_arm;  ///< solve's start (rad, size n); θ₀'s arm if empty
};

struct TargetPostureResult {
  TargetPostureStatus status = TargetPostureStatus::kSolverFailed;
  /// The target posture (rad, size dof: solved arm + the fixed hand). Only when status is kOk.
  std::optional<Eigen::VectorXd> posture;
  SolveResult solve;           ///< the last solve with clearances (none when beyond reach)
  /// For MovementResult::nlps: iterations and solve_ms summed over the rounds; constraints
  /// counts every pair of the request.
  NlpRecord record;
  TargetPostureCheck check;    ///< at the solver's final x (clamped into the bounds)
  std::string message;         ///< why the status is not kOk (empty when it is)
  /// kUnreachable by the reach test alone: the palm pose is farther from the shoulder than
  /// arm_reach, so no other start can reach it.
  bool beyond_reach = false;
  int rounds = 0;              ///< solves of the constraint generation (record sums them)
  int active_pairs = 0;        ///< clearance pairs in the last solve
  double total_ms = 0.0;       ///< wall clock of the whole call, diagnosis solve included
  bool ok() const { return status == TargetPostureStatus::kOk; }
};

/// Arm reach (m): the largest possible shoulder–palm distance, Σ_{i≥2} √(a_i² + d_i²) over
/// the D-H rows (1.044 m on ARoS).
double arm_reach(const RobotModel& robot);

/// Solves (8)–(11) with settings.target_solver, from θ₀'s arm part (or initial_arm).
/// Before solving, a target farther from the shoulder than arm_reach + position_tolerance is
/// kUnreachable. The clearance pairs enter by constraint generation: first those within 5 cm
/// of being violated at the start, then, after each solve, those within 5 cm at its answer,
/// until an answer clears every pair of the request (at most 8 solves). Every answer is
/// re-checked against all pairs (slack 1e-6 on the tolerances and clearances); when no answer
/// passes, a solve without clearances tells kCollision (it succeeds) from kUnreachable (it is
/// infeasible too) and kSolverFailed (anything else). When it succeeds, the clearance rounds
/// run once more from its posture (a solve from the start can stall behind an obstacle far
/// from a pose that is reachable with the clearances) before kCollision is reported. Throws
/// std::invalid_argument for a null robot or wrong sizes; rethrows what the problem threw.
TargetPostureResult solve_target_posture(const TargetPostureRequest& request,
                                         const PlannerSettings& settings);

}  // namespace hump
