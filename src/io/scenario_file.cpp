#include "hump/io/scenario_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>

#include "hump/io/mbm_problem.hpp"
#include "hump/io/robot_file.hpp"
#include "hump/io/urdf_robot.hpp"
#include "hump/io/scene_file.hpp"
#include "yaml_geometry.hpp"
#include "yaml_reader.hpp"
#include "yaml_sections.hpp"
#include "hump/detail/collision_set.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/trajectory/closed_forms.hpp"

namespace hump {

namespace {

namespace fs = std::filesystem;

// A direction shorter than this is taken for a mistake (a zero vector), not normalised.
constexpr double kMinDirectionNorm = 1e-6;
constexpr double kMaxClearance = 1.0;  // m: far beyond any planner clearance
constexpr NumberSpec kClearanceSpec{Quantity::kLength, 0.0, kMaxClearance};
constexpr NumberSpec kPositionToleranceSpec{Quantity::kLength, 0.0, kMaxClearance, true};
// ‖x_H − x_t‖² + ‖z_H − z_t‖² of two unit-vector pairs is at most 8.
constexpr NumberSpec kOrientationToleranceSpec{Quantity::kPlain, 0.0, 8.0, true};
constexpr NumberSpec kSolverToleranceSpec{Quantity::kPlain, 0.0, 1e6, true};
constexpr NumberSpec kLambdaSpec{Quantity::kPlain, 0.0, 1e6};
constexpr NumberSpec kNonNegativeAngleSpec{Quantity::kAngle, 0.0, kMaxAngle};
constexpr NumberSpec kGripRatioSpec{Quantity::kPlain, 1.0, 10.0};
constexpr NumberSpec kDirectionSpec{Quantity::kPlain, -1e6, 1e6};
constexpr NumberSpec kMaxTiltSpec{Quantity::kAngle, 0.0, std::numbers::pi / 2.0, true};

const std::vector<std::string_view> kSettingsKeys = {"lambda",
                                                     "position_tolerance",
                                                     "orientation_tolerance",
                                                     "obstacle_clearance",
                                                     "body_clearance",
                                                     "target_clearance",
                                                     "self_clearance",
                                                     "limit_margin",
                                                     "n_min",
                                                     "n_max",
                                                     "bounce_time",
                                                     "timing_units",
                                                     "epsilon_t",
                                                     "preshape_extra",
                                                     "grip_width_ratio",
                                                     "handoff_overshoot",
                                                     "hand_over_at_end", "via_postures",
                                                     "dense_check_factor",
                                                     "target_solver",
                                                     "bounce_solver"};
const std::vector<std::string_view> kSolverKeys = {
    "tolerance",      "acceptable_tolerance", "constraint_tolerance",
    "max_iterations", "max_wall_time",        "hessian",
    "mu_init",        "warm_start",           "print_level"};
const std::vector<std::string_view> kMovementKeys = {
    "name",   "type",     "target",  "posture",         "hand",
    "object", "approach", "retreat", "avoid_obstacles", "obstacle_clearance", "keep_upright"};
const std::vector<std::string_view> kMovementTypes = {"move", "pick", "place"};
const std::vector<std::string_view> kHandJointNames = {"spread", "f1", "f2", "f3"};

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::vector<std::string_view> with_pose_keys(std::vector<std::string_view> keys) {
  keys.insert(keys.end(), kPoseKeys.begin(), kPoseKeys.end());
  return keys;
}

bool contains(const std::vector<std::string_view>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// A plain number accepted by `accept`; any other value fails with `expected`. For values the
// NumberSpec ranges cannot state (integers, open intervals, times in s).
template <typename Accept>
double read_checked(const YamlNode& node, const std::string& expected, Accept accept) {
  double value = 0.0;
  try {
    value = node.number(NumberSpec{});
  } catch (const InputError&) {
    node.fail_expected(expected);
  }
  if (!accept(value)) node.fail_expected(expected);
  return value;
}

int read_int(const YamlNode& node, int lo, int hi) {
  const std::string expected =
      "an integer within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return static_cast<int>(read_checked(
      node, expected, [&](double v) { return v == std::floor(v) && v >= lo && v <= hi; }));
}

// Times are always in seconds (docs/robot-file.md, "Units").
double read_seconds(const YamlNode& node, double hi) {
  return read_checked(node, "a time in s within (0, " + format_number(hi) + "]",
                      [&](double v) { return v > 0.0 && v <= hi; });
}

// --- files named in the scenario ---

std::string resolve_path(const std::string& base_dir, const std::string& file) {
  fs::path path(file);
  if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

// The file a path field names; fails at that field when there is no such regular file, so
// that the message points into the scenario rather than at a path the user never wrote.
std::string existing_path(const YamlNode& node, const std::string& base_dir,
                          const std::string& kind) {
  const std::string name = node.string("the path of a " + kind);
  const std::string path = resolve_path(base_dir, name);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    node.fail("found no " + kind + " \"" + name + "\" (looked for \"" + path +
              "\"; relative paths start at the scenario's folder), expected the path of a "
              "readable " +
              kind);
  return path;
}

std::string existing_file(const YamlNode& map, const std::string& base_dir,
                          const std::string& kind) {
  return existing_path(map.get("file", "the path of a " + kind), base_dir, kind);
}

// A URDF robot: {urdf: PATH, srdf: PATH, spheres: cover | PATH of a spherized URDF, group: NAME},
// or a MotionBenchMaker robot by name: {mbm: panda} (docs/robot-urdf.md).
RobotModel read_urdf_section(const YamlNode& node, const std::string& base_dir) {
  // The hand frame in the tip link's frame (a UR5's tip has its x along the tool, say).
  Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();
  if (const std::optional<YamlNode> h = node.find("hand")) {
    h->expect_map("the hand frame in the tip link's frame: {position: [x, y, z], euler_zyx: [a, b, c]}");
    h->check_keys(kPoseKeys);
    hand = read_pose(*h, Orientation::kOptional);
  }
  if (const std::optional<YamlNode> mbm = node.find("mbm")) {
    node.check_keys({"mbm", "spheres", "hand"});
    const std::string name = mbm->string("a MotionBenchMaker robot: panda or ur5");
    if (name != "panda" && name != "ur5")
      mbm->fail("found \"" + name + "\", expected a MotionBenchMaker robot: panda or ur5");
    const std::string dir = mbm_data_dir();
    if (dir.empty()) mbm->fail(std::string("found no MotionBenchMaker data: ") + kMbmDataMissing);
    MbmSpheres spheres = MbmSpheres::kSpherized;
    if (const std::optional<YamlNode> s = node.find("spheres")) {
      const std::string v = s->string("spherized or cover");
      if (v == "cover")
        spheres = MbmSpheres::kCover;
      else if (v != "spherized")
        s->fail("found \"" + v + "\", expected spherized or cover");
    }
    return read_mbm_robot(dir + "/" + name, spheres, hand);
  }
  node.check_keys({"urdf", "srdf", "spheres", "group", "hand"});
  UrdfRobotOptions o;
  o.hand_offset = hand;
  o.urdf = existing_path(node.get("urdf", "the URDF file"), base_dir, "URDF file");
  if (node.has("srdf")) o.srdf = existing_path(node.get("srdf", "the SRDF file"), base_dir, "SRDF file");
  if (const std::optional<YamlNode> g = node.find("group")) o.group = g->string("an SRDF group");
  std::string spherized;
  if (const std::optional<YamlNode> s = node.find("spheres")) {
    if (s->is_scalar() && s->text() == "cover")
      o.spheres = SphereSource::kCover;
    else
      spherized = existing_path(*s, base_dir, "spherized URDF");
  }
  if (spherized.empty()) return read_urdf_robot(o);
  return read_urdf_robot_spherized(o, spherized);
}

RobotModel read_robot_section(const YamlNode& node, const std::string& base_dir) {
  node.expect_map("a robot: {file: PATH, arm: NAME}, {urdf: PATH, srdf: PATH}, {mbm: panda} or an "
                  "inline robot map (docs/robot-file.md, docs/robot-urdf.md)");
  if (node.has("urdf") || node.has("mbm")) return read_urdf_section(node, base_dir);
  // An inline robot is a robot file's map; it has no `file` field.
  if (!node.has("file")) return read_robot(node, "");
  node.check_keys({"file", "arm"});
  const std::string path = existing_file(node, base_dir, "robot file");
  std::string arm;
  if (const std::optional<YamlNode> name = node.find("arm"))
    arm = name->string("the name of an arm of the robot file (e.g. right)");
  return read_robot_file(path, arm);
}

// Appends the scenario's own objects or targets to those of a scene file; names must stay
// unique across both.
template <typename Item>
void append_inline(const YamlNode& root, std::string_view key, const std::vector<Item>& own,
                   std::vector<Item>& items, const std::string& scene_file,
                   const std::string& what) {
  if (own.empty()) return;
  const std::vector<YamlNode> nodes = root.get(key, "").items("");
  const std::size_t from_file = items.size();
  for (std::size_t i = 0; i < own.size(); ++i) {
    for (std::size_t j = 0; j < from_file; ++j)
      if (items[j].name == own[i].name)
        nodes[i]
            .get("name", "")
            .fail("found \"" + own[i].name + "\", a name the scene file " + scene_file +
                  " uses already, expected a unique " + what + " name");
    items.push_back(own[i]);
  }
}

Scene read_scene_part(const YamlNode& root, const std::string& base_dir) {
  Scene scene;
  std::string scene_file;
  if (const std::optional<YamlNode> node = root.find("scene")) {
    node->expect_map("a scene file: {file: PATH} (docs/scene-file.md)");
    node->check_keys({"file"});
    scene_file = existing_file(*node, base_dir, "scene file");
    scene = read_scene_file(scene_file);
  }
  const Scene own = read_scene_section(root);
  append_inline(root, "objects", own.objects, scene.objects, scene_file, "object");
  append_inline(root, "targets", own.targets, scene.targets, scene_file, "target");
  return scene;
}

// {axis: [x, y, z] in the object's frame, max_tilt: angle in (0, 90°]}.
// [x, y, z] of any non-zero length, normalised; `what` names it in the message ("an axis").
Eigen::Vector3d read_unit_vector(const YamlNode& node, const std::string& what) {
  const Eigen::Vector3d v = node.vector3(kDirectionSpec);
  const double norm = v.norm();
  if (!(norm >= kMinDirectionNorm))
    node.fail("found " + what + " of length " + format_number(norm) + ", expected a non-zero " +
              what.substr(what.find(' ') + 1) + " [x, y, z] (any length; it is normalised)");
  return v / norm;
}

KeepUpright read_keep_upright(const YamlNode& node) {
  node.expect_map("{axis: [x, y, z] in the object's frame, max_tilt: the largest tilt from up}");
  node.check_keys({"axis", "max_tilt"});
  KeepUpright k;
  k.axis_O = read_unit_vector(node.get("axis", "3 numbers [x, y, z]: the object's axis kept up"),
                              "an axis");
  k.max_tilt = node.number("max_tilt", kMaxTiltSpec);
  return k;
}

std::vector<std::pair<std::string, GraspSpec>> read_grasps(const YamlNode& node, const Scene& scene,
                                                           const RobotModel& robot) {
  node.expect_map("a map from object names to grasps {position, quaternion or euler_zyx, width}");
  std::vector<std::string_view> graspable;
  for (const Object& o : scene.objects) {
    if (!o.support) {
      graspable.push_back(o.name);
      continue;
    }
    // A support is never picked: say so rather than "unknown field".
    if (const std::optional<YamlNode> value = node.find(o.name))
      value->fail("found a grasp of \"" + o.name +
                  "\", a support (support: true), expected grasps of objects that can be picked");
  }
  node.check_keys(graspable);
  const NumberSpec width_spec{Quantity::kLength, 0.0,
                              robot.hand_kind == HandKind::kBarrett ? robot.hand.max_aperture
                                                                    : robot.gripper.width,
                              true};
  std::vector<std::pair<std::string, GraspSpec>> grasps;
  for (const auto& [name, value] : node.entries()) {
    if (name == "units") continue;
    value.expect_map(
        "a grasp: the grasp frame's pose in the object frame (position with quaternion or "
        "euler_zyx, or matrix) and optionally width");
    value.check_keys(with_pose_keys({"width"}));
    GraspSpec grasp;
    // The grasp frame's z axis is the hand's approach axis: never defaulted.
    grasp.X_OG = read_pose(value, Orientation::kRequired);
    if (const std::optional<YamlNode> width = value.find("width"))
      grasp.width = width->number(width_spec);
    grasps.emplace_back(name, grasp);
  }
  return grasps;
}

// --- settings ---

SolverOptions read_solver(const YamlNode& node, SolverOptions s) {
  node.expect_map("IPOPT settings, a map of " + join_names(kSolverKeys, " and "));
  node.check_keys(kSolverKeys);
  s.tolerance = node.number_or("tolerance", kSolverToleranceSpec, s.tolerance);
  s.acceptable_tolerance =
      node.number_or("acceptable_tolerance", kSolverToleranceSpec, s.acceptable_tolerance);
  s.constraint_tolerance =
      node.number_or("constraint_tolerance", kSolverToleranceSpec, s.constraint_tolerance);
  if (const std::optional<YamlNode> v = node.find("max_iterations"))
    s.max_iterations = read_int(*v, 1, 1000000);
  if (const std::optional<YamlNode> v = node.find("max_wall_time"))
    s.max_wall_time = read_seconds(*v, 1e5);
  if (const std::optional<YamlNode> v = node.find("hessian")) {
    const std::vector<std::string_view> modes = {"limited_memory", "exact"};
    const std::string mode = v->string("a Hessian mode: limited_memory or exact");
    if (!contains(modes, mode)) v->fail_unknown_name(modes, "a Hessian mode");
    s.hessian = mode == "exact" ? HessianMode::kExact : HessianMode::kLimitedMemory;
  }
  s.mu_init = node.number_or("mu_init", kSolverToleranceSpec, s.mu_init);
  s.warm_start = node.boolean_or("warm_start", s.warm_start);
  if (const std::optional<YamlNode> v = node.find("print_level"))
    s.print_level = read_int(*v, 0, 12);
  return s;
}

PlannerSettings read_settings(const YamlNode& node, const RobotModel& robot) {
  node.expect_map("planner settings, a map (docs/scenario-file.md, \"Settings\")");
  node.check_keys(kSettingsKeys);
  PlannerSettings s;
  if (const std::optional<YamlNode> v = node.find("lambda"))
    s.lambda = v->numbers(static_cast<std::size_t>(robot.dof()), kLambdaSpec, "(one per joint)");
  s.position_tolerance =
      node.number_or("position_tolerance", kPositionToleranceSpec, s.position_tolerance);
  s.orientation_tolerance =
      node.number_or("orientation_tolerance", kOrientationToleranceSpec, s.orientation_tolerance);
  s.obstacle_clearance = node.number_or("obstacle_clearance", kClearanceSpec, s.obstacle_clearance);
  s.body_clearance = node.number_or("body_clearance", kClearanceSpec, s.body_clearance);
  s.target_clearance = node.number_or("target_clearance", kClearanceSpec, s.target_clearance);
  s.self_clearance = node.number_or("self_clearance", kClearanceSpec, s.self_clearance);
  if (const std::optional<YamlNode> v = node.find("limit_margin")) {
    s.limit_margin = v->number(kNonNegativeAngleSpec);
    // Some posture must fit inside every joint's shrunken range.
    const double narrowest = (robot.q_max - robot.q_min).minCoeff();
    if (2.0 * s.limit_margin >= narrowest)
      v->fail("found " + v->in_file_units(s.limit_margin, Quantity::kAngle) +
              ", expected a margin less than half the narrowest joint range (" +
              v->in_file_units(narrowest, Quantity::kAngle) + ")");
  }
  const std::optional<YamlNode> n_min = node.find("n_min");
  const std::optional<YamlNode> n_max = node.find("n_max");
  if (n_min) s.n_min = read_int(*n_min, 1, 10000);
  if (n_max) s.n_max = read_int(*n_max, 1, 10000);
  if (s.n_min > s.n_max)
    (n_max ? *n_max : *n_min)
        .fail("found n_min " + std::to_string(s.n_min) + " > n_max " + std::to_string(s.n_max) +
              ", expected n_min <= n_max");
  // At or below 1/4 the back-and-forth term starts with unbounded acceleration (14).
  if (const std::optional<YamlNode> v = node.find("bounce_time"))
    s.bounce_time = read_checked(
        *v, "a number within (0.25, 1), the fraction of the transport at the bounce posture",
        [](double t) { return t > kMinSmoothBounceTime && t < 1.0; });
  if (const std::optional<YamlNode> v = node.find("timing_units")) {
    const std::vector<std::string_view> units = {"degrees", "radians"};
    const std::string name = v->string("a timing unit: degrees or radians");
    if (!contains(units, name)) v->fail_unknown_name(units, "a timing unit");
    s.timing_units = name == "degrees" ? TimingUnits::kDegrees : TimingUnits::kRadians;
  }
  if (const std::optional<YamlNode> v = node.find("epsilon_t"))
    s.epsilon_t = read_seconds(*v, 10.0);
  s.preshape_extra = node.number_or("preshape_extra", kNonNegativeAngleSpec, s.preshape_extra);
  s.grip_width_ratio = node.number_or("grip_width_ratio", kGripRatioSpec, s.grip_width_ratio);
  s.handoff_overshoot =
      node.number_or("handoff_overshoot", kNonNegativeAngleSpec, s.handoff_overshoot);
  s.hand_over_at_end = node.boolean_or("hand_over_at_end", s.hand_over_at_end);
  s.via_postures = node.boolean_or("via_postures", s.via_postures);
  if (const std::optional<YamlNode> v = node.find("dense_check_factor"))
    s.dense_check_factor = read_int(*v, 10, 1000);
  if (const std::optional<YamlNode> v = node.find("target_solver"))
    s.target_solver = read_solver(*v, s.target_solver);
  if (const std::optional<YamlNode> v = node.find("bounce_solver"))
    s.bounce_solver = read_solver(*v, s.bounce_solver);
  return s;
}

// --- postures ---

std::string joint_label(const RobotModel& robot, int joint) {
  if (joint < robot.arm_dof()) return "joint " + std::to_string(joint + 1);
  return "hand joint " +
         std::string(kHandJointNames[static_cast<std::size_t>(joint - robot.arm_dof())]);
}

// Angles of joints first … first + count − 1, each within its joint's limits.
Eigen::VectorXd read_joint_angles(const YamlNode& node, const RobotModel& robot, int first,
                                  int count, std::string_view names) {
  const Eigen::VectorXd q = node.numbers(static_cast<std::size_t>(count), kAngleSpec, names);
  const std::vector<YamlNode> items = node.items("");
  for (int k = 0; k < count; ++k) {
    const int j = first + k;
    if (q[k] >= robot.q_min[j] && q[k] <= robot.q_max[j]) continue;
    const YamlNode& item = items[static_cast<std::size_t>(k)];
    item.fail("found " + item.in_file_units(q[k], Quantity::kAngle) +
              ", expected an angle within the limits of " + joint_label(robot, j) + " [" +
              item.in_file_units(robot.q_min[j], Quantity::kAngle) + ", " +
              item.in_file_units(robot.q_max[j], Quantity::kAngle) + "]");
  }
  return q;
}

// `home` or one angle per joint (arm joints, then the hand's spread, f1, f2, f3).
Eigen::VectorXd read_posture(const YamlNode& node, const RobotModel& robot) {
  const std::string names =
      "(" + std::to_string(robot.arm_dof()) + " arm joints, then spread, f1, f2, f3)";
  if (node.is_scalar() && node.text() == "home") return robot.home;
  if (node.is_scalar())
    if (const Eigen::VectorXd* named = robot.find_posture(node.text())) return *named;
  if (!node.is_sequence())
    node.fail_expected("home or " + std::to_string(robot.dof()) + " angles " + names);
  return read_joint_angles(node, robot, 0, robot.dof(), names);
}

// The planner cannot start inside an obstacle: its clearance constraints would be violated
// at t = 0 whatever it does. Checked with the planner's own (conservative) sphere model.
void check_start_clear(const YamlNode& where, const std::string& what, const Eigen::VectorXd& q,
                       const RobotModel& robot, const Scene& scene) {
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(q, data);
  ClearanceSet set(make_collision_spheres(robot, kin), scene_obstacles(scene, robot, "", false));
  set.add_pairs(ObstacleKind::kObject, 0.0);
  set.add_pairs(ObstacleKind::kBody, 0.0);
  if (set.size() == 0) return;
  Eigen::VectorXd g(set.size());
  set.evaluate(data, g);
  Eigen::Index worst = 0;
  const double depth = -g.minCoeff(&worst);
  if (depth <= 0.0) return;
  where.fail("found " + what + " where a collision sphere overlaps an obstacle (" +
             set.pair_name(static_cast<int>(worst)) + " by " +
             where.in_file_units(depth, Quantity::kLength) +
             "), expected a start posture clear of every object and of the robot's body "
             "(the planner's sphere model, docs/collision-model.md)");
}

// --- objects inside the robot's body ---

// A convex polytope for the separating-axis test: vertices, face normals, edge directions.
struct Polytope {
  std::vector<Eigen::Vector3d> vertices, normals, edges;
};

Polytope box_polytope(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half) {
  Polytope p;
  for (int k = 0; k < 8; ++k)
    p.vertices.push_back(X_WB * Eigen::Vector3d((k & 1 ? 1 : -1) * half.x(),
                                                (k & 2 ? 1 : -1) * half.y(),
                                                (k & 4 ? 1 : -1) * half.z()));
  for (int i = 0; i < 3; ++i) p.normals.push_back(X_WB.linear().col(i));
  p.edges = p.normals;
  return p;
}

// The regular 32-sided prism inscribed in a cylinder: inside it, so an overlap of the prism
// is an overlap of the cylinder (it misses only overlaps shallower than 0.5 % of the radius).
Polytope prism_in_cylinder(const Eigen::Isometry3d& X_WC, double radius, double height) {
  constexpr int kSides = 32;
  Polytope p;
  const Eigen::Vector3d axis = X_WC.linear().col(2);
  p.normals.push_back(axis);
  p.edges.push_back(axis);
  for (int k = 0; k < kSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSides;
    const double b = 2.0 * std::numbers::pi * (k + 0.5) / kSides;
    for (double z : {-height / 2, height / 2})
      p.vertices.push_back(X_WC * Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z));
    p.normals.push_back(X_WC.linear() * Eigen::Vector3d(std::cos(b), std::sin(b), 0.0));
    p.edges.push_back(X_WC.linear() * Eigen::Vector3d(-std::sin(b), std::cos(b), 0.0));
  }
  return p;
}

// Separating-axis test: the polytopes share volume deeper than `tolerance` (m) along every
// candidate axis (the face normals of both and the cross products of their edges).
bool polytopes_overlap(const Polytope& a, const Polytope& b, double tolerance) {
  const auto separated_along = [&](const Eigen::Vector3d& axis) {
    double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
    for (const Eigen::Vector3d& v : a.vertices) {
      a_lo = std::min(a_lo, axis.dot(v));
      a_hi = std::max(a_hi, axis.dot(v));
    }
    for (const Eigen::Vector3d& v : b.vertices) {
      b_lo = std::min(b_lo, axis.dot(v));
      b_hi = std::max(b_hi, axis.dot(v));
    }
    return std::min(a_hi - b_lo, b_hi - a_lo) <= tolerance;
  };
  for (const auto* normals : {&a.normals, &b.normals})
    for (const Eigen::Vector3d& n : *normals)
      if (separated_along(n)) return false;
  for (const Eigen::Vector3d& ea : a.edges)
    for (const Eigen::Vector3d& eb : b.edges) {
      const Eigen::Vector3d axis = ea.cross(eb);
      if (axis.norm() > 1e-9 && separated_along(axis.normalized())) return false;
    }
  return true;
}

// Does an object share volume with a body box (touching allowed, 1 µm)?
bool overlaps_body(const Object& object, const BodyBox& body) {
  constexpr double kTouch = 1e-6;
  const Polytope box = box_polytope(body.X_WB, body.half_extents);
  if (const auto* sphere = std::get_if<Sphere>(&object.shape)) {
    // Exact: the box's signed distance at the centre.
    const Eigen::Vector3d p_B = body.X_WB.inverse() * object.X_WO.translation();
    const Eigen::Vector3d outside = (p_B.cwiseAbs() - body.half_extents).cwiseMax(0.0);
    const double inside = std::min((p_B.cwiseAbs() - body.half_extents).maxCoeff(), 0.0);
    return outside.norm() + inside < sphere->radius - kTouch;
  }
  if (const auto* b = std::get_if<Box>(&object.shape))
    return polytopes_overlap(box, box_polytope(object.X_WO, b->size / 2), kTouch);
  const auto& c = std::get<Cylinder>(object.shape);
  return polytopes_overlap(box, prism_in_cylinder(object.X_WO, c.radius, c.height), kTouch);
}

// No object may be inside the robot's body (the torso) at the start: no posture helps, and
// the planner, which keeps the arm off both, would never notice. Located at the object's entry,
// or at scene.file for an object of the scene file.
void check_objects_clear_of_body(const YamlNode& root, const Problem& p) {
  std::vector<YamlNode> inline_nodes;
  if (const std::optional<YamlNode> objects = root.find("objects"))
    inline_nodes = objects->items("");
  const std::size_t from_file = p.scene.objects.size() - inline_nodes.size();
  for (std::size_t i = 0; i < p.scene.objects.size(); ++i) {
    const Object& object = p.scene.objects[i];
    for (const BodyBox& body : p.robot.shapes.body) {
      if (!overlaps_body(object, body)) continue;
      const YamlNode where = i >= from_file ? inline_nodes[i - from_file] : root.get("scene", "");
      const Eigen::Vector3d c = body.X_WB.translation(), size = 2.0 * body.half_extents;
      const auto len = [&](double v) { return where.in_file_units(v, Quantity::kLength); };
      where.fail("found the object \"" + object.name + "\" overlapping the robot's body box \"" +
                 body.name + "\" (centre [" + len(c.x()) + ", " + len(c.y()) + ", " + len(c.z()) +
                 "], size [" + len(size.x()) + ", " + len(size.y()) + ", " + len(size.z()) +
                 "]), expected every object outside the robot's body at the start");
    }
  }
}

// --- the task ---

// The object the hand holds while the task is read, and the pick that took it: for messages.
struct PickedObject {
  std::string object;
  std::string movement;  // the pick that took it
  int line = 0;
};

std::string held_text(const PickedObject& held) {
  return "\"" + held.object + "\" (picked in movement \"" + held.movement + "\" at line " +
         std::to_string(held.line) + ")";
}

// The fields a movement of each type takes.
std::vector<std::string_view> movement_fields(MovementType type) {
  std::vector<std::string_view> fields = {"name", "type"};
  switch (type) {
    case MovementType::kMove:
      fields.insert(fields.end(), {"target", "posture", "hand"});
      break;
    case MovementType::kPick:
      fields.insert(fields.end(), {"object", "approach", "retreat"});
      break;
    case MovementType::kPlace:
      fields.insert(fields.end(), {"target", "object", "approach", "retreat"});
      break;
  }
  fields.insert(fields.end(), {"avoid_obstacles", "obstacle_clearance", "keep_upright"});
  return fields;
}

// Movement names become file names (`hump plan --csv`): a safe alphabet.
std::string read_movement_name(const YamlNode& map,
                               std::vector<std::pair<std::string, int>>& seen) {
  const char* const expected = "a movement name of letters, digits, '_', '-' and '.'";
  const YamlNode node = map.get("name", expected);
  const std::string name = node.string(expected);
  const bool safe = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!safe || name.front() == '.') node.fail_expected(expected);
  for (const auto& [other, line] : seen)
    if (other == name)
      node.fail("found \"" + name + "\" again (first at line " + std::to_string(line) +
                "), expected a unique movement name");
  seen.emplace_back(name, node.line());
  return name;
}

