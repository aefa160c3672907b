// Hand postures of a power grasp: the published closure values, pre-shape and release wider
// than the grasp, the width cap and range errors, the fingertips where the closure equation
// puts them, and object widths from shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hump/plan/hand_posture.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/hand.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PlannerSettings width_as_given() {
  PlannerSettings s;
  s.grip_width_ratio = 1.0;
  return s;
}

TEST(PowerGrasp, PublishedClosureWhenTheWidthIsTakenAsGiven) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  // aros.md: d_obj = 90 mm gives θ ≈ 58.3°, 108 mm gives θ ≈ 53.4°.
  const PowerGrasp g90 = plan_power_grasp(robot, 0.090, width_as_given());
  EXPECT_NEAR(g90.flexion / kDeg, 58.3, 0.05);
  EXPECT_DOUBLE_EQ(g90.grip_width, 0.090);
  EXPECT_NEAR(plan_power_grasp(robot, 0.108, width_as_given()).flexion / kDeg, 53.4, 0.05);
  EXPECT_NEAR(g90.palm_distance, barrett_palm_distance(robot.hand, g90.flexion), 1e-15);
}

TEST(PowerGrasp, DefaultOpensTheGripByTheOriginalRatio) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;  // grip_width_ratio 1.2
  const PowerGrasp g = plan_power_grasp(robot, 0.090, settings);
  EXPECT_NEAR(g.grip_width, 0.108, 1e-15);
  EXPECT_NEAR(g.flexion / kDeg, 53.4, 0.05);  // = the closure for 108 mm
  EXPECT_NEAR(barrett_grip_width(robot.hand, g.flexion), 0.108, 1e-10);
}

TEST(PowerGrasp, SpreadZeroAndAllFingersAlike) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PowerGrasp g = plan_power_grasp(robot, 0.07, PlannerSettings{});
  for (const Eigen::VectorXd* h : {&g.grasp, &g.preshape, &g.release, &g.held()}) {
    ASSERT_EQ(h->size(), RobotModel::kHandJoints);
    EXPECT_EQ((*h)[0], 0.0);
    EXPECT_EQ((*h)[1], (*h)[2]);
    EXPECT_EQ((*h)[1], (*h)[3]);
  }
  EXPECT_EQ(g.grasp[1], g.flexion);
}

TEST(PowerGrasp, PreshapeAndReleaseAreWiderThanTheGrasp) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  for (double width : {0.04, 0.07, 0.0912, 0.12, 0.16}) {
    const PowerGrasp g = plan_power_grasp(robot, width, settings);
    EXPECT_NEAR(g.preshape[1], g.flexion - settings.preshape_extra, 1e-15) << width;
    EXPECT_GT(barrett_grip_width(robot.hand, g.preshape[1]), g.grip_width) << width;
    EXPECT_TRUE(g.release.isApprox(g.preshape)) << width;
    EXPECT_TRUE(g.held().isApprox(g.grasp)) << width;
  }
}

TEST(PowerGrasp, PreshapeIsClampedAtTheLowerLimitNeverNarrower) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  const double lower = robot.q_min[robot.finger_index(0)] + settings.limit_margin;
  // A wide object: the grasp flexion is below preshape_extra, so the pre-shape hits the limit.
  const PowerGrasp g = plan_power_grasp(robot, 0.22, settings);
  ASSERT_LT(g.flexion - settings.preshape_extra, lower);
  EXPECT_DOUBLE_EQ(g.preshape[1], lower);
  EXPECT_LE(g.preshape[1], g.flexion);
}

TEST(PowerGrasp, OpenedWidthIsCappedAtTheWidestOpening) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  const GripRange range = barrett_grip_range(robot, settings);
  EXPECT_LE(range.widest, robot.hand.max_aperture);
  EXPECT_GT(range.widest, 0.25);
  // 1.2 × 0.26 m exceeds the widest opening: the grip opens as far as it can.
  const PowerGrasp g = plan_power_grasp(robot, 0.26, settings);
  EXPECT_DOUBLE_EQ(g.grip_width, range.widest);
  EXPECT_NEAR(g.flexion, robot.q_min[robot.finger_index(0)] + settings.limit_margin, 1e-9);
}

