#include "hump/plan/hand_posture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hump/robot/collision.hpp"
#include "hump/robot/hand.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {

namespace {

// Flexion range shared by the three fingers (rad): the tightest limits, shrunk by the margin.
std::pair<double, double> flexion_range(const RobotModel& robot, const PlannerSettings& s) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    lo = std::max(lo, robot.q_min[robot.finger_index(k)] + s.limit_margin);
    hi = std::min(hi, robot.q_max[robot.finger_index(k)] - s.limit_margin);
  }
  if (!(lo < hi))
    throw std::invalid_argument("hand posture: finger flexion range is empty after the limit "
                                "margin of " + std::to_string(s.limit_margin) + " rad");
  return {lo, hi};
}

std::string mm(double metres) {
  std::ostringstream os;
  os.precision(4);
  os << metres * 1e3 << " mm";
  return os.str();
}

Eigen::VectorXd hand_posture(const RobotModel& robot, double flexion) {
  Eigen::VectorXd h(RobotModel::kHandJoints);
  const int s = robot.spread_index();
  h[0] = std::clamp(0.0, robot.q_min[s], robot.q_max[s]);
  h.tail(3).setConstant(flexion);
  return h;
}

}  // namespace

double fingertip_cover_radius(const RobotModel& robot) {
  std::vector<std::string> tips;
  for (const CapsuleLink& c : robot.shapes.capsules)
    for (int k = 0; k < 3; ++k)
      if (c.point_b == finger_point(k, kTip) || c.point_a == finger_point(k, kTip))
        tips.push_back(c.name);
  double r = 0.0;
  for (const CollisionSphere& s : make_collision_spheres(robot, Kinematics(robot)))
    if (std::find(tips.begin(), tips.end(), s.link) != tips.end()) r = std::max(r, s.radius);
  return r;
}

GripRange barrett_grip_range(const RobotModel& robot, const PlannerSettings& settings) {
  const auto [lo, hi] = flexion_range(robot, settings);
  const BarrettHand& hand = robot.hand;
  GripRange r;
  r.widest = std::min(hand.max_aperture, barrett_grip_width(hand, lo));
  // The width falls with flexion up to the first local minimum (the distal links then turn
  // back out); the closure is only solved on that falling branch.
  const int kScan = 2000;
  double previous = barrett_grip_width(hand, lo);
  r.narrowest = previous;
  for (int i = 1; i <= kScan; ++i) {
    const double w = barrett_grip_width(hand, lo + (hi - lo) * i / kScan);
    if (w > previous) break;
    r.narrowest = previous = w;
  }
  r.narrowest = std::max(r.narrowest, 0.0);
  return r;
}

namespace {

// A parallel gripper, planned with its fingers fixed open: nothing moves; the object must fit
// between them with kGraspGap each side — and, where the fingers close, be wide enough for
// them to hold it — and its centre sits `depth` along z_H from the hand frame.
PowerGrasp gripper_grasp(const RobotModel& robot, double object_width) {
  const double width = robot.gripper.width;
  if (object_width + 2.0 * kGraspGap > width)
    throw std::domain_error("plan_power_grasp: object width " + mm(object_width) + " plus " +
                            mm(2.0 * kGraspGap) + " is wider than the gripper's fingers are apart (" +
                            mm(width) + ")");
  if (robot.gripper.closed_width && object_width < *robot.gripper.closed_width)
    throw std::domain_error("plan_power_grasp: object width " + mm(object_width) +
                            " is narrower than the gripper's fingers close (" +
                            mm(*robot.gripper.closed_width) + "): they cannot hold it");
  PowerGrasp g;
  g.object_width = object_width;
  g.grip_width = width;
  g.palm_distance = robot.gripper.depth;
  g.grasp = g.preshape = g.release = Eigen::VectorXd(0);
  return g;
}

}  // namespace

