#include "hump/robot/collision.hpp"

#include <cmath>
#include <stdexcept>

namespace hump {

namespace {

Eigen::Vector3d world_point(const KinematicsData& data, const FramePoint& p) {
  return data.X_WF[p.frame] * p.offset_F;
}

// Number of spheres for a capsule so that R = sqrt(r² + (s/2)²) stays within inflation·r.
int capsule_sphere_count(double length, double radius, double inflation) {
  if (length <= 0.0) return 1;
  const double max_spacing = 2.0 * radius * std::sqrt(inflation * inflation - 1.0);
  return 1 + static_cast<int>(std::ceil(length / max_spacing - 1e-12));
}

}  // namespace

Eigen::Vector3d sphere_center(const KinematicsData& data, const CollisionSphere& s) {
  return (1.0 - s.u) * world_point(data, s.a) + s.u * world_point(data, s.b);
}

void sphere_jacobian(const Kinematics& kin, const KinematicsData& data, const CollisionSphere& s,
                     Eigen::Ref<Eigen::Matrix3Xd> J) {
  Eigen::Matrix3Xd Jb(3, kin.dof());
  kin.point_jacobian(data, s.a.frame, world_point(data, s.a), J);
  J *= (1.0 - s.u);
  if (s.u != 0.0) {
    kin.point_jacobian(data, s.b.frame, world_point(data, s.b), Jb);
    J += s.u * Jb;
  }
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> capsule_axis(const Kinematics& kin,
                                                          const KinematicsData& data,
                                                          const CapsuleLink& c) {
  const Eigen::Vector3d a = kin.point(data, c.point_a), b = kin.point(data, c.point_b);
  return {a + c.start * (b - a), a + c.end * (b - a)};
}

std::vector<CollisionSphere> make_collision_spheres(const RobotModel& model,
                                                    const Kinematics& kin) {
  if (!(model.sphere_inflation > 1.0))
    throw std::invalid_argument("make_collision_spheres: sphere_inflation must exceed 1");
  std::vector<CollisionSphere> out;
  // Capsule axes are rigid in ARoS, so their length is read at the home posture.
  KinematicsData data = kin.make_data();
  kin.forward(model.home, data);
  for (const CapsuleLink& c : model.shapes.capsules) {
    const auto [p0, p1] = capsule_axis(kin, data, c);
    const double length = (p1 - p0).norm();
    const int n = capsule_sphere_count(length, c.radius, model.sphere_inflation);
    const double spacing = n > 1 ? length / (n - 1) : 0.0;
    const double R = std::sqrt(c.radius * c.radius + 0.25 * spacing * spacing);
    const FramePoint a{kin.key_frame(c.point_a), {0, 0, 0}};
    const FramePoint b{kin.key_frame(c.point_b), {0, 0, 0}};
    for (int i = 0; i < n; ++i) {
      const double frac = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
      out.push_back({c.name, a, b, c.start + frac * (c.end - c.start), R});
    }
  }
  // Palm box: split each axis into cells no larger than the sphere radius allows.
  const PalmBox& palm = model.shapes.palm;
  if (palm.half_extents.minCoeff() > 0.0) {
    const double rmax = model.palm_sphere_radius;
    Eigen::Vector3i cells;
    for (int axis = 0; axis < 3; ++axis) cells[axis] = 1;
    // Grow the cell count along the longest cell axis until the half-diagonal fits.
    for (int guard = 0; guard < 1000; ++guard) {
      const Eigen::Vector3d half = palm.half_extents.cwiseQuotient(cells.cast<double>());
      if (half.norm() <= rmax) break;
      int longest = 0;
      half.maxCoeff(&longest);
      ++cells[longest];
    }
    const Eigen::Vector3d half = palm.half_extents.cwiseQuotient(cells.cast<double>());
    const int pf = kin.palm_frame();
    for (int i = 0; i < cells.x(); ++i)
      for (int j = 0; j < cells.y(); ++j)
        for (int k = 0; k < cells.z(); ++k) {
          const Eigen::Vector3d centre =
              palm.center_P - palm.half_extents +
              Eigen::Vector3d((2 * i + 1) * half.x(), (2 * j + 1) * half.y(), (2 * k + 1) * half.z());
          out.push_back({"palm", {pf, centre}, {pf, centre}, 0.0, half.norm()});
        }
  }
  return out;
}

}  // namespace hump
