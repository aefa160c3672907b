// Robot files: robots/aros.yaml against the built-in model, units, defaults, arm selection.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../support/doc_example.hpp"
#include "hump/io/input_error.hpp"
#include "hump/io/robot_file.hpp"
#include "hump/robot/aros.hpp"

namespace hump {
namespace {

constexpr double kTol = 1e-12;
constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kArosFile = std::string(HUMP_SOURCE_DIR) + "/robots/aros.yaml";

void expect_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), kTol) << what << "\nfile:\n"
                                                 << a << "\nbuilt-in:\n"
                                                 << b;
}

// Every field of the model, to 1e-12.
void expect_same_model(const RobotModel& f, const RobotModel& m) {
  EXPECT_EQ(f.name, m.name);
  expect_near(f.X_WB.matrix(), m.X_WB.matrix(), "X_WB");
  ASSERT_EQ(f.arm.size(), m.arm.size());
  for (std::size_t i = 0; i < m.arm.size(); ++i) {
    EXPECT_NEAR(f.arm[i].alpha, m.arm[i].alpha, kTol) << "row " << i;
    EXPECT_NEAR(f.arm[i].a, m.arm[i].a, kTol) << "row " << i;
    EXPECT_NEAR(f.arm[i].d, m.arm[i].d, kTol) << "row " << i;
    EXPECT_NEAR(f.arm[i].theta_offset, m.arm[i].theta_offset, kTol) << "row " << i;
  }
  const BarrettHand& fh = f.hand;
  const BarrettHand& mh = m.hand;
  EXPECT_NEAR(fh.Aw, mh.Aw, kTol);
  EXPECT_NEAR(fh.A1, mh.A1, kTol);
  EXPECT_NEAR(fh.A2, mh.A2, kTol);
  EXPECT_NEAR(fh.A3, mh.A3, kTol);
  EXPECT_NEAR(fh.D3, mh.D3, kTol);
  EXPECT_NEAR(fh.phi2, mh.phi2, kTol);
  EXPECT_NEAR(fh.phi3, mh.phi3, kTol);
  EXPECT_NEAR(fh.max_aperture, mh.max_aperture, kTol);
  EXPECT_NEAR(fh.distal_coupling, mh.distal_coupling, kTol);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(fh.r[k], mh.r[k]) << "finger " << k;
    EXPECT_EQ(fh.j[k], mh.j[k]) << "finger " << k;
  }
  expect_near(f.q_min, m.q_min, "q_min");
  expect_near(f.q_max, m.q_max, "q_max");
  expect_near(f.home, m.home, "home");
  expect_near(f.omega_max, m.omega_max, "omega_max");
  expect_near(f.alpha_max, m.alpha_max, "alpha_max");
  EXPECT_EQ(f.joint_names, m.joint_names);

  ASSERT_EQ(f.shapes.capsules.size(), m.shapes.capsules.size());
  for (std::size_t i = 0; i < m.shapes.capsules.size(); ++i) {
    const CapsuleLink& a = f.shapes.capsules[i];
    const CapsuleLink& b = m.shapes.capsules[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.point_a, b.point_a) << b.name;
    EXPECT_EQ(a.point_b, b.point_b) << b.name;
    EXPECT_NEAR(a.start, b.start, kTol) << b.name;
    EXPECT_NEAR(a.end, b.end, kTol) << b.name;
    EXPECT_NEAR(a.radius, b.radius, kTol) << b.name;
  }
  expect_near(f.shapes.palm.center_P, m.shapes.palm.center_P, "palm center");
  expect_near(f.shapes.palm.half_extents, m.shapes.palm.half_extents, "palm half extents");
  ASSERT_EQ(f.shapes.body.size(), m.shapes.body.size());
  for (std::size_t i = 0; i < m.shapes.body.size(); ++i) {
    EXPECT_EQ(f.shapes.body[i].name, m.shapes.body[i].name);
    expect_near(f.shapes.body[i].X_WB.matrix(), m.shapes.body[i].X_WB.matrix(), "body pose");
    expect_near(f.shapes.body[i].half_extents, m.shapes.body[i].half_extents, "body size");
  }
  EXPECT_NEAR(f.sphere_inflation, m.sphere_inflation, kTol);
  EXPECT_NEAR(f.palm_sphere_radius, m.palm_sphere_radius, kTol);
}

