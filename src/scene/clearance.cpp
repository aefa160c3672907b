#include "hump/scene/clearance.hpp"

#include <cmath>

namespace hump {

namespace {

double sign_of(double x) { return x < 0.0 ? -1.0 : 1.0; }

// Exact signed distance to an axis-aligned box of half extents h centred at the origin.
SignedDistance box_distance(const Eigen::Vector3d& h, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  SignedDistance out;
  if ((q.array() > 0.0).any()) {
    const Eigen::Vector3d outside = q.cwiseMax(0.0);
    out.distance = outside.norm();
    for (int i = 0; i < 3; ++i) out.gradient[i] = sign_of(p[i]) * outside[i] / out.distance;
  } else {
    // Inside: the nearest face decides (gradient jumps only on the medial planes).
    int face = 0;
    out.distance = q.maxCoeff(&face);
    out.gradient[face] = sign_of(p[face]);
  }
  return out;
}

// Exact signed distance to a finite cylinder along z, centred at the origin.
SignedDistance cylinder_distance(const Cylinder& c, const Eigen::Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector3d e_r = rho > 0.0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0.0)
                                        : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e_z(0.0, 0.0, sign_of(p.z()));
  const double dr = rho - c.radius;
  const double dz = std::abs(p.z()) - 0.5 * c.height;
  SignedDistance out;
  if (dr > 0.0 || dz > 0.0) {
    const double a = std::max(dr, 0.0), b = std::max(dz, 0.0);
    out.distance = std::hypot(a, b);
    out.gradient = (a * e_r + b * e_z) / out.distance;
  } else if (dr > dz) {
    out.distance = dr;
    out.gradient = e_r;
  } else {
    out.distance = dz;
    out.gradient = e_z;
  }
  return out;
}

SignedDistance sphere_distance(const Sphere& s, const Eigen::Vector3d& p) {
  const double n = p.norm();
  return {n - s.radius, n > 0.0 ? Eigen::Vector3d(p / n) : Eigen::Vector3d::UnitX()};
}

}  // namespace

SignedDistance signed_distance(const Shape& shape, const Eigen::Isometry3d& X_WO,
                               const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_O = X_WO.inverse() * p_W;
  SignedDistance sd;
  if (const auto* box = std::get_if<Box>(&shape))
    sd = box_distance(0.5 * box->size, p_O);
  else if (const auto* cyl = std::get_if<Cylinder>(&shape))
    sd = cylinder_distance(*cyl, p_O);
  else
    sd = sphere_distance(std::get<Sphere>(shape), p_O);
  sd.gradient = X_WO.linear() * sd.gradient;
  return sd;
}

}  // namespace hump
