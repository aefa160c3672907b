// The hostile-input corpus tests/data/bad/: one file per error case, each the minimal valid
// file of tests/io/data/ with one defect. Every case is checked for its line, column, field
// and message; every file must raise InputError (and nothing else) through its reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hump/io/input_error.hpp"
#include "hump/io/mbm_problem.hpp"
#include "hump/io/robot_file.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/io/scene_file.hpp"

namespace hump {
namespace {

const std::string kBadDir = std::string(HUMP_SOURCE_DIR) + "/tests/data/bad/";
const std::string kDataDir = std::string(HUMP_SOURCE_DIR) + "/tests/io/data/";

// The generic reader a corpus file targets, by its name's prefix.
void read_by_prefix(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  if (name.starts_with("robot_"))
    read_robot_file(path);
  else if (name.starts_with("scene_"))
    read_scene_file(path);
  else if (name.starts_with("scenario_"))
    read_scenario_file(path);
  else if (name.starts_with("mbm_scene_"))
    read_mbm_scene(path);
  else if (name.starts_with("mbm_request_"))
    read_mbm_request(path);
  else
    FAIL() << name
           << ": corpus files must start with robot_, scene_, scenario_, mbm_scene_ or "
              "mbm_request_";
}

struct BadCase {
  const char* name;  // file tests/data/bad/<name>.yaml
  int line;
  int column;
  const char* field;
  const char* message;  // a substring of what()
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ReportsLineFieldAndMessage) {
  const BadCase& c = GetParam();
  const std::string path = kBadDir + c.name + ".yaml";
  try {
    read_by_prefix(path);
    FAIL() << c.name << ": no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    // The DESIGN.md format: FILE:LINE:COL: ...
    const std::string prefix =
        path + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
    EXPECT_TRUE(std::string(e.what()).starts_with(prefix)) << e.what();
  }
}

// clang-format off
const BadCase kCases[] = {
  // --- YAML level ---
  {"scene_syntax_error", 8, 5, "", "YAML syntax error (end of map flow not found)"},
  {"robot_syntax_error", 13, 3, "", "YAML syntax error (illegal block entry)"},
  {"robot_leading_comma", 3, 1, "", "YAML syntax error (unexpected ',')"},
  {"scene_empty", 1, 1, "", "found an empty document, expected a scene"},
  {"robot_empty", 1, 1, "", "found an empty document, expected a robot"},
  {"scene_multiple_documents", 21, 1, "", "found a second YAML document"},
  {"scene_not_a_map", 3, 1, "", "found a sequence of 2 items, expected a scene: a map"},
  // --- fields ---
  {"scene_missing_field", 9, 5, "objects[1].position", "missing field, expected 3 numbers [x, y, z]"},
  {"robot_missing_field", 10, 5, "joints[1].d", "missing field, expected a length in mm"},
  {"robot_missing_hand_joint", 26, 5, "hand.joints.f3", "missing field"},
  {"scene_unknown_field", 14, 5, "objects[2].postion", "unknown field \"postion\" (did you mean \"position\"?)"},
  {"robot_unknown_field", 5, 1, "max_velocty", "(did you mean \"max_velocity\"?), expected one of name, arms"},
  {"scene_unknown_top_level", 17, 1, "targts", "(did you mean \"targets\"?), expected one of objects or targets"},
  {"robot_units_typo", 4, 21, "units.angel", "(did you mean \"angle\"?), expected one of length or angle"},
  {"scene_duplicate_key", 15, 5, "objects[2].position", "found the field a second time (first at line 14)"},
  {"scene_null_value", 10, 5, "objects[1].position", "found nothing, expected 3 numbers"},
  // --- types ---
  {"scene_wrong_type_map", 6, 15, "objects[0].position", "found a map, expected 3 numbers [x, y, z]"},
  {"scene_wrong_type_scalar", 17, 10, "targets", "found \"grasp\", expected a sequence of targets"},
  {"robot_wrong_type", 7, 7, "base", "found a sequence of 3 items, expected a map with a pose"},
  {"scene_string_for_number", 12, 37, "objects[1].shape.radius", "found \"abc\", expected a length in mm"},
  {"scene_quoted_number", 12, 37, "objects[1].shape.radius", "found the string \"46\", expected a length"},
  {"robot_quoted_number", 6, 19, "max_acceleration", "found the string \"10\", expected an angular acceleration in deg/s^2"},
  {"scene_bad_bool", 8, 14, "objects[0].support", "found \"maybe\", expected true or false"},
  {"scene_wrong_length", 7, 30, "objects[0].shape.size", "found a sequence of 2 items, expected 3 numbers"},
  {"robot_too_few_joints", 9, 3, "joints", "found a sequence of 4 items, expected a sequence of 5 to 16 arm joints"},
  {"scene_bad_units", 3, 17, "units.length", "found \"inch\", expected a length unit: m or mm"},
  // --- numbers ---
  {"scene_nan", 10, 22, "objects[1].position[1]", "found .nan (not a number), expected a finite length"},
  {"robot_nan", 21, 9, "hand.barrett.D3", "found .nan (not a number)"},
  {"scene_infinity", 16, 35, "objects[2].shape.radius", "found .inf (infinite), expected a finite length"},
  {"scene_huge_number", 14, 28, "objects[2].position[2]", "found 1e300, expected a length in mm within [-100000, 100000]"},
  {"robot_huge_length", 11, 27, "joints[2].d", "found 1e300, expected a length in mm within [-100000, 100000]"},
  {"scene_overflow", 14, 28, "objects[2].position[2]", "found 1e999 (beyond the range of a double)"},
  {"scene_negative_size", 7, 36, "objects[0].shape.size[1]", "found -2000, expected a length in mm within (0, 100000]"},
  {"scene_zero_radius", 16, 35, "objects[2].shape.radius", "found 0, expected a length in mm within (0, 100000]"},
  {"robot_negative_radius", 33, 55, "shapes.capsules[1].radius", "found -50, expected a length in mm within (0, 100000]"},
  {"robot_zero_velocity", 5, 15, "max_velocity", "found 0, expected an angular velocity in deg/s within (0, 1800]"},
  {"robot_sphere_inflation", 37, 21, "shapes.sphere_inflation", "found 0.9, expected a number within (1, 10]"},
  {"robot_bad_finger_sign", 25, 13, "hand.barrett.r[1]", "found 2, expected -1, 0 or 1"},
  // --- geometry ---
  {"scene_non_unit_quaternion", 11, 17, "objects[1].quaternion", "found a quaternion of norm 1.00499, expected a unit quaternion [w, x, y, z] (|norm - 1| <= 1e-06)"},
  {"scene_both_orientations", 12, 16, "objects[1].euler_zyx", "found both quaternion and euler_zyx"},
  {"scene_target_no_orientation", 18, 5, "targets[0]", "missing orientation, expected a quaternion [w, x, y, z] or euler_zyx"},
  {"scene_matrix_not_rotation", 19, 13, "targets[0].matrix", "not a rotation (max |R^T R - I| = 3, det = 2)"},
  {"robot_base_not_rotation", 7, 16, "base.matrix", "not a rotation"},
  {"scene_unknown_shape", 16, 19, "objects[2].shape.type", "found \"sphre\" (did you mean \"sphere\"?), expected a shape type: box, cylinder or sphere"},
  {"scene_field_of_other_shape", 16, 47, "objects[2].shape.height", "found the field height in a sphere, expected only type and radius"},
  {"scene_radius_and_diameter", 12, 51, "objects[1].shape.diameter", "found both radius and diameter"},
  // --- names ---
  {"scene_duplicate_names", 13, 11, "objects[2].name", "found \"bottle\" again (first at line 9), expected a unique object name"},
  {"scene_empty_name", 13, 11, "objects[2].name", "found an empty string, expected a non-empty object name"},
  {"robot_duplicate_capsule", 33, 14, "shapes.capsules[1].name", "found \"upper_arm\" again (first at line 32)"},
  {"robot_unknown_key_point", 33, 40, "shapes.capsules[1].to", "found \"wirst\" (did you mean \"wrist\"?), expected a key point: shoulder, elbow"},
  {"robot_arm_not_chosen", 38, 3, "arms", "found arms right and left and no arm chosen"},
  // --- joints ---
  {"robot_inverted_limits", 11, 37, "joints[2].min", "found min 140 deg > max -90 deg, expected min <= max"},
  {"robot_home_outside_limits", 9, 57, "joints[0].home", "found -160 deg, expected a home angle within the joint limits [-150, 90] deg"},
  {"robot_missing_velocity", 8, 5, "joints[0].max_velocity", "missing field, expected an angular velocity in deg/s"},
  {"robot_capsule_end_before_start", 32, 69, "shapes.capsules[0].end", "found end 0.2 before start, expected start <= end"},
  // --- scenario files (template tests/io/data/scenario_minimal.yaml) ---
  {"scenario_unknown_top_level", 19, 1, "tasks", "unknown field \"tasks\" (did you mean \"task\"?), expected one of robot, start_posture"},
  {"scenario_robot_not_found", 3, 15, "robot.file", "found no robot file \"../../../robots/arus.yaml\" (looked for \""},
  {"scenario_start_out_of_limits", 4, 62, "start_posture[7]", "found -5 deg, expected an angle within the limits of hand joint spread [0 deg, 180 deg]"},
  {"scenario_start_in_collision", 4, 16, "start_posture", "found a start posture where a collision sphere overlaps an obstacle (f2_spread_link#0 / bottle by "},
  {"scenario_grasp_unknown_object", 18, 3, "grasps.botle", "unknown field \"botle\" (did you mean \"bottle\"?), expected one of bottle"},
  {"scenario_setting_not_integer", 17, 19, "settings.n_max", "found 12.5, expected an integer within [1, 10000]"},
  {"scenario_unknown_movement_type", 21, 11, "task[0].type", "found \"pikc\" (did you mean \"pick\"?), expected a movement type: move, pick or place"},
  {"scenario_unknown_field", 23, 5, "task[0].aproach", "unknown field \"aproach\" (did you mean \"approach\"?)"},
  {"scenario_field_of_other_type", 31, 14, "task[2].retreat", "found the field retreat in a move, expected only name, type, target, posture, hand, avoid_obstacles, obstacle_clearance and keep_upright"},
  {"scenario_upright_nothing_held", 31, 19, "task[2].keep_upright", "found keep_upright in a move while the hand holds nothing, expected it only where the hand carries an object"},
  {"scenario_upright_tilt_too_large", 25, 47, "task[0].keep_upright.max_tilt", "found 95, expected an angle in deg within (0, 90]"},
  {"scenario_upright_zero_axis", 25, 26, "task[0].keep_upright.axis", "found an axis of length 0, expected a non-zero axis [x, y, z]"},
  {"scenario_duplicate_movement_names", 28, 11, "task[2].name", "found \"place\" again (first at line 25), expected a unique movement name"},
  {"scenario_unknown_object", 22, 13, "task[0].object", "found \"bottel\" (did you mean \"bottle\"?), expected an object of the scene: bottle"},
  {"scenario_pick_support", 22, 13, "task[0].object", "found \"table\", a support (support: true), expected an object that can be picked"},
  {"scenario_missing_target", 25, 5, "task[1].target", "missing field, expected the name of the target where the held object's grasp frame goes"},
  {"scenario_unknown_target", 27, 13, "task[1].target", "found \"T3\", expected a target of the scene: T1"},
  {"scenario_place_nothing_held", 21, 11, "task[0].type", "found a place while the hand holds nothing, expected a pick before it"},
  {"scenario_pick_while_holding", 26, 11, "task[1].type", "found a pick while the hand holds \"bottle\" (picked in movement \"pick\" at line 20), expected a place of it before the next pick"},
  {"scenario_posture_wrong_size", 30, 14, "task[2].posture", "found a sequence of 7 items, expected 11 numbers (7 arm joints, then spread, f1, f2, f3)"},
  {"scenario_posture_out_of_limits", 30, 30, "task[2].posture[2]", "found 150 deg, expected an angle within the limits of joint 3 [-90 deg, 140 deg]"},
  {"scenario_zero_direction", 23, 27, "task[0].approach.direction", "found a direction of length 0, expected a non-zero direction [x, y, z]"},
  {"scenario_negative_distance", 24, 47, "task[0].retreat.distance", "found -100, expected a length in mm within (0, 100000]"},
  // --- issue 5: the hostile-input cases of the scenario reader (and a binary robot file) ---
  {"scenario_syntax_error", 12, 10, "", "found a YAML syntax error (end of sequence flow not found)"},
  {"scenario_deep_nesting", 17, 1220, "", "found maps and sequences nested 500 deep, expected a YAML document nested less deeply"},
  {"scenario_empty", 1, 1, "", "found an empty document, expected a scenario"},
  {"scenario_only_comments", 1, 1, "", "found an empty document, expected a scenario"},
  {"scenario_not_a_map", 2, 1, "", "found a sequence of 2 items, expected a scenario: a map"},
  {"scenario_multiple_documents", 31, 1, "", "found a second YAML document, expected one document per file"},
  {"scenario_binary", 1, 1, "", "found the byte 0x89, which is not UTF-8 (at byte 0), expected YAML text in UTF-8 (is this a binary file?)"},
  {"robot_binary", 1, 1, "", "found the control character 0x1f (at byte 0), expected YAML text in UTF-8 (is this a binary file?)"},
  {"scenario_nul_byte", 10, 14, "", "found a NUL byte (at byte 283)"},
  {"scenario_control_character", 25, 14, "", "found the control character 0x07 (at byte 706)"},
  {"scenario_invalid_utf8", 10, 21, "", "found the byte 0xe9, which is not UTF-8 (at byte 306)"},
  {"scenario_missing_robot", 2, 1, "robot", "missing field, expected the robot: {file: PATH, arm: NAME} or an inline robot map"},
  {"scenario_missing_task", 2, 1, "task", "missing field, expected a sequence of movements"},
  {"scenario_empty_task", 19, 7, "task", "found a sequence of 0 items, expected a sequence of at least one movement"},
  {"scenario_missing_pick_object", 20, 5, "task[0].object", "missing field, expected the name of the object to pick"},
  {"scenario_wrong_type_task", 19, 7, "task", "found \"pick\", expected a sequence of movements"},
  {"scenario_wrong_type_start", 4, 16, "start_posture", "found a map, expected home or 11 angles (7 arm joints, then spread, f1, f2, f3)"},
  {"scenario_wrong_type_avoid", 27, 22, "task[1].avoid_obstacles", "found \"sometimes\", expected true or false"},
  {"scenario_nan", 4, 33, "start_posture[2]", "found .nan (not a number), expected a finite angle in deg within [-720, 720]"},
  {"scenario_infinity", 24, 47, "task[0].retreat.distance", "found .inf (infinite), expected a finite length in mm within (0, 100000]"},
  {"scenario_negative_infinity", 17, 32, "settings.obstacle_clearance", "found -.inf (infinite), expected a finite length in mm within [0, 1000]"},
  {"scenario_huge_number", 23, 48, "task[0].approach.distance", "found 1e300, expected a length in mm within (0, 100000]"},
  {"scenario_huge_integer", 17, 19, "settings.n_max", "found 99999999999999999999999, expected an integer within [1, 10000]"},
  {"scenario_non_unit_quaternion", 18, 45, "grasps.bottle.quaternion", "found a quaternion of norm 1.00499, expected a unit quaternion [w, x, y, z]"},
  {"scenario_zero_quaternion", 16, 17, "targets[0].quaternion", "found a quaternion of norm 0, expected a unit quaternion [w, x, y, z]"},
  {"scenario_negative_size", 12, 51, "objects[1].shape.height", "found -198, expected a length in mm within (0, 100000]"},
  {"scenario_grasp_too_wide", 18, 65, "grasps.bottle.width", "found 400, expected a length in mm within (0, 300]"},
  {"scenario_inline_robot_inverted_limits", 12, 39, "robot.joints[2].min", "found min 140 deg > max -90 deg, expected min <= max"},
  {"scenario_object_in_torso", 13, 5, "objects[2]", "found the object \"crate\" overlapping the robot's body box \"torso\" (centre [0 mm, 0 mm, 1203 mm], size [156.5 mm, 506 mm, 750.1 mm]), expected every object outside the robot's body at the start"},
  {"scenario_cylinder_in_torso", 13, 5, "objects[2]", "found the object \"pipe\" overlapping the robot's body box \"torso\""},
  {"scenario_duplicate_object_names", 13, 11, "objects[2].name", "found \"bottle\" again (first at line 10), expected a unique object name"},
  {"scenario_duplicate_target_names", 17, 11, "targets[1].name", "found \"T1\" again (first at line 14), expected a unique target name"},
  {"scenario_duplicate_grasp", 19, 3, "grasps.bottle", "found the field a second time (first at line 18), expected each field once"},
  {"scenario_scene_not_found", 5, 15, "scene.file", "found no scene file \"no_such_scene.yaml\""},
  {"scenario_place_other_object", 27, 13, "task[1].object", "found \"table\", expected \"bottle\" (picked in movement \"pick\" at line 20), the object the hand holds"},
  {"scenario_alias_bomb", 5, 11, "objects[0]", "found a sequence of 9 items, expected an object"},
  // --- MotionBenchMaker scene and request files (templates tests/io/data/mbm_*_minimal.yaml) ---
  {"mbm_request_duplicate_goal_joint", 11, 21, "goal_constraints[0].joint_constraints[1].joint_name", "found \"j1\" again (first at line 8), expected a unique joint name"},
  {"mbm_request_duplicate_joint", 17, 20, "start_state.joint_state.name[2]", "found \"j1\" again (first at line 17, column 12), expected a unique joint name"},
  {"mbm_request_empty_goal", 6, 19, "goal_constraints", "found a sequence of 0 items, expected a sequence of at least one goal constraint"},
  {"mbm_request_length_mismatch", 16, 15, "start_state.joint_state.position", "found a sequence of 3 items, expected a sequence of 4 positions, one per name (name has 4)"},
  {"mbm_request_missing_goal", 3, 1, "goal_constraints", "missing field, expected a sequence of goal constraints"},
  {"mbm_request_missing_goal_position", 8, 9, "goal_constraints[0].joint_constraints[0].position", "missing field, expected the joint's goal position in rad (or m)"},
  {"mbm_request_names_not_list", 17, 11, "start_state.joint_state.name", "found \"j1\", expected a sequence of joint names"},
  {"mbm_request_nan_goal", 13, 19, "goal_constraints[0].joint_constraints[2].position", "found .nan (not a number), expected a finite number within [-12.5664, 12.5664]"},
  {"mbm_request_negative_time", 5, 24, "allowed_planning_time", "found -1, expected a number within (0, 1e+06]"},
  {"mbm_request_pose_goal", 8, 7, "goal_constraints[0].position_constraints", "found a sequence of 1 item, expected none (only joint constraints are read)"},
  {"mbm_request_string_position", 16, 27, "start_state.joint_state.position[2]", "found \"abc\", expected a number within [-12.5664, 12.5664]"},
  {"mbm_request_unknown_goal_joint", 12, 21, "goal_constraints[0].joint_constraints[2].joint_name", "found \"j4\", expected a joint of start_state.joint_state: j1, j2, j3 or finger"},
  {"mbm_scene_acm_asymmetric", 10, 14, "allowed_collision_matrix.entry_values[2][1]", "found true for (panda_link1, panda_link0) but false for (panda_link0, panda_link1) at line 9, expected a"},
  {"mbm_scene_acm_not_bool", 9, 15, "allowed_collision_matrix.entry_values[1][1]", "found \"no\", expected true or false"},
  {"mbm_scene_acm_rows", 8, 5, "allowed_collision_matrix.entry_values", "found a sequence of 2 items, expected a sequence of 3 rows, one per entry name"},
  {"mbm_scene_cylinder_dimensions", 19, 23, "world.collision_objects[0].primitives[0].dimensions", "found a sequence of 1 item, expected 2 numbers [height, radius] for a cylinder, each a length in m within (0,"},
  {"mbm_scene_duplicate_id", 20, 11, "world.collision_objects[1].id", "found \"can\" again (first at line 13), expected a unique object id"},
  {"mbm_scene_mesh", 22, 9, "world.collision_objects[1].meshes", "found a sequence of 1 item, expected none (meshes are not read: primitives only)"},
  {"mbm_scene_missing_orientation", 30, 11, "world.collision_objects[1].primitive_poses[0].orientation", "missing field, expected a quaternion [x, y, z, w]"},
  {"mbm_scene_missing_world", 3, 1, "world", "missing field, expected a map with collision_objects"},
  {"mbm_scene_name_clash", 20, 11, "world.collision_objects[1].id", "found \"shelf\", whose primitive 1 is named \"shelf#1\" like the object at line 13, expected ids that give unique"},
  {"mbm_scene_nan_position", 15, 27, "world.collision_objects[0].primitive_poses[0].position[1]", "found .nan (not a number), expected a finite length in m within [-100, 100]"},
  {"mbm_scene_nan_quaternion", 31, 28, "world.collision_objects[1].primitive_poses[0].orientation[1]", "found .nan (not a number), expected a finite number"},
  {"mbm_scene_negative_dimension", 26, 29, "world.collision_objects[1].primitives[0].dimensions[1]", "found -0.7, expected a length in m within (0, 100]"},
  {"mbm_scene_no_primitives", 17, 19, "world.collision_objects[0].primitives", "found a sequence of 0 items, expected a sequence of at least one primitive"},
  {"mbm_scene_poses_count", 30, 9, "world.collision_objects[1].primitive_poses", "found a sequence of 1 item, expected a sequence of 2 poses, one per primitive (primitives has 2)"},
  {"mbm_scene_quoted_dimension", 19, 30, "world.collision_objects[0].primitives[0].dimensions[1]", "found the string \"0.03\", expected a length in m within (0, 100] (write numbers without quotes)"},
  {"mbm_scene_sphre_type", 27, 17, "world.collision_objects[1].primitives[1].type", "found \"sphre\" (did you mean \"sphere\"?), expected a primitive type: box, cylinder or sphere"},
  {"mbm_scene_unknown_field", 14, 7, "world.collision_objects[0].primitve_poses", "unknown field \"primitve_poses\" (did you mean \"primitive_poses\"?), expected one of header, id, pose, type,"},
  {"mbm_scene_unknown_top_level", 11, 1, "wrld", "unknown field \"wrld\" (did you mean \"world\"?), expected one of name, robot_state, robot_model_name,"},
  {"mbm_scene_unknown_type", 27, 17, "world.collision_objects[1].primitives[1].type", "found \"cone\", expected a primitive type: box, cylinder or sphere"},
  {"mbm_scene_wrong_type_objects", 12, 22, "world.collision_objects", "found \"can\", expected a sequence of collision objects"},
  {"mbm_scene_zero_quaternion", 31, 24, "world.collision_objects[1].primitive_poses[0].orientation", "found a quaternion of norm 0, expected a non-zero quaternion [x, y, z, w] (it is normalised)"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(kCases),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(BadInputCorpus, EveryFileRaisesInputErrorThroughItsReader) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kBadDir)) {
    if (!entry.is_regular_file()) continue;
    const std::string path = entry.path().string();
    ++files;
    try {
      read_by_prefix(path);
      ADD_FAILURE() << path << ": read without error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_GE(e.line(), 1) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": not an InputError: " << e.what();
    }
  }
  // Every case above has its file, and the corpus has not lost any.
  EXPECT_GE(files, static_cast<int>(std::size(kCases)));
}

TEST(BadInputCorpus, EveryCaseHasItsFile) {
  for (const BadCase& c : kCases)
    EXPECT_TRUE(std::filesystem::is_regular_file(kBadDir + c.name + ".yaml")) << c.name;
}

// The corpus files are these with one defect each: they must be valid, or the cases would
// not test what they say.
TEST(BadInputCorpus, TemplatesAreValid) {
  const RobotModel robot = read_robot_file(kDataDir + "robot_minimal.yaml");
  EXPECT_EQ(robot.arm_dof(), 5);
  const Scene scene = read_scene_file(kDataDir + "scene_minimal.yaml");
  EXPECT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.targets.size(), 1u);
  const Problem scenario = read_scenario_file(kDataDir + "scenario_minimal.yaml");
  EXPECT_EQ(scenario.task.size(), 3u);
  EXPECT_EQ(read_mbm_scene(kDataDir + "mbm_scene_minimal.yaml").scene.objects.size(), 3u);
  EXPECT_EQ(read_mbm_request(kDataDir + "mbm_request_minimal.yaml").goal.size(), 3u);
}

TEST(BadInput, MissingFileHasNoLine) {
  const std::string path = kBadDir + "no_such_file.yaml";
  try {
    read_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.field(), "");
    EXPECT_EQ(std::string(e.what()),
              path + ": found no file at this path, expected a readable scene file");
  }
}

TEST(BadInput, DirectoryIsNotAFile) {
  try {
    read_robot_file(kBadDir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("found a directory, expected a readable robot file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hump