TEST(RobotFile, ArosRightArmEqualsBuiltInModel) {
  expect_same_model(read_robot_file(kArosFile, "right"), make_aros(ArmSide::kRight));
}

TEST(RobotFile, ArosLeftArmEqualsBuiltInModel) {
  expect_same_model(read_robot_file(kArosFile, "left"), make_aros(ArmSide::kLeft));
}

TEST(RobotFile, ArmsDifferWhereArosDiffers) {
  const RobotModel right = read_robot_file(kArosFile, "right");
  const RobotModel left = read_robot_file(kArosFile, "left");
  EXPECT_EQ(right.dof(), 11);
  EXPECT_NEAR(right.X_WB.translation().y(), 0.050, kTol);
  EXPECT_NEAR(left.X_WB.translation().y(), -0.050, kTol);
  EXPECT_NEAR(left.q_max[6], 330 * kDeg, kTol);
  EXPECT_NEAR(right.q_max[6], 165 * kDeg, kTol);
}

std::string error_of(const std::string& text, const std::string& arm = "") {
  try {
    read_robot_string(text, "test.yaml", arm);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotFile, UnknownArmSuggestsTheClosest) {
  try {
    read_robot_file(kArosFile, "rigth");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arms");
    EXPECT_GT(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("found no arm \"rigth\" (did you mean \"right\"?), "
                                         "expected one of right or left"),
              std::string::npos)
        << e.what();
  }
}

// A small robot in SI units (no `units:`), built up by the tests below.
const std::string kArm = R"(name: si_arm
base: {position: [0.1, 0.2, 1.0], euler_zyx: [1.5707963267948966, 0, 0]}
max_velocity: 1.0
max_acceleration: 2.0
joints:
  - {alpha: 1.5707963267948966, a: 0, d: 0.3, min: -1, max: 1, home: 0}
  - {alpha: 0, a: 0.25, d: 0, theta_offset: 0.5, min: -1, max: 1, home: 0.5, max_velocity: 3}
  - {alpha: 0, a: 0, d: 0.3, min: -1, max: 1, home: 0}
  - {alpha: 0, a: 0, d: 0, min: -1, max: 1, home: 0}
  - {alpha: 0, a: 0, d: 0.2, min: -1, max: 1, home: -1, max_acceleration: 4}
hand:
  barrett: {Aw: 0.025, A1: 0.05, A2: 0.07, A3: 0.05, D3: 0.0095, phi2: 0.04, phi3: 0.87,
            max_aperture: 0.3}
  joints:
    spread: {min: 0, max: 3, home: 0}
    f1: {min: 0, max: 2, home: 1}
    f2: {min: 0, max: 2, home: 1}
    f3: {min: 0, max: 2, home: 1}
shapes:
  capsules:
    - {name: upper, from: shoulder, to: elbow, start: 0.1, radius: 0.05}
  palm_box: {center: [0, 0, -0.03], size: [0.08, 0.08, 0.06]}
)";

