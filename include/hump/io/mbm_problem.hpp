// Reading MotionBenchMaker (MBM) problems: MoveIt messages written as YAML, one scene file
// (moveit_msgs/PlanningScene) and one request file (moveit_msgs/MotionPlanRequest) per problem,
// in folders <robot_dir>/problems/<scene>_<robot>/sceneNNNN.yaml + requestNNNN.yaml
// (docs/mbm-problems.md). Every problem in a file is an InputError with file, line, column and
// field path, as for hump's own files; nothing is guessed.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hump/robot/robot_model.hpp"
#include "hump/scene/scene.hpp"

namespace hump {

/// A scene of an MBM problem: its obstacles, in the world frame (= the robot's base frame), and
/// the robot link pairs whose collisions the scene's allowed_collision_matrix allows.
struct MbmScene {
  /// One Object per primitive: a collision object `id` with n primitives gives the Objects
  /// `id`, `id#1`, …, `id#<n-1>`, in the file's order. No targets; no object is a support.
  Scene scene;
  /// Pairs (a, b) of link names with collisions allowed (entry true), each pair once, a before b
  /// in entry_names order; the diagonal is not listed.
  std::vector<std::pair<std::string, std::string>> allowed_pairs;
};

/// Joint name → position (rad for revolute joints, m for prismatic ones), in the file's order.
using MbmJointValues = std::vector<std::pair<std::string, double>>;

/// A motion plan request of an MBM problem.
struct MbmRequest {
  MbmJointValues start;    ///< start_state.joint_state (all joints given, fingers included)
  MbmJointValues goal;     ///< goal_constraints[0].joint_constraints (joint_name, position)
  std::string group_name;  ///< the planning group; empty when absent
  std::string planner_id;  ///< the generator's planner; empty when absent
  std::optional<double> allowed_planning_time;  ///< s; the generator's, not a requirement
};

/// The two files of one problem.
struct MbmProblemFiles {
  std::string scene;         ///< scene name without the robot suffix, e.g. "box"
  int number = 0;            ///< NNNN of sceneNNNN.yaml, e.g. 1
  std::string scene_file;    ///< path of sceneNNNN.yaml
  std::string request_file;  ///< path of requestNNNN.yaml
};

/// Reads a scene file (moveit_msgs/PlanningScene as YAML): world.collision_objects[] with
/// primitives (box [x, y, z] full extents, cylinder [height, radius] along local z, sphere
/// [radius]; m) and primitive_poses (position [x, y, z] m, orientation [x, y, z, w], normalised;
/// composed with the object's `pose` when it has one), and allowed_collision_matrix. Meshes,
/// planes, octomaps and attached objects are rejected, not skipped.
MbmScene read_mbm_scene(const std::string& path);

/// Reads a request file (moveit_msgs/MotionPlanRequest as YAML). Of several goal constraints
/// (alternatives in MoveIt) the first is read; it must be joint constraints only.
MbmRequest read_mbm_request(const std::string& path);

/// The problems under `robot_dir` (e.g. <mbm>/panda): every
/// problems/<scene>_<robot>/sceneNNNN.yaml with its requestNNNN.yaml, where <robot> is
/// robot_dir's folder name. Only the scenes named in `scenes` (all when empty) and numbers in
/// [first, last]; sorted by scene name, then number. Throws InputError naming the folder or
/// file for a missing folder, an unknown scene in `scenes`, a scene file without its request or
/// a request without its scene; std::invalid_argument when first > last.
std::vector<MbmProblemFiles> list_mbm_problems(const std::string& robot_dir,
                                               const std::vector<std::string>& scenes = {},
                                               int first = 1,
                                               int last = std::numeric_limits<int>::max());

/// The MBM data folder (holding panda/ and ur5/): $HUMP_MBM_DIR when set and not empty (as
/// given, even if it is no folder); else shared/benchmarks/mbm beside the source checkout the
/// running executable is in (data_paths.hpp), when that folder exists; else empty.
std::string mbm_data_dir();

/// What to print when mbm_data_dir() is empty: where the data comes from and how to point
/// hump at it.
extern const char* const kMbmDataMissing;

/// The planner's spheres of a MotionBenchMaker robot: its spherized URDF's (approximate), those
/// grown to hold the collision meshes (grow_spheres_to_cover), or a cover of the meshes.
enum class MbmSpheres { kSpherized, kGrown, kCover };

/// The robot of a MotionBenchMaker folder `robot_dir` named R: R.urdf (links, joints, collision
/// meshes for verify), R.srdf (the first group with a chain, named states, disabled pairs) and,
/// for kSpherized, R_spherized.urdf (the spheres). Throws InputError naming a missing file.
/// `hand_offset`: the hand frame in the group's tip link's frame.
RobotModel read_mbm_robot(const std::string& robot_dir, MbmSpheres spheres = MbmSpheres::kSpherized,
                          const Eigen::Isometry3d& hand_offset = Eigen::Isometry3d::Identity());

}  // namespace hump
