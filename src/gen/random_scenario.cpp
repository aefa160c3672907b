#include "hump/gen/random_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include "hump/io/input_error.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/detail/collision_set.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/detail/target_seeds.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Uniform numbers from the engine's raw output by fixed formulas: std:: distributions are
// implementation-defined and differ across standard libraries; std::mt19937_64 itself is not.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  /// [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// An integer in [lo, hi].
  int integer(int lo, int hi) {
    const int n = hi - lo + 1;
    return lo + std::min(static_cast<int>(unit() * n), n - 1);
  }
  bool coin() { return (engine_() >> 63) != 0; }

 private:
  std::mt19937_64 engine_;
};

// Sampling ranges (m, rad). Docs: docs/random-scenarios.md, "What a scenario holds".
constexpr double kTableTopLo = 0.78, kTableTopHi = 0.92;
constexpr double kNearEdgeLo = -0.35, kNearEdgeHi = -0.10;  // the torso ends at x = -0.078
constexpr double kMaxTableYaw = 8.0 * kDeg;
constexpr double kObjectGap = 0.02;    // between footprints of objects
constexpr double kTableMargin = 0.01;  // footprint inside the table top
constexpr double kAboveTable = 0.002;  // objects rest 2 mm above the top, as in the examples
constexpr double kReachMargin = 0.03;  // below the arm's reach, for every palm pose
constexpr double kMinMove = 0.10, kMaxMove = 0.45;  // pick spot to place spot

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

struct DrawnObject {
  std::string name;
  bool box = false;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box sides; cylinder: diameter, -, height
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  double footprint = 0.0;  // radius of a circle around the footprint, any yaw
  double height() const { return size.z(); }
};

struct DrawnScene {
  Eigen::Vector3d table_center, table_size;
  double table_yaw = 0.0, table_top = 0.0;
  std::vector<DrawnObject> objects;  // objects[0] is picked
  double grasp_yaw_O = 0.0;          // azimuth of the grasp frame in the object frame
  double width = 0.0;                // across the fingers
  Eigen::Vector2d place_xy = Eigen::Vector2d::Zero();
  double place_azimuth = 0.0;  // azimuth of the target frame
  double pick_approach = 0.0, pick_retreat = 0.0, place_approach = 0.0, place_retreat = 0.0;
};

// Is xy (with a footprint radius r) on the table top, inside its margin?
bool on_table(const DrawnScene& s, const Eigen::Vector2d& xy, double r) {
  const Eigen::Vector2d d = xy - s.table_center.head<2>();
  const double c = std::cos(s.table_yaw), si = std::sin(s.table_yaw);
  const double u = c * d.x() + si * d.y(), v = -si * d.x() + c * d.y();
  return std::abs(u) <= s.table_size.x() / 2 - r - kTableMargin &&
         std::abs(v) <= s.table_size.y() / 2 - r - kTableMargin;
}

bool clear_of(const std::vector<DrawnObject>& objects, std::size_t skip, const Eigen::Vector2d& xy,
              double r) {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (i != skip && (objects[i].xy - xy).norm() < objects[i].footprint + r + kObjectGap)
      return false;
  return true;
}

// The azimuth A of a side grasp (z_G = (−cos A, −sin A, 0), see side_grasp_tilt) that
// points from the shoulder at the object, turned outwards by a random angle.
double grasp_azimuth(Draw& draw, const Eigen::Vector2d& xy, const Eigen::Vector3d& shoulder,
                     double side) {
  const Eigen::Vector2d d = xy - shoulder.head<2>();
  return std::atan2(-d.y(), -d.x()) + side * draw.uniform(-10.0 * kDeg, 30.0 * kDeg);
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  return s == "-0.00" ? "0.00" : s;
}
std::string mm(double v) { return num(1000.0 * v); }
std::string deg(double v) { return num(v / kDeg); }