TEST(RobotFile, SiUnitsByDefaultAndPerJointOverrides) {
  const RobotModel m = read_robot_string(kArm, "test.yaml");
  EXPECT_EQ(m.name, "si_arm");
  EXPECT_EQ(m.arm_dof(), 5);
  EXPECT_EQ(m.dof(), 9);
  EXPECT_DOUBLE_EQ(m.arm[0].d, 0.3);
  EXPECT_DOUBLE_EQ(m.arm[1].a, 0.25);
  EXPECT_DOUBLE_EQ(m.arm[1].theta_offset, 0.5);
  EXPECT_DOUBLE_EQ(m.arm[0].theta_offset, 0.0);  // default
  // ω_max and α_max: the top-level value unless a joint gives its own.
  EXPECT_DOUBLE_EQ(m.omega_max[0], 1.0);
  EXPECT_DOUBLE_EQ(m.omega_max[1], 3.0);
  EXPECT_DOUBLE_EQ(m.alpha_max[4], 4.0);
  EXPECT_DOUBLE_EQ(m.alpha_max[8], 2.0);
  // The hand joints follow the arm joints: spread, f1, f2, f3.
  EXPECT_DOUBLE_EQ(m.q_max[m.spread_index()], 3.0);
  EXPECT_DOUBLE_EQ(m.home[m.finger_index(2)], 1.0);
  // Defaults of the Barrett block and the shapes.
  EXPECT_DOUBLE_EQ(m.hand.distal_coupling, 1.0 / 3.0);
  EXPECT_EQ(m.hand.r, (std::array<double, 3>{-1, 1, 0}));
  EXPECT_DOUBLE_EQ(m.shapes.capsules[0].start, 0.1);
  EXPECT_DOUBLE_EQ(m.shapes.capsules[0].end, 1.0);
  EXPECT_TRUE(m.shapes.body.empty());
  EXPECT_DOUBLE_EQ(m.sphere_inflation, 1.25);
  EXPECT_DOUBLE_EQ(m.palm_sphere_radius, 0.03);
  // Base: euler_zyx [π/2, 0, 0] = Rz(π/2) turns x into y.
  EXPECT_TRUE(m.X_WB.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(m.X_WB.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 1.0), 1e-12));
}

TEST(RobotFile, ArmEntryReplacesTopLevelField) {
  const std::string text = kArm + R"(arms:
  fast: {max_velocity: 5}
  slow: {}
)";
  const RobotModel fast = read_robot_string(text, "test.yaml", "fast");
  const RobotModel slow = read_robot_string(text, "test.yaml", "slow");
  EXPECT_EQ(fast.name, "si_arm_fast");
  EXPECT_DOUBLE_EQ(fast.omega_max[0], 5.0);
  EXPECT_DOUBLE_EQ(fast.omega_max[1], 3.0);  // the joint's own value still wins
  EXPECT_DOUBLE_EQ(slow.omega_max[0], 1.0);
}

TEST(RobotFile, ArmEntryRejectsFieldsThatAreNotPerArm) {
  const std::string text = kArm + "arms:\n  a: {name: other}\n";
  EXPECT_NE(error_of(text, "a").find("arms.a.name: unknown field \"name\""), std::string::npos)
      << error_of(text, "a");
}

TEST(RobotFile, ArmNamesAreUnique) {
  const std::string text = kArm + "arms:\n  a: {}\n  a: {max_velocity: 2}\n";
  EXPECT_NE(error_of(text, "a").find("arms.a: found the field a second time"), std::string::npos)
      << error_of(text, "a");
}