std::string read_target_name(const YamlNode& node, const Scene& scene) {
  const std::string name = node.string("the name of a target of the scene");
  if (scene.find_target(name)) return name;
  std::vector<std::string_view> names;
  for (const Target& t : scene.targets) names.push_back(t.name);
  if (names.empty())
    node.fail("found \"" + name +
              "\", expected the name of a target of the scene (the scene has no targets)");
  node.fail_unknown_name(names, "a target of the scene");
}

std::string read_pick_object(const YamlNode& node, const Problem& p) {
  const std::string name = node.string("the name of an object of the scene");
  const Object* object = p.scene.find_object(name);
  if (!object) {
    std::vector<std::string_view> names;
    for (const Object& o : p.scene.objects)
      if (!o.support) names.push_back(o.name);
    if (names.empty())
      node.fail("found \"" + name +
                "\", expected the name of an object of the scene (it has none that can be "
                "picked)");
    node.fail_unknown_name(names, "an object of the scene");
  }
  if (object->support)
    node.fail("found \"" + name +
              "\", a support (support: true), expected an object that can be picked");
  if (!p.find_grasp(name))
    node.fail("found \"" + name +
              "\", an object without a grasp, expected an object with a "
              "grasp (add it under grasps:)");
  return name;
}

LinearMotion read_linear_motion(const YamlNode& node, const std::string& what) {
  node.expect_map("an " + what + ": {direction: [x, y, z] in the target frame, distance}");
  node.check_keys({"direction", "distance"});
  LinearMotion motion;
  motion.direction_T = read_unit_vector(
      node.get("direction", "3 numbers [x, y, z]: where the hand moves, in the target frame"),
      "a direction");
  motion.distance = node.number("distance", kPositiveLengthSpec);
  return motion;
}

