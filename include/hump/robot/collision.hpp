// The planner's collision model of the robot: spheres that cover the true link shapes.
// Rule (docs/collision-model.md): a capsule of radius r and axis length L gets n spheres
// centred on its axis at equal spacing s = L/(n−1), radius R = sqrt(r² + (s/2)²) ≤ inflation·r;
// the palm box gets a grid of cells, one sphere per cell of radius equal to the cell's
// half-diagonal. Both cover their shape: every point of the shape lies in some sphere.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hump/robot/kinematics.hpp"
#include "hump/robot/robot_model.hpp"

namespace hump {

/// A point rigidly attached to a frame: p_W = X_WF[frame] * offset_F.
struct FramePoint {
  int frame = 0;
  Eigen::Vector3d offset_F = Eigen::Vector3d::Zero();
};

/// One covering sphere: centre (1 − u)·a + u·b, radius in m; `link` names the shape it covers.
struct CollisionSphere {
  std::string link;
  FramePoint a;
  FramePoint b;
  double u = 0.0;
  double radius = 0.0;
};

/// The capsule rule: spheres on an axis of `length` m covering radius `radius`, spaced
/// length/(count−1), each of `sphere_radius` = √(r² + (s/2)²) ≤ inflation·r.
struct SegmentCover {
  int count = 1;
  double sphere_radius = 0.0;
};
SegmentCover segment_cover(double length, double radius, double inflation);

/// The box rule: cells per axis so that a cell's half-diagonal is ≤ max_radius (refining the
/// longest cell axis first); cell centres and that half-diagonal, in the box's frame.
struct BoxCover {
  std::vector<Eigen::Vector3d> centers;
  double sphere_radius = 0.0;
};
BoxCover box_cover(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
                   double max_radius);

/// The spheres covering every link shape of the model (capsules, then palm box).
std::vector<CollisionSphere> make_collision_spheres(const RobotModel& model,
                                                    const Kinematics& kin);

/// World centre of a sphere after kin.forward().
Eigen::Vector3d sphere_center(const KinematicsData& data, const CollisionSphere& s);

/// d centre / d q (3 × dof) of a sphere.
void sphere_jacobian(const Kinematics& kin, const KinematicsData& data, const CollisionSphere& s,
                     Eigen::Ref<Eigen::Matrix3Xd> J);

/// End points of a capsule's axis in the world after kin.forward().
std::pair<Eigen::Vector3d, Eigen::Vector3d> capsule_axis(const Kinematics& kin,
                                                          const KinematicsData& data,
                                                          const CapsuleLink& c);

}  // namespace hump