// Joint names: the file's `name` of a joint, else joint_<i> (arm) and the hand joint's key.
TEST(RobotFile, JointNamesFromTheFileOrDefaults) {
  const RobotModel plain = read_robot_string(kArm, "test.yaml");
  EXPECT_EQ(plain.joint_names, (std::vector<std::string>{"joint_1", "joint_2", "joint_3",
                                                         "joint_4", "joint_5", "spread", "f1",
                                                         "f2", "f3"}));
  std::string named = kArm;
  const std::string row = "  - {alpha: 0, a: 0, d: 0.3, min: -1, max: 1, home: 0}";
  named.replace(named.find(row), row.size(),
                "  - {name: elbow_pitch, alpha: 0, a: 0, d: 0.3, min: -1, max: 1, home: 0}");
  const std::string f2 = "f2: {min: 0, max: 2, home: 1}";
  named.replace(named.find(f2), f2.size(), "f2: {name: bh/f2, min: 0, max: 2, home: 1}");
  const RobotModel m = read_robot_string(named, "test.yaml");
  ASSERT_EQ(m.joint_names.size(), static_cast<std::size_t>(m.dof()));
  EXPECT_EQ(m.joint_names[2], "elbow_pitch");
  EXPECT_EQ(m.joint_names[1], "joint_2");
  EXPECT_EQ(m.joint_names[7], "bh/f2");
  EXPECT_EQ(m.joint_name(7), "bh/f2");
  // A model built in code without names gets the same defaults.
  RobotModel bare = plain;
  bare.joint_names.clear();
  for (int i = 0; i < bare.dof(); ++i) EXPECT_EQ(bare.joint_name(i), plain.joint_names[i]);

  // Names are unique (a default included) and fit a CSV header.
  std::string twice = named;
  twice.replace(twice.find("name: bh/f2"), 11, "name: elbow_pitch");
  EXPECT_NE(error_of(twice).find("found \"elbow_pitch\" again"), std::string::npos)
      << error_of(twice);
  std::string taken = named;
  taken.replace(taken.find("name: elbow_pitch"), 17, "name: joint_4");
  EXPECT_NE(error_of(taken).find("its default name \"joint_4\" is taken"), std::string::npos)
      << error_of(taken);
  std::string comma = named;
  comma.replace(comma.find("name: bh/f2"), 11, "name: \"a,b\"");
  EXPECT_NE(error_of(comma).find("expected a joint name of letters, digits and _ - . /"),
            std::string::npos)
      << error_of(comma);
}

TEST(RobotFile, DeviceIsNotARobotFile) {
  try {
    read_robot_file("/dev/zero");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found something other than a regular file"),
              std::string::npos)
        << e.what();
  }
}

TEST(RobotFile, ArmNameForAOneArmFileIsAnError) {
  EXPECT_NE(error_of(kArm, "right").find("found no arms section"), std::string::npos)
      << error_of(kArm, "right");
}

TEST(RobotFile, JointLimitsMayBeEqualAndHomeOnALimit) {
  std::string text = kArm;
  text.replace(text.find("min: -1, max: 1, home: 0}"), 25, "min: 1, max: 1, home: 1}");
  const RobotModel m = read_robot_string(text, "test.yaml");
  EXPECT_DOUBLE_EQ(m.q_min[0], m.q_max[0]);
  EXPECT_DOUBLE_EQ(m.home[4], m.q_min[4]);  // home -1 on its lower limit
}

TEST(RobotFile, SpeedLimitRangeIsDocumentedValue) {
  // 1800 deg/s is the largest accepted ω_max, a hair more is not.
  std::string text = kArm;
  text.replace(text.find("max_velocity: 1.0"), 17, "max_velocity: 31.4159265358979");
  EXPECT_EQ(error_of(text), "no error");
  text.replace(text.find("max_velocity: 31.4159265358979"), 30, "max_velocity: 31.42");
  EXPECT_NE(error_of(text).find("max_velocity: found 31.42, expected an angular velocity in "
                                "rad/s within (0, 31.4159]"),
            std::string::npos)
      << error_of(text);
}

TEST(RobotFile, CapsuleBetweenOnePointIsRejected) {
  std::string text = kArm;
  text.replace(text.find("to: elbow"), 9, "to: shoulder");
  EXPECT_NE(error_of(text).find("shapes.capsules[0].to: found the same key point as from"),
            std::string::npos)
      << error_of(text);
}

TEST(RobotFile, DocExampleIsValid) {
  const std::string example = test::doc_example("robot-file.md");
  ASSERT_FALSE(example.empty());
  const RobotModel m = read_robot_string(example, "robot-file.md");
  EXPECT_EQ(m.arm_dof(), 5);
  EXPECT_NEAR(m.omega_max[3], 30 * kDeg, 1e-12);
  EXPECT_NEAR(m.hand.phi2, 0.04, 1e-12);  // rad in the barrett map
  EXPECT_NEAR(m.home[0], -137.5 * kDeg, 1e-12);
}

}  // namespace
}  // namespace hump