MovementSpec read_movement(const YamlNode& node, const Problem& p,
                           std::vector<std::pair<std::string, int>>& names,
                           std::optional<PickedObject>& held) {
  node.expect_map("a movement: a map with name, type and the type's fields");
  node.check_keys(kMovementKeys);
  MovementSpec m;
  m.name = read_movement_name(node, names);
  const YamlNode type_node = node.get("type", "the movement type: move, pick or place");
  const std::string type = type_node.string("the movement type: move, pick or place");
  if (!contains(kMovementTypes, type))
    type_node.fail_unknown_name(kMovementTypes, "a movement type");
  m.type = type == "move"   ? MovementType::kMove
           : type == "pick" ? MovementType::kPick
                            : MovementType::kPlace;
  const std::vector<std::string_view> fields = movement_fields(m.type);
  for (const auto& [key, value] : node.entries())
    if (key != "units" && !contains(fields, key))
      value.fail("found the field " + key + " in a " + type + ", expected only " +
                 join_names(fields, " and "));

  const RobotModel& robot = p.robot;
  const bool held_before = held.has_value();
  switch (m.type) {
    case MovementType::kMove: {
      const std::optional<YamlNode> target = node.find("target");
      const std::optional<YamlNode> posture = node.find("posture");
      if (target && posture) posture->fail("found both target and posture, expected one of them");
      if (!target && !posture)
        node.fail(
            "missing field target or posture, expected where the move goes: a target's "
            "name, or a posture (home or a list of angles)");
      if (target) m.target = read_target_name(*target, p.scene);
      if (posture) m.posture = read_posture(*posture, robot);
      if (const std::optional<YamlNode> hand = node.find("hand")) {
        if (held)
          hand->fail("found a hand posture while the hand holds " + held_text(*held) +
                     ", expected no hand posture until the object is placed");
        m.hand = read_joint_angles(*hand, robot, robot.arm_dof(), robot.hand_dof(),
                                   "[spread, f1, f2, f3]");
      }
      break;
    }
    case MovementType::kPick: {
      if (held)
        type_node.fail("found a pick while the hand holds " + held_text(*held) +
                       ", expected a place of it before the next pick");
      m.object = read_pick_object(node.get("object", "the name of the object to pick"), p);
      held = PickedObject{m.object, m.name, node.line()};
      break;
    }
    case MovementType::kPlace: {
      if (!held)
        type_node.fail("found a place while the hand holds nothing, expected a pick before it");
      m.target = read_target_name(
          node.get("target", "the name of the target where the held object's grasp frame goes"),
          p.scene);
      if (const std::optional<YamlNode> object = node.find("object")) {
        const std::string name = object->string("the name of the held object");
        if (name != held->object)
          object->fail("found \"" + name + "\", expected " + held_text(*held) +
                       ", the object the hand holds");
      }
      m.object = held->object;
      held.reset();
      break;
    }
  }
  if (const std::optional<YamlNode> approach = node.find("approach"))
    m.approach = read_linear_motion(*approach, "approach");
  if (const std::optional<YamlNode> retreat = node.find("retreat"))
    m.retreat = read_linear_motion(*retreat, "retreat");
  m.avoid_obstacles = node.boolean_or("avoid_obstacles", true);
  if (const std::optional<YamlNode> clearance = node.find("obstacle_clearance"))
    m.obstacle_clearance = clearance->number(kClearanceSpec);
  if (const std::optional<YamlNode> upright = node.find("keep_upright")) {
    // Only what the hand carries can be kept upright: a move or place holding an object, or a
    // pick's retreat.
    const bool carries = m.type == MovementType::kPick ? m.retreat.has_value() : held_before;
    if (!carries)
      upright->fail(std::string("found keep_upright in a ") + std::string(to_string(m.type)) +
                    (m.type == MovementType::kPick ? " without a retreat"
                                                   : " while the hand holds nothing") +
                    ", expected it only where the hand carries an object");
    m.keep_upright = read_keep_upright(*upright);
  }
  return m;
}