PowerGrasp plan_power_grasp(const RobotModel& robot, double object_width,
                            const PlannerSettings& settings) {
  if (!std::isfinite(object_width) || !(object_width > 0.0))
    throw std::invalid_argument("plan_power_grasp: object width " + std::to_string(object_width) +
                                " m must be positive");
  if (!(settings.grip_width_ratio >= 1.0))
    throw std::invalid_argument("plan_power_grasp: grip_width_ratio " +
                                std::to_string(settings.grip_width_ratio) +
                                " must be at least 1 (the grip opens wider than the object)");
  if (!(settings.preshape_extra >= 0.0))
    throw std::invalid_argument("plan_power_grasp: preshape_extra " +
                                std::to_string(settings.preshape_extra) + " rad must be ≥ 0");
  if (robot.hand_kind == HandKind::kParallelGripper) return gripper_grasp(robot, object_width);
  const auto [lo, hi] = flexion_range(robot, settings);
  const GripRange range = barrett_grip_range(robot, settings);
  if (object_width > range.widest || object_width < range.narrowest)
    throw std::domain_error("plan_power_grasp: object width " + mm(object_width) +
                            " is outside the hand's grip range [" + mm(range.narrowest) + ", " +
                            mm(range.widest) + "]");

  // The closure equation places the fingertips' axis points; their covering spheres reach
  // fingertip_cover_radius further in. The original's ratio opened the grip by 0.1·w on each
  // side, less than that radius below ~120 mm (a 50 mm cylinder had the distal links 5 mm
  // inside it at the grasp), so the grip opens at least by the radius plus kGraspGap.
  const double tip_radius = fingertip_cover_radius(robot);
  const double thinnest = object_width + 2.0 * (tip_radius + kGraspGap);
  if (thinnest > range.widest)
    throw std::domain_error("plan_power_grasp: object width " + mm(object_width) +
                            " plus the fingertips' " + mm(thinnest - object_width) +
                            " is wider than the hand opens (" + mm(range.widest) + ")");
  PowerGrasp g;
  g.object_width = object_width;
  g.tip_radius = tip_radius;
  g.grip_width =
      std::min(std::max(settings.grip_width_ratio * object_width, thinnest), range.widest);
  // grip_width ≤ width at `lo`, so the closure angle on the falling branch is ≥ lo.
  g.flexion = std::clamp(barrett_closure_angle(robot.hand, g.grip_width, hi), lo, hi);
  g.palm_distance = barrett_palm_distance(robot.hand, g.flexion);
  g.grasp = hand_posture(robot, g.flexion);
  // The pre-shape is the original's: preshape_extra wider than its grasp, the closure for
  // ratio · width without the fingertips (so ~7° wider than ours, and no wider than before).
  const double original = std::clamp(
      barrett_closure_angle(robot.hand, std::min(settings.grip_width_ratio * object_width,
                                                 range.widest), hi),
      lo, hi);
  g.preshape = hand_posture(
      robot, std::max(std::min(original - settings.preshape_extra, g.flexion), lo));
  g.release = g.preshape;
  return g;
}

double shape_extent(const Shape& shape, const Eigen::Vector3d& u_O) {
  const double n = u_O.norm();
  if (!(n > 0.0)) throw std::invalid_argument("shape_extent: direction must be non-zero");
  const Eigen::Vector3d u = u_O / n;
  if (const auto* box = std::get_if<Box>(&shape)) return box->size.dot(u.cwiseAbs());
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    const double axial = std::abs(u.z());
    return 2.0 * cyl->radius * std::sqrt(std::max(0.0, 1.0 - axial * axial)) +
           cyl->height * axial;
  }
  return 2.0 * std::get<Sphere>(shape).radius;
}

double grasp_width(const Object& object, const GraspSpec& grasp) {
  const double w = grasp.width ? *grasp.width
                               : shape_extent(object.shape, grasp.X_OG.linear().col(1));
  if (!std::isfinite(w) || !(w > 0.0))
    throw std::invalid_argument("grasp_width: object '" + object.name + "' has width " +
                                std::to_string(w) + " m across the fingers; expected > 0");
  return w;
}

}  // namespace hump
