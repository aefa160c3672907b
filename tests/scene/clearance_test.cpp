// Signed distance to boxes, cylinders and spheres: exactness against dense surface sampling,
// conservativeness, gradient against finite differences, world poses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hump/scene/clearance.hpp"

namespace hump {
namespace {

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

Shape random_shape(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> s(0.02, 0.4);
  if (kind == 0) return Box{Eigen::Vector3d(s(rng), s(rng), s(rng))};
  if (kind == 1) return Cylinder{s(rng) / 2, s(rng)};
  return Sphere{s(rng) / 2};
}

// Points on the shape's surface in its own frame, on a grid of about `n` per unit parameter.
std::vector<Eigen::Vector3d> surface_samples(const Shape& shape, int n) {
  std::vector<Eigen::Vector3d> pts;
  if (const auto* b = std::get_if<Box>(&shape)) {
    const Eigen::Vector3d h = 0.5 * b->size;
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0})
        for (int i = 0; i <= n; ++i)
          for (int j = 0; j <= n; ++j) {
            Eigen::Vector3d p;
            p[axis] = side * h[axis];
            p[(axis + 1) % 3] = h[(axis + 1) % 3] * (2.0 * i / n - 1.0);
            p[(axis + 2) % 3] = h[(axis + 2) % 3] * (2.0 * j / n - 1.0);
            pts.push_back(p);
          }
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    for (int i = 0; i < 4 * n; ++i) {
      const double a = 2.0 * M_PI * i / (4 * n);
      for (int j = 0; j <= n; ++j) {
        const double z = c->height * (static_cast<double>(j) / n - 0.5);
        pts.emplace_back(c->radius * std::cos(a), c->radius * std::sin(a), z);
        const double r = c->radius * j / n;
        pts.emplace_back(r * std::cos(a), r * std::sin(a), c->height / 2);
        pts.emplace_back(r * std::cos(a), r * std::sin(a), -c->height / 2);
      }
    }
  } else {
    const double R = std::get<Sphere>(shape).radius;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j < 2 * n; ++j) {
        const double th = M_PI * i / n, ph = M_PI * j / n;
        pts.emplace_back(R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph),
                         R * std::cos(th));
      }
  }
  return pts;
}

bool contains(const Shape& shape, const Eigen::Vector3d& p) {
  if (const auto* b = std::get_if<Box>(&shape))
    return (p.cwiseAbs().array() <= 0.5 * b->size.array()).all();
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return std::hypot(p.x(), p.y()) <= c->radius && std::abs(p.z()) <= c->height / 2;
  return p.norm() <= std::get<Sphere>(shape).radius;
}

// Outside the shape the reported distance equals the distance to the nearest surface sample
// up to the sampling resolution, and never exceeds it (that would be unconservative).
TEST(SignedDistance, MatchesSampledSurfaceAndIsConservative) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 60;
  int outside = 0, inside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Shape shape = random_shape(rng, trial % 3);
    const Eigen::Isometry3d X = random_pose(rng);
    const auto samples = surface_samples(shape, n);
    // Largest gap between neighbouring samples bounds the sampling error.
    const double resolution = 0.4 * 2.0 * M_PI / n;
    for (int k = 0; k < 10; ++k) {
      const double scale = k % 2 == 0 ? 0.4 : 0.08;  // every other point near the centre
      const Eigen::Vector3d p_O(scale * u(rng), scale * u(rng), scale * u(rng));
      const SignedDistance sd = signed_distance(shape, X, X * p_O);
      double nearest = 1e9;
      for (const auto& s : samples) nearest = std::min(nearest, (s - p_O).norm());
      if (contains(shape, p_O)) {
        ++inside;
        EXPECT_LE(sd.distance, 1e-12);
        EXPECT_NEAR(-sd.distance, nearest, resolution);
      } else {
        ++outside;
        EXPECT_GT(sd.distance, 0.0);
        EXPECT_LE(sd.distance, nearest + 1e-12) << "unconservative at trial " << trial;
        EXPECT_GE(sd.distance, nearest - resolution) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(outside, 500);
  EXPECT_GT(inside, 100);
}

// Stepping back along the gradient by the distance lands on the surface.
TEST(SignedDistance, GradientPointsToNearestSurfacePoint) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const Shape shape = random_shape(rng, trial % 3);
    const Eigen::Isometry3d X = random_pose(rng);
    const Eigen::Vector3d p_W = X * Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
    const SignedDistance sd = signed_distance(shape, X, p_W);
    EXPECT_NEAR(sd.gradient.norm(), 1.0, 1e-12);
    const Eigen::Vector3d foot = p_W - sd.distance * sd.gradient;
    EXPECT_NEAR(signed_distance(shape, X, foot).distance, 0.0, 1e-9) << "trial " << trial;
  }
}

TEST(SignedDistance, GradientMatchesFiniteDifferencesOutside) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Shape shape = random_shape(rng, trial % 3);
    const Eigen::Isometry3d X = random_pose(rng);
    const Eigen::Vector3d p = X * Eigen::Vector3d(0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng));
    const SignedDistance sd = signed_distance(shape, X, p);
    if (sd.distance < 1e-3) continue;  // C¹ holds outside the shape, where constraints live
    ++checked;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
      const double fd = (signed_distance(shape, X, p + e).distance -
                         signed_distance(shape, X, p - e).distance) /
                        (2 * h);
      EXPECT_NEAR(sd.gradient[i], fd, 1e-6) << "trial " << trial << " axis " << i;
    }
  }
  EXPECT_GT(checked, 1500);
}

TEST(SignedDistance, KnownValues) {
  Object table{"table", Eigen::Isometry3d::Identity(), Box{{0.9, 2.0, 0.1}}, true};
  table.X_WO.translation() = Eigen::Vector3d(-0.8, -0.025, 0.85);
  // 10 cm above the table top (z = 0.9).
  EXPECT_NEAR(signed_distance(table, {-0.8, 0.0, 1.0}).distance, 0.1, 1e-15);
  // Beyond an edge: diagonal distance.
  EXPECT_NEAR(signed_distance(table, {-0.35 + 0.03, 0.0, 0.94}).distance, 0.05, 1e-12);
  // Inside, 2 cm below the top.
  EXPECT_NEAR(signed_distance(table, {-0.8, 0.0, 0.88}).distance, -0.02, 1e-12);

  Object bottle{"bottle", Eigen::Isometry3d::Identity(), Cylinder{0.046, 0.198}, false};
  bottle.X_WO.translation() = Eigen::Vector3d(-0.26, 0.1, 1.001);
  EXPECT_NEAR(sphere_clearance(bottle, {-0.26, 0.2, 1.001}, 0.02).distance, 0.1 - 0.046 - 0.02,
              1e-12);
  EXPECT_NEAR(signed_distance(bottle, {-0.26, 0.1, 1.001 + 0.099 + 0.05}).distance, 0.05, 1e-12);
}

}  // namespace
}  // namespace hump
