// The hand (palm) path of a plan, sampled densely from the closed forms: each phase's
// Phase::evaluate at a fixed rate, forward kinematics for the position and the palm Jacobian
// for the exact velocity J(q)·q̇. Not the planner's coarse N_steps samples.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hump/metrics/hand_path.hpp"
#include "hump/plan/plan_result.hpp"
#include "hump/robot/robot_model.hpp"

namespace hump {

/// A phase of a movement, by index into Plan::movements and MovementResult::phases.
struct PhaseRef {
  int movement = 0;
  int phase = 0;
};

/// Where one phase lies in the samples.
struct PhaseSpan {
  std::string movement;              ///< movement name
  std::string phase;                 ///< "transport", "approach", "retreat"
  double t0 = 0.0, t1 = 0.0;         ///< s, on the task clock
  Eigen::Index first = 0, last = 0;  ///< sample indices, inclusive
};

struct HandSamples {
  Eigen::VectorXd t;   ///< s, on the task clock (PhaseResult::start_time + phase time)
  Eigen::Matrix3Xd p;  ///< palm position p_W (m)
  Eigen::Matrix3Xd v;  ///< palm velocity (m/s), exact: J(q)·q̇
  std::vector<PhaseSpan> spans;
  /// Times (s) where the arm comes to rest: every phase end with zero joint velocity (the end
  /// of an approach at a grasp or release, the end of a movement that stops).
  std::vector<double> stops;

  Eigen::VectorXd speed() const;  ///< |v| (m/s)
  /// The samples as a HandPath for the measures (positions and times only).
  HandPath path() const;
};

/// Samples the given phases in order at `rate_hz` (≥ 10) samples per second, each phase
/// with at least 8 intervals; a phase that starts where the previous one ended shares its
/// first sample with the previous one's last. Throws std::invalid_argument for a bad index,
/// an empty list or a rate below 10 Hz.
HandSamples sample_hand(const RobotModel& robot, const Plan& plan,
                        const std::vector<PhaseRef>& phases, double rate_hz = 1000.0);

/// Every phase of every movement that planned.
std::vector<PhaseRef> all_phases(const Plan& plan);
/// The phases of one movement; without_retreat leaves its retreat out (the paper's convention
/// for a movement's measures).
std::vector<PhaseRef> movement_phases(const Plan& plan, int movement, bool without_retreat = false);
/// The obstacle study's analysed stretch (paper, "Naturalistic obstacles-avoidance"): the
/// retreat of the pick `movement` and the transport and approach of the place after it.
/// Empty when `movement` is not a pick with a retreat followed by a planned place.
std::vector<PhaseRef> avoidance_segment(const Plan& plan, int movement);

}  // namespace hump