// A side grasp frame of azimuth A is Rz(A)·Ry(β)·Rx(γ): z_G = (−cos A, −sin A, 0) horizontal,
// x_G vertical. Up for the right hand (β = −90°, γ = 0), as in the paper's grasps; down for
// the left (β = 90°, γ = 180°), whose palm frame is the mirror image of the right's with x_H
// reversed (at home x_H points down): the left hand grasps the same way without turning over.
// Returns the euler_zyx tail ", β, γ]".
const char* side_grasp_tilt(bool right) { return right ? ", -90, 0]" : ", 90, 180]"; }

std::string yaml_text(const DrawnScene& s, std::uint64_t seed, const RandomScenarioOptions& o) {
  const bool right = o.arm == ArmSide::kRight;
  const DrawnObject& p = s.objects[0];
  std::string t;
  t += "# Random scenario (hump random; docs/random-scenarios.md): seed " + std::to_string(seed) +
       ", " + (right ? "right" : "left") + " arm, " + std::to_string(s.objects.size()) +
       " objects.\n# Pick " + p.name + ", place it at place_spot, move home.\n";
  t += "units: {length: mm, angle: deg}\n";
  t += "robot: {file: \"" + o.robot_file + "\", arm: " + (right ? "right" : "left") + "}\n";
  t += "start_posture: home\n";
  t += "objects:\n";
  t += "  - {name: table, position: [" + mm(s.table_center.x()) + ", " + mm(s.table_center.y()) +
       ", " + mm(s.table_center.z()) + "], euler_zyx: [" + deg(s.table_yaw) +
       ", 0, 0], shape: {type: box, size: [" + mm(s.table_size.x()) + ", " + mm(s.table_size.y()) +
       ", " + mm(s.table_size.z()) + "]}, support: true}\n";
  for (const DrawnObject& b : s.objects) {
    const double z = s.table_top + kAboveTable + b.height() / 2;
    t += "  - {name: " + b.name + ", position: [" + mm(b.xy.x()) + ", " + mm(b.xy.y()) + ", " +
         mm(z) + "], euler_zyx: [" + deg(b.yaw) + ", 0, 0], shape: ";
    if (b.box)
      t += "{type: box, size: [" + mm(b.size.x()) + ", " + mm(b.size.y()) + ", " + mm(b.size.z()) +
           "]}}\n";
    else
      t += "{type: cylinder, diameter: " + mm(b.size.x()) + ", height: " + mm(b.size.z()) + "}}\n";
  }
  const double place_z = s.table_top + kAboveTable + p.height() / 2;
  t += "targets:\n";
  t += "  - {name: place_spot, position: [" + mm(s.place_xy.x()) + ", " + mm(s.place_xy.y()) +
       ", " + mm(place_z) + "], euler_zyx: [" + deg(s.place_azimuth) + side_grasp_tilt(right) +
       "}\n";
  t += "grasps:\n";
  t += "  " + p.name + ": {position: [0, 0, 0], euler_zyx: [" + deg(s.grasp_yaw_O) +
       side_grasp_tilt(right) + ", width: " + mm(s.width) + "}\n";
  // Directions in the target frame (docs/scenario-file.md): z_G the approach axis, x_G up for
  // the right hand and down for the left, so "lift" is +x_G or −x_G.
  const std::string up = right ? "[1, 0, 0]" : "[-1, 0, 0]";
  const std::string down = right ? "[-1, 0, 0]" : "[1, 0, 0]";
  t += "task:\n";
  t += "  - {name: pick, type: pick, object: " + p.name +
       ", approach: {direction: [0, 0, 1], distance: " + mm(s.pick_approach) +
       "}, retreat: {direction: " + up + ", distance: " + mm(s.pick_retreat) + "}}\n";
  t += "  - {name: place, type: place, target: place_spot, approach: {direction: " + down +
       ", distance: " + mm(s.place_approach) +
       "}, retreat: {direction: [0, 0, -1], distance: " + mm(s.place_retreat) + "}}\n";
  t += "  - {name: move_home, type: move, posture: home}\n";
  return t;
}

