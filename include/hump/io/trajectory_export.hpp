// Trajectories a controller can execute: a plan's phases sampled from their closed forms
// (Phase::evaluate) at a fixed rate on the task's time axis, and the whole task written as
// one ROS JointTrajectory-shaped document (`hump plan --trajectory FILE`, YAML or JSON).
// Deterministic: the same plan and rate give the same bytes.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hump/plan/plan_result.hpp"
#include "hump/robot/robot_model.hpp"

namespace hump {

/// The rate of the trajectory file when none is given (Hz).
inline constexpr double kDefaultTrajectoryRate = 100.0;
/// The highest rate accepted (Hz): above it a task of a minute no longer fits in memory as text.
inline constexpr double kMaxExportRate = 10000.0;

/// Throws hump::InputError (field `--rate`) unless rate_hz is finite and in (0, kMaxExportRate].
void check_export_rate(double rate_hz);

/// The instants (s, task axis) at which the span [start, end] is sampled at rate_hz: `start`
/// (when with_start), the grid instants k / rate_hz (k an integer) at least half a period from
/// `start` and from `end`, and `end`. So steps are one period, except next to `start` and
/// `end`, where they are between 1/2 and 3/2 periods.
std::vector<double> rate_instants(double start, double end, double rate_hz, bool with_start);

/// One phase sampled at a rate: t on the task's time axis (s), q, q̇, q̈ from the closed form
/// (dof × samples), and the palm position by forward kinematics (m, world frame).
struct RatePhaseSamples {
  std::string name;  ///< "transport", "approach", "retreat"
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd;
  Eigen::Matrix3Xd palm;
};

/// Every phase of `movement` at rate_hz, each from its start to its end inclusive (so a
/// boundary instant is in both phases, as in the planner's samples).
std::vector<RatePhaseSamples> sample_movement_at_rate(const RobotModel& robot,
                                                      const MovementResult& movement,
                                                      double rate_hz);

/// A joint trajectory as ROS's trajectory_msgs/JointTrajectory holds it: one point per
/// instant, positions (rad), velocities (rad/s), accelerations (rad/s²) and time_from_start
/// (s) strictly increasing. Matrices are dof × points.
struct JointTrajectory {
  std::vector<std::string> joint_names;
  Eigen::VectorXd time_from_start;
  Eigen::MatrixXd positions, velocities, accelerations;
  Eigen::Index points() const { return time_from_start.size(); }
};

/// The movements of `plan` that planned ok, in order, as one trajectory sampled at rate_hz
/// on the task's time axis: the first phase's start, then per phase its rate_instants() after
/// its start, its end included. A boundary between phases is one point, the earlier phase's
/// end. Throws hump::InputError for a bad rate.
JointTrajectory sample_task_trajectory(const RobotModel& robot, const Plan& plan, double rate_hz);

enum class TrajectoryFormat { kYaml, kJson };

/// The format of a trajectory file by its extension (.yaml, .yml, .json; any case); none for
/// another extension.
std::optional<TrajectoryFormat> trajectory_format_of(const std::string& path);

/// The document: `joint_names`, then `points`, each {positions, velocities, accelerations,
/// time_from_start}; numbers in the shortest form that reads back to the same double. The
/// YAML has a comment header (units) and writes every number with a decimal point, so that
/// YAML 1.1 readers (PyYAML) read floats too.
std::string trajectory_to_json(const JointTrajectory& trajectory);
std::string trajectory_to_yaml(const JointTrajectory& trajectory);

/// Writes sample_task_trajectory() to `path` atomically, in the format its extension names.
/// Throws hump::InputError for an unknown extension (before writing anything) or a bad rate,
/// std::runtime_error when the file cannot be written.
void write_trajectory_file(const std::string& path, const RobotModel& robot, const Plan& plan,
                           double rate_hz = kDefaultTrajectoryRate);

/// Throws hump::InputError (field `--trajectory`) unless trajectory_format_of(path) is known.
void check_trajectory_path(const std::string& path);

}  // namespace hump
