// Forward kinematics and Jacobians of ARoS: the inner loop of every NLP evaluation.
#include <benchmark/benchmark.h>

#include "hump/robot/aros.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"

namespace {

void BM_ForwardKinematics(benchmark::State& state) {
  const hump::RobotModel model = hump::make_aros(hump::ArmSide::kRight);
  const hump::Kinematics kin(model);
  hump::KinematicsData data = kin.make_data();
  for (auto _ : state) {
    kin.forward(model.home, data);
    benchmark::DoNotOptimize(data.X_WF.back());
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_AllSphereJacobians(benchmark::State& state) {
  const hump::RobotModel model = hump::make_aros(hump::ArmSide::kRight);
  const hump::Kinematics kin(model);
  const auto spheres = hump::make_collision_spheres(model, kin);
  hump::KinematicsData data = kin.make_data();
  Eigen::Matrix3Xd J(3, kin.dof());
  kin.forward(model.home, data);
  for (auto _ : state) {
    for (const auto& s : spheres) {
      hump::sphere_jacobian(kin, data, s, J);
      benchmark::DoNotOptimize(J.data());
    }
  }
  state.counters["spheres"] = static_cast<double>(spheres.size());
}
BENCHMARK(BM_AllSphereJacobians);

}  // namespace