// The geometric context every draw needs, from the robot of the options.
struct Context {
  RobotModel robot;
  Eigen::Vector3d shoulder;
  double reach = 0.0;
  double width_lo = 0.0, width_hi = 0.0;  // widths the power grasp takes
  double side = 1.0;                      // +1 right arm, −1 left (mirrors y)
};

DrawnObject draw_obstacle(Draw& draw, int index) {
  DrawnObject b;
  b.box = draw.coin();
  b.name = (b.box ? "box_" : "cylinder_") + std::to_string(index);
  if (b.box) {
    b.size = {draw.uniform(0.03, 0.20), draw.uniform(0.03, 0.20), draw.uniform(0.03, 0.30)};
    b.yaw = draw.uniform(-kPi / 2, kPi / 2);
    b.footprint = b.size.head<2>().norm() / 2;
  } else {
    const double d = draw.uniform(0.03, 0.15);
    b.size = {d, d, draw.uniform(0.03, 0.30)};
    b.footprint = d / 2;
  }
  return b;
}

// A point of the working region in front of the arm's shoulder, on the table and clear of
// the objects but `skip`; nullopt after 60 tries.
std::optional<Eigen::Vector2d> free_spot(Draw& draw, const Context& c, const DrawnScene& s,
                                         std::size_t skip, double r) {
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d xy(draw.uniform(-0.75, -0.15),
                             c.shoulder.y() + c.side * draw.uniform(-0.55, 0.45));
    if (on_table(s, xy, r) && clear_of(s.objects, skip, xy, r)) return xy;
  }
  return std::nullopt;
}

std::optional<DrawnScene> draw_scene(Draw& draw, const Context& c, const RandomScenarioOptions& o) {
  DrawnScene s;
  // The table: top height, thickness, size, a small yaw; its corner nearest the robot at x_near.
  s.table_top = draw.uniform(kTableTopLo, kTableTopHi);
  s.table_size = {draw.uniform(0.6, 1.0), draw.uniform(1.2, 2.0), draw.uniform(0.04, 0.10)};
  s.table_yaw = draw.uniform(-kMaxTableYaw, kMaxTableYaw);
  const double half_x = std::abs(std::cos(s.table_yaw)) * s.table_size.x() / 2 +
                        std::abs(std::sin(s.table_yaw)) * s.table_size.y() / 2;
  s.table_center = {draw.uniform(kNearEdgeLo, kNearEdgeHi) - half_x, draw.uniform(-0.15, 0.15),
                    s.table_top - s.table_size.z() / 2};

  // The object to pick: an upright cylinder or box the hand closes on, tall enough that the
  // palm (±45 mm about the grasp height) stays above the table.
  DrawnObject p;
  p.box = draw.coin();
  p.name = (p.box ? "box_1" : "cylinder_1");
  const double h = draw.uniform(0.15, 0.26);
  if (p.box) {
    p.size = {draw.uniform(c.width_lo, c.width_hi), draw.uniform(c.width_lo, c.width_hi), h};
    p.yaw = draw.uniform(-kPi / 2, kPi / 2);
    p.footprint = p.size.head<2>().norm() / 2;
  } else {
    const double d = draw.uniform(c.width_lo, c.width_hi);
    p.size = {d, d, h};
    p.footprint = d / 2;
  }
  const auto spot = free_spot(draw, c, s, 0, p.footprint);
  if (!spot) return std::nullopt;
  p.xy = *spot;
  double azimuth = grasp_azimuth(draw, p.xy, c.shoulder, c.side);
  if (p.box) {
    // A box is grasped across two opposite faces: the azimuth snaps to a face normal.
    const double k = std::round(wrap(azimuth - p.yaw) / (kPi / 2));
    azimuth = p.yaw + k * kPi / 2;
    s.width = static_cast<long>(k) % 2 == 0 ? p.size.y() : p.size.x();
  } else {
    s.width = p.size.x();
  }
  s.grasp_yaw_O = wrap(azimuth - p.yaw);
  s.objects.push_back(p);

  // The obstacles; one that finds no free spot is left out.
  const int n = draw.integer(o.min_objects, o.max_objects);
  for (int i = 2; i <= n; ++i) {
    DrawnObject b = draw_obstacle(draw, i);
    if (const auto xy = free_spot(draw, c, s, s.objects.size(), b.footprint)) {
      b.xy = *xy;
      s.objects.push_back(b);
    }
  }

  // The place: a free spot 10–45 cm from the pick (the picked object's own spot is free).
  bool placed = false;
  for (int k = 0; k < 20 && !placed; ++k) {
    const auto xy = free_spot(draw, c, s, 0, p.footprint);
    if (!xy) break;
    const double moved = (*xy - p.xy).norm();
    if (moved < kMinMove || moved > kMaxMove) continue;
    s.place_xy = *xy;
    placed = true;
  }
  if (!placed) return std::nullopt;
  s.place_azimuth = wrap(grasp_azimuth(draw, s.place_xy, c.shoulder, c.side));
  s.pick_approach = draw.uniform(0.05, 0.12);
  s.pick_retreat = draw.uniform(0.05, 0.12);
  s.place_approach = draw.uniform(0.05, 0.12);
  s.place_retreat = draw.uniform(0.05, 0.12);
  return s;
}

