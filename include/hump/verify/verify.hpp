// `hump verify`: an independent check of a plan against its problem. The closed form of every
// phase is resampled (1 ms by default) and checked on the true shapes with FCL (true_geometry.hpp,
// no code shared with the planner's collision model), against the joint position, velocity and
// acceleration limits, for jumps between phases and movements, and for the final pose of each
// phase against the pose the task asks for. What is checked and with which tolerances:
// docs/verify.md. Independent on purpose: what the hand holds, and where each phase must end,
// are re-derived here from the problem and the plan, not taken from the planner (they share
// only the types, e.g. HeldObject), so a planner error cannot hide itself.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hump/plan/plan_result.hpp"
#include "hump/plan/problem.hpp"

namespace hump {

/// Tolerances of the checks. Defaults: the strictest that rounding allows (docs/verify.md).
struct VerifyOptions {
  /// Largest spacing of the resampling of each phase (s); every phase is sampled at
  /// n + 1 equally spaced instants including both ends, n = ⌈T / sample_period⌉. ≥ 1e-5 s.
  double sample_period = 1e-3;
  /// A distance below this is a collision (m). 0: any overlap of the true shapes.
  double distance_tolerance = 0.0;
  /// Slack on the joint limits: position (rad), velocity (rad/s), acceleration (rad/s²).
  double position_slack = 1e-9;
  double velocity_slack = 1e-9;
  double acceleration_slack = 1e-9;
  /// Largest allowed change between the end of one phase and the start of the next:
  /// position (rad), velocity (rad/s), acceleration (rad/s²); per joint.
  double position_jump = 1e-9;
  double velocity_jump = 1e-9;
  double acceleration_jump = 1e-8;
  /// At a stop (grasp, release, the task's end) the arm is at rest on both sides: largest
  /// |q̇| (rad/s) and |q̈| (rad/s²) allowed there, per joint.
  double stop_velocity = 1e-9;
  double stop_acceleration = 1e-8;
  /// Added to the scenario's position_tolerance (m) and orientation_tolerance (the planner's
  /// ‖x_H − x_t‖² + ‖z_H − z_t‖²) when judging a phase's final palm pose.
  double position_slack_pose = 1e-6;
  double orientation_slack_pose = 1e-6;
  /// Largest error of the hand joints (and of the arm joints of a move to a posture) at the
  /// end of a phase against the required posture (rad).
  double posture_tolerance = 1e-6;
  /// Where a grasp or a release does not have its own approach or retreat phase, the grasp
  /// contacts are allowed only this long (s) before the grasp and after the release.
  double contact_window = 0.25;
  /// An intended contact may not be deeper, at any instant of its window, than the same pair
  /// at the grasp or release instant itself by more than this (m): a finger that cuts through
  /// the object on its way to the grasp is a collision, not a grasp.
  double contact_depth_slack = 1e-3;
  /// Deepest overlap an intended contact may have at its instant (m): a grasp squeezes, it
  /// does not pass through.
  double max_contact_depth = 0.005;
  /// Slack on a held object's max_tilt (rad) where the scenario keeps it upright.
  double tilt_slack = 1e-9;
  /// Distances are exact below this (m); a pair whose bounding spheres keep it farther apart
  /// is not evaluated, and an obstacle never nearer is reported with that lower bound. The
  /// verdict is the same whenever it exceeds distance_tolerance; a finite value makes meshes
  /// cheap to verify (docs/verify.md).
  double exact_below = std::numeric_limits<double>::infinity();
};

/// A held object kept upright (the scenario's keep_upright) during a phase: its largest tilt
/// from world up over the samples, on the true geometry's object pose.
struct TiltCheck {
  std::string object;
  double allowed = 0.0;  ///< max_tilt (rad)
  double largest = 0.0;  ///< rad
  double time = 0.0;     ///< s, task time of the largest
  bool violation = false;  ///< largest > allowed + tilt_slack
};

/// The smallest distance over a phase between the robot (with what it carries) and one
/// obstacle: a scene object, a body part, or the robot itself.
struct ObstacleDistance {
  std::string obstacle;  ///< object name, body part name ("torso"), or "self"
  double distance = std::numeric_limits<double>::infinity();  ///< m; < 0: overlap
  std::string part;      ///< robot side: link, "palm", "held:<object>"
  std::string other;     ///< obstacle side: the object, body part, or robot link (self)
  double time = 0.0;     ///< s, task time of the closest sample
  bool depth_exact = true;  ///< for an overlap, see DistanceRecord
  bool violation = false;   ///< distance < VerifyOptions::distance_tolerance
};

/// A contact the task intends: hand and grasped object at a grasp or release, the carried
/// object on its support when it is lifted off or set down. A violation only when it is
/// deeper than the contact itself (see VerifyOptions::contact_depth_slack).
struct IntendedContact {
  std::string reason;  ///< "grasp", "held", "release", "lift-off", "set-down"
  std::string part;    ///< robot side
  std::string other;   ///< the object (or the support)
  double distance = std::numeric_limits<double>::infinity();  ///< m, smallest over the window
  double time = 0.0;   ///< s, task time
  bool touching = false;  ///< distance < distance_tolerance: the contact happens
  /// Closest distance of these pairs at the grasp or release instant (m): the contact meant.
  double reference = std::numeric_limits<double>::infinity();
  /// Deepest excursion of a pair beyond its own depth at the instant, min(d_instant, 0) − d
  /// (m); 0 when no pair ever gets deeper than it is at the instant. With the part, the task
  /// time, the pair's distance then and at the instant (m).
  double excess = 0.0;
  std::string excess_part;
  double excess_time = 0.0;
  double excess_distance = 0.0;
  double excess_reference = 0.0;
  /// excess > contact_depth_slack, or the instant itself deeper than max_contact_depth.
  bool violation = false;
};

/// A joint leaving its position, velocity or acceleration limit during a phase.
struct LimitViolation {
  std::string kind;   ///< "position", "velocity", "acceleration"
  int joint = 0;      ///< 0-based joint index
  double value = 0.0; ///< worst value (rad, rad/s, rad/s²)
  double limit = 0.0; ///< the limit it passes (q_min or q_max; ±ω_max; ±α_max)
  double time = 0.0;  ///< s, task time of the worst sample
  int samples = 0;    ///< samples of the phase outside the limit
};

/// The state change at a boundary: task start → first phase, phase → phase, movement →
/// movement, and last phase → rest at the task end.
struct Jump {
  std::string where;   ///< e.g. "pick_juice: approach -> retreat"
  double time = 0.0;   ///< s, task time
  double position = 0.0, velocity = 0.0, acceleration = 0.0;  ///< largest |Δ| over the joints
  int position_joint = -1, velocity_joint = -1, acceleration_joint = -1;
  /// Start time of the phase minus the end of the previous one (s): 0 on a continuous time
  /// axis; more than 1e-9 s either way is a violation.
  double time_gap = 0.0;
  /// A deliberate stop: "grasp", "release", "task end"; empty elsewhere. The arm must be at
  /// rest there (VerifyOptions::stop_velocity, stop_acceleration). "hand-over" at the task's
  /// end when the scenario asks for one (settings.hand_over_at_end): a continuity check.
  std::string stop;
  /// Largest |q̇| (rad/s) and |q̈| (rad/s²) over the joints on either side of the boundary,
  /// with their joints: 0 at a stop that is reached and left at rest.
  double rest_velocity = 0.0, rest_acceleration = 0.0;
  int rest_velocity_joint = -1, rest_acceleration_joint = -1;
  bool violation = false;
};

/// The palm at the end of a phase against the pose the task asks for there.
struct PoseCheck {
  std::string target;  ///< what the pose is, e.g. "grasp of juice_bottle", "target front"
  bool has_pose = false;     ///< false for a move to a posture (only posture_error applies)
  double position_error = 0.0;     ///< ‖p_P − p*‖ (m)
  double orientation_error = 0.0;  ///< ‖x_H − x_t‖² + ‖z_H − z_t‖² (the planner's measure)
  double angle_error = 0.0;        ///< rotation angle between the two frames (rad)
  double posture_error = 0.0;      ///< largest |Δq| of the hand (and of the arm for a posture), rad
  bool violation = false;
};

struct PhaseReport {
  std::string name;  ///< "transport", "approach", "retreat"
  std::string kind;  ///< the closed form
  double start_time = 0.0, duration = 0.0;  ///< s
  int samples = 0;
  std::string held;  ///< the object carried during the phase, empty if none
  Jump entry;        ///< the boundary before this phase
  std::vector<ObstacleDistance> distances;  ///< one per scene object, body part, and "self"
  std::vector<IntendedContact> contacts;
  std::vector<LimitViolation> limits;
  double peak_velocity_ratio = 0.0;      ///< max_k,t |q̇_k| / ω_max,k
  double peak_acceleration_ratio = 0.0;  ///< max_k,t |q̈_k| / α_max,k
  std::optional<TiltCheck> tilt;         ///< when the carried object is kept upright
  PoseCheck pose;
  bool clean() const;
};

struct MovementReport {
  std::string name;
  MovementType type = MovementType::kMove;
  /// False for a movement the planner did not plan (status failed): nothing to check.
  bool planned = true;
  std::string failure;  ///< the planner's reason when !planned
  std::vector<PhaseReport> phases;
  bool clean() const;  ///< every phase clean (a movement not planned is clean: it has no motion)
};

struct VerifyReport {
  std::string scenario;  ///< Problem::source
  VerifyOptions options;
  std::vector<MovementReport> movements;
  Jump task_end;          ///< last phase → rest (or the hand-over the scenario asks for)
  long long samples = 0;  ///< instants checked over the whole plan
  double verify_ms = 0.0; ///< wall clock of verify_plan
  /// Every check passed.
  bool clean() const;
  /// One line per violation ("pick_juice / transport: collision forearm / bottle_2 -3.2 mm at
  /// 4.512 s"), in plan order; empty when clean.
  std::vector<std::string> violations() const;
};

/// Longest phase verify_plan samples (s): an hour, 3.6 million instants at 1 ms.
inline constexpr double kMaxVerifyPhaseDuration = 3600.0;

/// Why a plan does not belong to a problem: `field` in the result's terms
/// ("movements[1].name", "dof") and what differs.
struct PlanMismatch {
  std::string field;
  std::string message;
};
/// The first mismatch between the plan and the problem's task (movement count, names, types,
/// phase names and order, posture sizes, phase durations finite, positive and at most
/// kMaxVerifyPhaseDuration), if any.
std::optional<PlanMismatch> find_plan_mismatch(const Problem& problem, const Plan& plan);

/// Verifies `plan` against `problem`. Throws std::invalid_argument when the plan does not
/// belong to the problem (find_plan_mismatch) or the options are invalid; whatever the plan's
/// trajectories do is reported, never thrown.
VerifyReport verify_plan(const Problem& problem, const Plan& plan, const VerifyOptions& options = {});

/// The report for people: per movement and phase the distances, limits, jumps, pose errors;
/// then the violations (only their count when list_violations is false: `hump verify` writes
/// them to stderr), or "clean".
std::string verify_summary(const VerifyReport& report, bool list_violations = true);

/// The report as a JSON document (schema "hump.verify/2", SI units; docs/verify.md).
std::string verify_to_json(const VerifyReport& report);

}  // namespace hump
