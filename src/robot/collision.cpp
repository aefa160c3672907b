#include "hump/robot/collision.hpp"

#include <cmath>
#include <stdexcept>

namespace hump {

namespace {

Eigen::Vector3d world_point(const KinematicsData& data, const FramePoint& p) {
  return data.X_WF[p.frame] * p.offset_F;
}

}  // namespace

SegmentCover segment_cover(double length, double radius, double inflation) {
  if (length <= 0.0) return {1, radius};
  const double max_spacing = 2.0 * radius * std::sqrt(inflation * inflation - 1.0);
  const int n = 1 + static_cast<int>(std::ceil(length / max_spacing - 1e-12));
  const double spacing = length / (n - 1);
  return {n, std::sqrt(radius * radius + 0.25 * spacing * spacing)};
}

BoxCover box_cover(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
                   double max_radius) {
  Eigen::Vector3i cells = Eigen::Vector3i::Ones();
  Eigen::Vector3d half = half_extents;
  // Refine the longest cell axis until the half-diagonal fits (bounded: each round shrinks it).
  for (int guard = 0; guard < 100000 && half.norm() > max_radius; ++guard) {
    int longest = 0;
    half.maxCoeff(&longest);
    ++cells[longest];
    half = half_extents.cwiseQuotient(cells.cast<double>());
  }
  BoxCover out;
  out.sphere_radius = half.norm();
  for (int i = 0; i < cells.x(); ++i)
    for (int j = 0; j < cells.y(); ++j)
      for (int k = 0; k < cells.z(); ++k)
        out.centers.push_back(center - half_extents +
                              Eigen::Vector3d((2 * i + 1) * half.x(), (2 * j + 1) * half.y(),
                                              (2 * k + 1) * half.z()));
  return out;
}

Eigen::Vector3d sphere_center(const KinematicsData& data, const CollisionSphere& s) {
  return (1.0 - s.u) * world_point(data, s.a) + s.u * world_point(data, s.b);
}

void sphere_jacobian(const Kinematics& kin, const KinematicsData& data, const CollisionSphere& s,
                     Eigen::Ref<Eigen::Matrix3Xd> J) {
  kin.point_jacobian(data, s.a.frame, world_point(data, s.a), J);
  J *= (1.0 - s.u);
  if (s.u != 0.0) {
    const auto add_b = [&](auto& Jb) {
      kin.point_jacobian(data, s.b.frame, world_point(data, s.b), Jb);
      J += s.u * Jb;
    };
    // On the stack for the robots there are (no allocation per call), on the heap beyond.
    constexpr int kStackJoints = 32;
    if (kin.dof() <= kStackJoints) {
      Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kStackJoints> Jb(3, kin.dof());
      add_b(Jb);
    } else {
      Eigen::Matrix3Xd Jb(3, kin.dof());
      add_b(Jb);
    }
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
  if (!model.shapes.capsules.empty()) kin.forward(model.home, data);
  for (const CapsuleLink& c : model.shapes.capsules) {
    const auto [p0, p1] = capsule_axis(kin, data, c);
    const double length = (p1 - p0).norm();
    const SegmentCover cover = segment_cover(length, c.radius, model.sphere_inflation);
    const int n = cover.count;
    const double R = cover.sphere_radius;
    const FramePoint a{kin.key_frame(c.point_a), {0, 0, 0}};
    const FramePoint b{kin.key_frame(c.point_b), {0, 0, 0}};
    for (int i = 0; i < n; ++i) {
      const double frac = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
      out.push_back({c.name, a, b, c.start + frac * (c.end - c.start), R});
    }
  }
  // Palm box: a grid of cells, one sphere each.
  const PalmBox& palm = model.shapes.palm;
  if (palm.half_extents.minCoeff() > 0.0) {
    const BoxCover cover = box_cover(palm.center_P, palm.half_extents, model.palm_sphere_radius);
    const int pf = kin.palm_frame();
    for (const Eigen::Vector3d& c : cover.centers)
      out.push_back({"palm", {pf, c}, {pf, c}, 0.0, cover.sphere_radius});
  }
  // URDF robots: spheres given in their link frames.
  for (const LinkSphere& s : model.shapes.spheres)
    out.push_back({s.link, {s.frame, s.center_F}, {s.frame, s.center_F}, 0.0, s.radius});
  return out;
}

}  // namespace hump