// The palm poses a pick-and-place needs, in task order, from the problem as read back.
struct PalmPoses {
  // pick: approach start, grasp, retreat end; place: approach start, place, retreat end.
  std::vector<Eigen::Isometry3d> all;
  PowerGrasp grasp;
  const Eigen::Isometry3d& pick() const { return all[1]; }
  const Eigen::Isometry3d& place() const { return all[4]; }
};

PalmPoses palm_poses(const Problem& p) {
  const MovementSpec& pick = p.task[0];
  const MovementSpec& place = p.task[1];
  const Object& object = *p.scene.find_object(pick.object);
  const GraspSpec& g = *p.find_grasp(pick.object);
  PalmPoses out;
  out.grasp = plan_power_grasp(p.robot, grasp_width(object, g), p.settings);
  const double dfh = out.grasp.palm_distance;
  const Eigen::Isometry3d X_WG = object.X_WO * g.X_OG;
  const Eigen::Isometry3d X_WT = p.scene.find_target(place.target)->X_WT;
  out.all = {palm_pose_for_target(approach_start_pose(X_WG, *pick.approach), dfh),
             palm_pose_for_target(X_WG, dfh),
             palm_pose_for_target(retreat_end_pose(X_WG, *pick.retreat), dfh),
             palm_pose_for_target(approach_start_pose(X_WT, *place.approach), dfh),
             palm_pose_for_target(X_WT, dfh),
             palm_pose_for_target(retreat_end_pose(X_WT, *place.retreat), dfh)};
  return out;
}

// The hand at palm pose k of palm_poses: pre-shaped before the grasp, closed while carrying,
// open after the release.
Eigen::VectorXd hand_at(const PalmPoses& poses, int k) {
  if (k == 0) return poses.grasp.preshape;
  if (k == 5) return poses.grasp.release;
  return poses.grasp.held();
}

// The task's object and the scene with it where the place puts it: the palm carries it from
// its pose at the grasp (poses.pick()) to the place (poses.place()).
Scene scene_after_place(const Problem& p, const PalmPoses& poses) {
  Scene scene = p.scene;
  for (Object& o : scene.objects)
    if (o.name == p.task[0].object) o.X_WO = poses.place() * poses.pick().inverse() * o.X_WO;
  return scene;
}

// The pairs the planner keeps at palm pose k of palm_poses (planner.cpp's clearance specs):
// before the grasp the object to grasp keeps the target clearance (the fingers may close on it
// at the grasp); carried, the object's spheres clear everything, its support only as far as it
// is from it where it is lifted, put down or slid in; after the release it is the target again.
ClearanceSet clearance_pairs_at(const Problem& p, const Kinematics& kin, const PalmPoses& poses,
                                int k) {
  const std::string& name = p.task[0].object;
  TargetClearanceSpec spec;
  if (k <= 1 || k == 5) {
    spec.target_object = name;
    spec.grasping_target = k != 0;
  } else {
    const Object& object = *p.scene.find_object(name);
    spec.held_object = name;
    spec.held_spheres = cover_held_object(object, poses.pick().inverse() * object.X_WO,
                                          kin.palm_frame(), p.robot.sphere_inflation,
                                          p.robot.palm_sphere_radius);
    spec.held_on_support = k != 3;
    if (k == 3) spec.held_support_poses = {poses.all[3]};
  }
  return make_target_clearances(p.robot, k == 5 ? scene_after_place(p, poses) : p.scene, spec,
                                p.settings);
}

