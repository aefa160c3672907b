// Hand target postures of the Barrett hand for picks and places (paper, Algorithm 1, lines
// 5–14, 22–26, 34–38; the original planner's Barrett model): the power grasp, the pre-shape
// before it, the opened hand after a release and the posture held while carrying, with the
// palm-to-object distance dFH of the grasp. Rules and the width choice: docs/target-posture.md.
//
// A hand posture is the hand part of a robot posture: 4 angles (rad), spread then the proximal
// flexion of F1, F2, F3 (RobotModel::kHandJoints).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hump/plan/problem.hpp"
#include "hump/plan/settings.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/robot_model.hpp"
#include "hump/scene/scene.hpp"

namespace hump {

/// Gap (m) the finger spheres keep from the object at the grasp, at least: above the target
/// posture's clearance margin plus its position tolerance (1 mm each by default).
inline constexpr double kGraspGap = 0.003;

/// A power grasp of an object of a given width and the hand postures around it.
///
/// Rule: spread 0, so F3 (the middle finger) opposes F1 and F2, which stand side by side along
/// the palm's x; the fingers close along the palm's y. All three proximal joints take the
/// same flexion, the closure angle of the Barrett equation for `grip_width`, where
///   grip_width = min(max(grip_width_ratio · object_width,
///                        object_width + 2 · (tip_radius + kGraspGap)), widest opening)
/// (the original: ratio 1.2, without the second term). The equation places the fingertips'
/// axis points; the second term keeps their covering spheres (tip_radius,
/// fingertip_cover_radius), and so the true fingers, at least kGraspGap off the object's
/// widest line on each side; the hand's controller closes the last bit.
struct PowerGrasp {
  double object_width = 0.0;   ///< m, across the fingers (along the palm's y)
  double grip_width = 0.0;     ///< m, the opposite-finger distance the closure is solved for
  double tip_radius = 0.0;     ///< m, the fingertips' covering-sphere radius (fingertip_cover_radius)
  double flexion = 0.0;        ///< rad, every finger's proximal flexion at the grasp
  double palm_distance = 0.0;  ///< dFH (m): palm point to the grasp point along z_H
  Eigen::VectorXd grasp;       ///< hand posture at the grasp (size 4, rad)
  Eigen::VectorXd preshape;    ///< before the grasp: the original's pre-shape (size 4), below
  Eigen::VectorXd release;     ///< after a release: the same extra aperture as the pre-shape
  /// While carrying the hand does not move: the held posture is the grasp posture.
  const Eigen::VectorXd& held() const { return grasp; }
};

/// An object in the hand while a task runs: which, where it sits in the palm frame, and the
/// grasp that holds it. The planner, verify and the baselines each track it (verify and the
/// baselines re-derive it from the problem on their own, see their headers).
struct HeldObject {
  std::string object;  ///< its name in the scene
  Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();  ///< its pose in the palm frame
  PowerGrasp grasp;
  /// Spheres covering it, attached to the palm frame (cover_held_object): the planner's
  /// clearances; empty where the true shapes are used (verify, the baselines).
  std::vector<CollisionSphere> spheres;
};

/// The power grasp of an object `object_width` m wide with the robot's hand, with
/// settings.grip_width_ratio and settings.preshape_extra. Finger flexions stay within the
/// finger limits shrunk by settings.limit_margin; the pre-shape and the release are the
/// original's: the closure flexion for grip_width_ratio · width (without the fingertips)
/// minus preshape_extra, never narrower than the grasp, clamped at that lower bound. Spread
/// is 0, clamped into its limits.
/// Throws std::invalid_argument for a width ≤ 0 or non-finite, and std::domain_error (message
/// with the width and the hand's range, in m) when the object is wider than the hand opens or
/// too narrow for the fingers to close on.
PowerGrasp plan_power_grasp(const RobotModel& robot, double object_width,
                            const PlannerSettings& settings);

/// Largest covering-sphere radius (m) of the capsules that end at a fingertip (the planner's
/// collision model, robot/collision.hpp).
double fingertip_cover_radius(const RobotModel& robot);

/// The hand's grip range (m): the opposite-finger distance at the smallest and the largest
/// allowed flexion (limits shrunk by settings.limit_margin), the widest capped at max_aperture.
struct GripRange {
  double narrowest = 0.0;
  double widest = 0.0;
};
GripRange barrett_grip_range(const RobotModel& robot, const PlannerSettings& settings);

/// Extent (m) of a shape along a unit direction u_O given in the shape's frame: the width of
/// the slab between the two supporting planes normal to u. Box: Σ size_i·|u_i|; cylinder:
/// 2r·√(1 − u_z²) + h·|u_z|; sphere: 2r.
double shape_extent(const Shape& shape, const Eigen::Vector3d& u_O);

/// Width of `object` across the fingers for `grasp`: GraspSpec::width when given, else the
/// object's extent along the grasp frame's y axis (the fingers' closing direction): a vertical
/// cylinder grasped from the side gives its diameter, a box the side along y_G, a sphere its
/// diameter. Throws std::invalid_argument when the result is not positive.
double grasp_width(const Object& object, const GraspSpec& grasp);

}  // namespace hump
