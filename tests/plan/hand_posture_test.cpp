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
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/scene/clearance.hpp"

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PlannerSettings width_as_given() {
  PlannerSettings s;
  s.grip_width_ratio = 1.0;
  return s;
}

// A parallel gripper planned open: an object must fit between the open fingers with the gap
// each side, and be no narrower than the fingers close.
TEST(PowerGrasp, AParallelGripperHoldsWhatFitsBetweenItsOpenAndClosedWidths) {
  RobotModel robot;
  robot.hand_kind = HandKind::kParallelGripper;
  robot.gripper.width = 0.10;
  robot.gripper.depth = 0.05;
  const PlannerSettings settings;
  const PowerGrasp fits = plan_power_grasp(robot, 0.05, settings);
  EXPECT_DOUBLE_EQ(fits.palm_distance, 0.05);
  EXPECT_DOUBLE_EQ(fits.grip_width, 0.10);
  EXPECT_NO_THROW(plan_power_grasp(robot, 0.01, settings));  // fixed fingers: no closed width
  robot.gripper.closed_width = 0.04;
  EXPECT_NO_THROW(plan_power_grasp(robot, 0.05, settings));
  try {
    plan_power_grasp(robot, 0.03, settings);
    ADD_FAILURE() << "a 30 mm object in fingers that close to 40 mm";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("narrower than the gripper's fingers close"), std::string::npos) << e.what();
  }
  try {
    plan_power_grasp(robot, 0.099, settings);
    ADD_FAILURE() << "a 99 mm object in fingers 100 mm apart";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("wider than the gripper's fingers are apart"), std::string::npos) << e.what();
  }
}

TEST(PowerGrasp, PublishedClosureOfTheBarrettEquation) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const double hi = 140.0 * kDeg;
  // aros.md: d_obj = 90 mm gives θ ≈ 58.3°, 108 mm gives θ ≈ 53.4°.
  EXPECT_NEAR(barrett_closure_angle(robot.hand, 0.090, hi) / kDeg, 58.3, 0.05);
  EXPECT_NEAR(barrett_closure_angle(robot.hand, 0.108, hi) / kDeg, 53.4, 0.05);
  // The grasp solves it for the fingertips' axis points: the object plus a covering-sphere
  // radius on each side.
  const PowerGrasp g90 = plan_power_grasp(robot, 0.090, width_as_given());
  EXPECT_GT(g90.tip_radius, 0.010);  // the distal capsule's 10 mm, inflated by its cover
  EXPECT_LE(g90.tip_radius, 0.010 * robot.sphere_inflation + 1e-12);
  EXPECT_DOUBLE_EQ(g90.grip_width, 0.090 + 2.0 * (g90.tip_radius + kGraspGap));
  EXPECT_NEAR(barrett_grip_width(robot.hand, g90.flexion), g90.grip_width, 1e-10);
  EXPECT_NEAR(g90.palm_distance, barrett_palm_distance(robot.hand, g90.flexion), 1e-15);
}

TEST(PowerGrasp, DefaultOpensTheGripByTheOriginalRatioOrTheFingertipsWhicheverIsWider) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;  // grip_width_ratio 1.2
  // 90 mm: 1.2 × 90 = 108 mm leaves 9 mm a side, less than the fingertips need.
  const PowerGrasp g = plan_power_grasp(robot, 0.090, settings);
  EXPECT_NEAR(g.grip_width, 0.090 + 2.0 * (g.tip_radius + kGraspGap), 1e-15);
  EXPECT_NEAR(barrett_grip_width(robot.hand, g.flexion), g.grip_width, 1e-10);
  EXPECT_LT(g.flexion / kDeg, 53.4);  // wider than the closure for 108 mm
  // 150 mm: the ratio's 15 mm a side is more than they need.
  EXPECT_NEAR(plan_power_grasp(robot, 0.150, settings).grip_width, 0.180, 1e-15);
}

// Regression: the closure placed the fingertips' axis points on the grip line, so the distal
// links (10 mm radius) ended up to 8.9 mm inside a 30 mm cylinder at the grasp (random
// stress, docs/random-scenarios.md). Now every finger sphere clears the object.
TEST(PowerGrasp, FingerSpheresClearTheObjectAtTheGrasp) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Kinematics kin(robot);
  const std::vector<CollisionSphere> spheres = make_collision_spheres(robot, kin);
  const PlannerSettings settings;
  KinematicsData d = kin.make_data();
  // Up to 120 mm: wider objects reach the knuckles (dFH < w/2 + the spread links' spheres),
  // which the planner then keeps off with the target's pairs.
  for (double w : {0.02, 0.03, 0.05, 0.07, 0.0922, 0.12}) {
    const PowerGrasp g = plan_power_grasp(robot, w, settings);
    Eigen::VectorXd q = robot.home;
    q.tail(RobotModel::kHandJoints) = g.grasp;
    kin.forward(q, d);
    // The object where the grasp puts it: centred dFH ahead of the palm along z_H, a
    // cylinder with its axis along x_H (the palm's "up"), a box with its width along y_H.
    Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
    X_PO.translation() = Eigen::Vector3d(0, 0, g.palm_distance);
    Eigen::Isometry3d X_PC = X_PO;
    X_PC.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Isometry3d& X_WP = d.X_WF[kin.palm_frame()];
    const std::pair<Shape, Eigen::Isometry3d> objects[] = {
        {Cylinder{w / 2, 0.3}, X_WP * X_PC}, {Box{Eigen::Vector3d(0.3, w, w)}, X_WP * X_PO}};
    for (const auto& [shape, X_WO] : objects) {
      double closest = 1.0;
      for (const CollisionSphere& s : spheres) {
        if (s.a.frame < kin.palm_frame() || s.link == "palm") continue;  // fingers only
        closest = std::min(closest, signed_distance(shape, X_WO, sphere_center(d, s)).distance - s.radius);
      }
      EXPECT_GT(closest, kGraspGap - 1e-3) << "width " << w;
      // The cylinder's closest finger sphere is the tip, kGraspGap or the ratio's opening off.
      if (std::holds_alternative<Cylinder>(shape)) {
        EXPECT_NEAR(closest, std::max(kGraspGap, (settings.grip_width_ratio - 1.0) / 2.0 * w -
                                                     g.tip_radius),
                    1e-3)
            << "width " << w;
      }
    }
  }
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
    // The original's pre-shape: preshape_extra wider than the closure for ratio · width.
    const double original =
        barrett_closure_angle(robot.hand, settings.grip_width_ratio * width, 140.0 * kDeg);
    EXPECT_NEAR(g.preshape[1], original - settings.preshape_extra, 1e-12) << width;
    EXPECT_LT(g.preshape[1], g.flexion - 5.0 * kDeg) << width;  // clearly wider than the grasp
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
  // 1.2 × 0.24 m exceeds the widest opening: the grip opens as far as it can.
  const PowerGrasp g = plan_power_grasp(robot, 0.24, settings);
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