// How far the planner may put a point of the object from where poses.place() would: it
// carries the object as the palm held it at the grasp and lets go where the palm is at the
// place, each within the target tolerances (9) — position ζ_p, and ‖Δx‖² + ‖Δz‖² ≤ ζ_o, which
// bounds the rotation by θ = 2 asin(√ζ_o / 2) — so a point r from the palm moves up to
// 2(ζ_p + θ r). (Scenario 153 of seed 4242: a finger 1.1 mm clear of the object placed
// exactly, 2.8 mm into it placed as planned, 3.8 mm away.)
double placement_slack(const Problem& p, const PalmPoses& poses) {
  const Object& object = *p.scene.find_object(p.task[0].object);
  const double radius = std::visit(
      [](const auto& shape) {
        using S = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<S, Box>) return 0.5 * shape.size.norm();
        else if constexpr (std::is_same_v<S, Cylinder>) return std::hypot(shape.radius, 0.5 * shape.height);
        else return shape.radius;
      },
      object.shape);
  const double r = (poses.pick().inverse() * object.X_WO).translation().norm() + radius;
  const double theta = 2.0 * std::asin(std::sqrt(p.settings.orientation_tolerance) / 2.0);
  return 2.0 * (p.settings.position_tolerance + theta * r);
}

// The home posture, with the hand open as after the release, clear (clearance 0 in the
// planner's spheres) of the object where the place put it, by the placement slack.
bool home_clear_of_placed_object(const Problem& p, const Kinematics& kin, const PalmPoses& poses) {
  TargetClearanceSpec spec;
  spec.obstacle_clearance = 0.0;
  const ClearanceSet pairs =
      make_target_clearances(p.robot, scene_after_place(p, poses), spec, p.settings);
  Eigen::VectorXd q = p.start_posture;
  q.tail(p.robot.hand_dof()) = poses.grasp.release;
  KinematicsData d = kin.make_data();
  kin.forward(q, d);
  Eigen::VectorXd g(pairs.size());
  pairs.evaluate(d, g);
  const double slack = placement_slack(p, poses);
  for (int k = 0; k < pairs.size(); ++k) {
    const ClearancePair& pair = pairs.pairs()[static_cast<size_t>(k)];
    if (!pair.self() && g[k] < slack &&
        pairs.obstacles()[static_cast<size_t>(pair.obstacle)].name == p.task[0].object)
      return false;
  }
  return true;
}