TEST(PowerGrasp, WidthsOutsideTheHandsRangeAreRejected) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  EXPECT_THROW(plan_power_grasp(robot, 0.30, settings), std::domain_error);
  try {
    plan_power_grasp(robot, 0.35, settings);
    FAIL() << "expected std::domain_error";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("350 mm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grip range"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plan_power_grasp(robot, 0.0, settings), std::invalid_argument);
  EXPECT_THROW(plan_power_grasp(robot, -0.05, settings), std::invalid_argument);
  EXPECT_THROW(plan_power_grasp(robot, std::nan(""), settings), std::invalid_argument);
  PlannerSettings narrowing = settings;
  narrowing.grip_width_ratio = 0.9;
  EXPECT_THROW(plan_power_grasp(robot, 0.05, narrowing), std::invalid_argument);
}

// The closure equation's geometry, seen through the kinematics: at the grasp posture F1 and
// F2 stand on one side of the palm's y axis and F3 on the other, grip_width apart, with the
// tips dFH in front of the palm.
TEST(PowerGrasp, FingertipsLieWhereTheClosureEquationPutsThem) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  for (double width : {0.05, 0.0912, 0.15}) {
    const PowerGrasp g = plan_power_grasp(robot, width, PlannerSettings{});
    Eigen::VectorXd q = robot.home;
    q.tail(RobotModel::kHandJoints) = g.grasp;
    kin.forward(q, data);
    const Eigen::Isometry3d X_PW = data.X_WF[kin.palm_frame()].inverse();
    const Eigen::Vector3d f1 = X_PW * kin.point(data, finger_point(0, kTip));
    const Eigen::Vector3d f2 = X_PW * kin.point(data, finger_point(1, kTip));
    const Eigen::Vector3d f3 = X_PW * kin.point(data, finger_point(2, kTip));
    EXPECT_NEAR(f1.y() - f3.y(), g.grip_width, 1e-12) << width;
    EXPECT_NEAR(f2.y() - f3.y(), g.grip_width, 1e-12) << width;
    EXPECT_NEAR(f1.y(), -f3.y(), 1e-12) << "centred on the palm's z axis";
    for (const Eigen::Vector3d& tip : {f1, f2, f3}) EXPECT_NEAR(tip.z(), g.palm_distance, 1e-12);
  }
}

TEST(ShapeExtent, BoxesCylindersSpheres) {
  const Box box{{0.1, 0.2, 0.3}};
  EXPECT_NEAR(shape_extent(box, Eigen::Vector3d::UnitY()), 0.2, 1e-15);
  EXPECT_NEAR(shape_extent(box, Eigen::Vector3d(1, 1, 0)), (0.1 + 0.2) / std::sqrt(2.0), 1e-15);
  const Cylinder cyl{0.04, 0.2};
  EXPECT_NEAR(shape_extent(cyl, Eigen::Vector3d::UnitX()), 0.08, 1e-15);
  EXPECT_NEAR(shape_extent(cyl, -Eigen::Vector3d::UnitZ()), 0.2, 1e-15);
  EXPECT_NEAR(shape_extent(cyl, Eigen::Vector3d(1, 0, 1)),
              (0.08 + 0.2) / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(shape_extent(Sphere{0.03}, Eigen::Vector3d(0.3, -2, 1)), 0.06, 1e-15);
  EXPECT_THROW(shape_extent(box, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(GraspWidth, FromTheSpecOrAcrossTheGraspFrame) {
  Object bottle{"bottle", Eigen::Isometry3d::Identity(), Cylinder{0.0456, 0.198}, false};
  GraspSpec side;  // horizontal grasp: x_G = +z (up), z_G = −x, so y_G = +y
  side.X_OG.linear().col(0) = Eigen::Vector3d::UnitZ();
  side.X_OG.linear().col(1) = Eigen::Vector3d::UnitY();
  side.X_OG.linear().col(2) = -Eigen::Vector3d::UnitX();
  EXPECT_NEAR(grasp_width(bottle, side), 0.0912, 1e-15);
  side.width = 0.05;
  EXPECT_DOUBLE_EQ(grasp_width(bottle, side), 0.05);

  // A box grasped with the fingers closing along its x side.
  Object column{"column", Eigen::Isometry3d::Identity(), Box{{0.09, 0.12, 0.34}}, false};
  GraspSpec top;  // from above: z_G = −z, x_G = +y, y_G = z × x = +x
  top.X_OG.linear().col(0) = Eigen::Vector3d::UnitY();
  top.X_OG.linear().col(1) = Eigen::Vector3d::UnitX();
  top.X_OG.linear().col(2) = -Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(grasp_width(column, top), 0.09, 1e-15);
  top.width = -1.0;
  EXPECT_THROW(grasp_width(column, top), std::invalid_argument);
}

}  // namespace
}  // namespace hump