Problem read_scenario(const YamlNode& root, const std::string& source,
                      const std::string& base_dir) {
  root.expect_map("a scenario: a map with robot, start_posture, objects, targets and task");
  root.check_keys(kScenarioKeys);
  Problem p;
  p.source = source;
  p.robot = read_robot_section(
      root.get("robot", "the robot: {file: PATH, arm: NAME} or an inline robot map"), base_dir);
  p.scene = read_scene_part(root, base_dir);
  if (const std::optional<YamlNode> grasps = root.find("grasps"))
    p.grasps = read_grasps(*grasps, p.scene, p.robot);
  if (const std::optional<YamlNode> settings = root.find("settings"))
    p.settings = read_settings(*settings, p.robot);

  check_objects_clear_of_body(root, p);
  if (const std::optional<YamlNode> start = root.find("start_posture")) {
    p.start_posture = read_posture(*start, p.robot);
    check_start_clear(*start, "a start posture", p.start_posture, p.robot, p.scene);
  } else {
    p.start_posture = p.robot.home;
    check_start_clear(root, "the home posture (the default start_posture)", p.start_posture,
                      p.robot, p.scene);
  }

  const YamlNode task = root.get("task", "a sequence of movements");
  const std::vector<YamlNode> items = task.items("a sequence of movements");
  if (items.empty()) task.fail_expected("a sequence of at least one movement");
  std::vector<std::pair<std::string, int>> names;
  std::optional<PickedObject> held;
  for (const YamlNode& item : items) p.task.push_back(read_movement(item, p, names, held));
  return p;
}

}  // namespace

Problem read_scenario_string(const std::string& text, const std::string& display_name,
                             const std::string& base_dir) {
  return with_yaml_errors(display_name, [&] {
    const YamlDocument doc = YamlDocument::from_string(text, display_name);
    return read_scenario(doc.root(), display_name, base_dir);
  });
}

Problem read_scenario_file(const std::string& path) {
  return with_yaml_errors(path, [&] {
    const YamlDocument doc = YamlDocument::from_file(path, "scenario file");
    return read_scenario(doc.root(), path, fs::path(path).parent_path().string());
  });
}

}  // namespace hump