// Damped least squares on the palm pose (position, x_H and z_H axes) over the arm joints,
// clamped into the limits less the margin, from `start`; the hand joints stay as given. An
// answer reaches the pose within half the planner's tolerances. About a millisecond; a miss
// proves nothing.
std::optional<Eigen::VectorXd> solve_reach(const Kinematics& kin, const RobotModel& robot,
                                           Eigen::VectorXd q, const Eigen::Isometry3d& X_WP,
                                           const PlannerSettings& s) {
  const int n = robot.arm_dof();
  const int palm = kin.palm_frame();
  const Eigen::VectorXd lo = robot.q_min.head(n).array() + s.limit_margin;
  const Eigen::VectorXd hi = robot.q_max.head(n).array() - s.limit_margin;
  KinematicsData d = kin.make_data();
  Eigen::Matrix3Xd Jp(3, kin.dof()), Jx(3, kin.dof()), Jz(3, kin.dof());
  Eigen::MatrixXd J(9, n);
  Eigen::VectorXd r(9);
  for (int it = 0; it < 300; ++it) {
    q.head(n) = q.head(n).cwiseMax(lo).cwiseMin(hi);
    kin.forward(q, d);
    const Eigen::Isometry3d& X = d.X_WF[palm];
    r << X.translation() - X_WP.translation(), X.linear().col(0) - X_WP.linear().col(0),
        X.linear().col(2) - X_WP.linear().col(2);
    if (r.head<3>().norm() < 0.5 * s.position_tolerance &&
        r.tail<6>().squaredNorm() < 0.5 * s.orientation_tolerance)
      return q;
    kin.point_jacobian(d, palm, X.translation(), Jp);
    kin.axis_jacobian(d, palm, X.linear().col(0), Jx);
    kin.axis_jacobian(d, palm, X.linear().col(2), Jz);
    J << Jp.leftCols(n), Jx.leftCols(n), Jz.leftCols(n);
    const Eigen::MatrixXd A = J * J.transpose() + 1e-4 * Eigen::MatrixXd::Identity(9, 9);
    Eigen::VectorXd dq = -J.transpose() * A.ldlt().solve(r);
    if (dq.norm() > 0.2) dq *= 0.2 / dq.norm();  // rad: keep the linearisation honest
    q.head(n) += dq;
  }
  return std::nullopt;
}

// A certificate that the palm pose is reachable: an answer of solve_reach from one of the
// starts, with the hand posture `hand`, that also clears every pair of `clearances` (the
// planner's spheres and clearances) when any are given. The first such answer, or nullopt.
std::optional<Eigen::VectorXd> certificate(const Kinematics& kin, const RobotModel& robot,
                                           const std::vector<Eigen::VectorXd>& starts,
                                           const Eigen::VectorXd& hand,
                                           const Eigen::Isometry3d& X_WP,
                                           const ClearanceSet* clearances,
                                           const PlannerSettings& s) {
  KinematicsData d = kin.make_data();
  for (Eigen::VectorXd q : starts) {
    q.tail(robot.hand_dof()) = hand;
    const std::optional<Eigen::VectorXd> answer = solve_reach(kin, robot, q, X_WP, s);
    if (!answer) continue;
    if (!clearances || clearances->size() == 0) return answer;
    kin.forward(*answer, d);
    Eigen::VectorXd g(clearances->size());
    clearances->evaluate(d, g);
    if (g.minCoeff() >= 0.0) return answer;
  }
  return std::nullopt;
}

Context make_context(const RandomScenarioOptions& o) {
  // The robot as the scenarios will read it: a one-movement probe document.
  const std::string probe = "robot: {file: \"" + o.robot_file +
                            "\", arm: " + (o.arm == ArmSide::kRight ? "right" : "left") +
                            "}\ntask: [{name: m, type: move, posture: home}]\n";
  Context c;
  c.robot = read_scenario_string(probe, "hump random (robot)", o.base_dir).robot;
  const Kinematics kin(c.robot);
  KinematicsData d = kin.make_data();
  kin.forward(c.robot.home, d);
  c.shoulder = kin.point(d, kShoulder);
  c.reach = arm_reach(c.robot);
  c.side = o.arm == ArmSide::kRight ? 1.0 : -1.0;
  // Widths the default power grasp closes on with room to spare, within 45–100 mm.
  const GripRange grip = barrett_grip_range(c.robot, PlannerSettings{});
  c.width_lo = std::max(0.045, 1.1 * grip.narrowest);
  c.width_hi = std::min(0.100, 0.9 * grip.widest / PlannerSettings{}.grip_width_ratio);
  if (!(c.width_lo < c.width_hi))
    throw std::invalid_argument("hump random: the robot's hand takes no width in [45, 100] mm");
  return c;
}

}  // namespace

std::uint64_t scenario_seed(std::uint64_t run_seed, std::uint64_t index) {
  // splitmix64 (Steele, Lea, Flood 2014) of the run seed, then of the index mixed in.
  const auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  return mix(mix(run_seed) ^ index);
}

RandomScenario make_random_scenario(std::uint64_t seed, const RandomScenarioOptions& options) {
  if (options.min_objects < 1 || options.max_objects > 6 ||
      options.min_objects > options.max_objects)
    throw std::invalid_argument(
        "hump random: objects per table must be within 1 <= min <= max <= 6");
  if (options.max_attempts < 1) throw std::invalid_argument("hump random: max_attempts < 1");
  const Context c = make_context(options);
  Draw draw(seed);
  RandomScenario out;
  out.seed = seed;
  const auto clock_start = std::chrono::steady_clock::now();
  for (out.attempts = 1; out.attempts <= options.max_attempts; ++out.attempts) {
    const std::optional<DrawnScene> scene = draw_scene(draw, c, options);
    if (!scene) {
      ++out.rejected_reach;  // no free spot in reach for the object or its place
      continue;
    }
    std::string text = yaml_text(*scene, seed, options);
    Problem problem;
    try {
      problem =
          read_scenario_string(text, "random_" + std::to_string(seed) + ".yaml", options.base_dir);
    } catch (const InputError& e) {
      // The home posture overlaps an object: draw again. Anything else is a generator bug.
      if (e.field() != "start_posture") throw;
      ++out.rejected_start;
      continue;
    }
    // Screen 1: every palm pose within the arm's reach of the shoulder (no solve).
    const PalmPoses poses = palm_poses(problem);
    const bool in_reach = std::all_of(poses.all.begin(), poses.all.end(), [&](const auto& X) {
      return (X.translation() - c.shoulder).norm() <= c.reach - kReachMargin;
    });
    if (!in_reach) {
      ++out.rejected_reach;
      continue;
    }
    // Screen 2: a certificate for every palm pose, chained along the task (each from the
    // previous answer, then from home, mid-range, two random postures and the planner's own
    // target-posture seeds): a posture that reaches it and clears the pairs the planner keeps
    // there (clearance_pairs_at). A task none of whose postures clears them is not one.
    const Kinematics kin(problem.robot);
    const RobotModel& robot = problem.robot;
    std::vector<Eigen::VectorXd> starts = {problem.start_posture, problem.start_posture,
                                           (robot.q_min + robot.q_max) / 2};
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd q(robot.dof());
      for (int j = 0; j < robot.dof(); ++j) q[j] = draw.uniform(robot.q_min[j], robot.q_max[j]);
      starts.push_back(q);
    }
    const int fixed_starts = static_cast<int>(starts.size());
    bool certified = true;
    for (int k = 0; k < static_cast<int>(poses.all.size()) && certified; ++k) {
      const Eigen::VectorXd hand = hand_at(poses, k);
      const ClearanceSet pairs = clearance_pairs_at(problem, kin, poses, k);
      Eigen::VectorXd reference = problem.start_posture;
      reference.tail(robot.hand_dof()) = hand;
      starts.resize(static_cast<std::size_t>(fixed_starts));
      const Eigen::Isometry3d& X_WP = poses.all[static_cast<std::size_t>(k)];
      for (const Eigen::VectorXd& arm :
           target_posture_seeds(robot, reference, X_WP, problem.settings)) {
        Eigen::VectorXd q = reference;
        q.head(arm.size()) = arm;
        starts.push_back(q);
      }
      const auto answer = certificate(kin, robot, starts, hand, X_WP, &pairs, problem.settings);
      if (answer) {
        starts[0] = *answer;
      } else {
        certified = false;
        ++(k < 3 ? out.rejected_pick : out.rejected_place);
      }
    }
    // The move home ends at the home posture: not into the placed object.
    if (certified && !home_clear_of_placed_object(problem, kin, poses)) {
      certified = false;
      ++out.rejected_place;
    }
    if (!certified) continue;
    out.yaml = std::move(text);
    out.problem = std::move(problem);
    out.generate_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - clock_start)
            .count();
    return out;
  }
  throw std::runtime_error("hump random: no scene of seed " + std::to_string(seed) +
                           " passed the screens in " + std::to_string(options.max_attempts) +
                           " attempts");
}

}  // namespace hump
