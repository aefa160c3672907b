// Plan a pick from code: ARoS's right arm takes a bottle from a table, approaching it the last
// 100 mm along the hand's approach axis and lifting it 100 mm. Only hump::core is needed: the
// robot, the scene and the task are built here, not read from files (hump.hpp declares the
// whole API; this program calls core functions only, so it links hump::core alone).
//   build/examples/cpp/hump_example_plan_pick
#include <cstdio>
#include <numbers>

#include "hump/hump.hpp"

int main() {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  constexpr double kDeg = std::numbers::pi / 180.0;

  hump::Problem problem;
  problem.robot = hump::make_aros(hump::ArmSide::kRight);
  problem.start_posture = problem.robot.home;

  // A table (a support: never moved) and a bottle standing on it; lengths in m.
  hump::Object table{.name = "table", .shape = hump::Box{Vector3d(0.9, 2.0, 0.1)}, .support = true};
  table.X_WO.translation() = Vector3d(-0.55, 0.0, 0.85);
  hump::Object bottle{.name = "bottle", .shape = hump::Cylinder{.radius = 0.046, .height = 0.198}};
  bottle.X_WO.translation() = Vector3d(-0.28, 0.10, 1.001);
  problem.scene.objects = {table, bottle};

  // The grasp frame in the bottle's frame: z_G (the approach axis) horizontal, x_G up.
  hump::GraspSpec grasp;
  grasp.X_OG.linear() =
      (AngleAxisd(75 * kDeg, Vector3d::UnitZ()) * AngleAxisd(-90 * kDeg, Vector3d::UnitY()))
          .toRotationMatrix();
  problem.grasps = {{"bottle", grasp}};

  hump::MovementSpec pick;
  pick.name = "pick_bottle";
  pick.type = hump::MovementType::kPick;
  pick.object = "bottle";
  pick.approach =
      hump::LinearMotion{.direction_T = Vector3d::UnitZ(), .distance = 0.10};  // along z_G
  pick.retreat = hump::LinearMotion{.direction_T = Vector3d::UnitX(), .distance = 0.10};  // up
  problem.task = {pick};

  const hump::Plan plan = hump::plan_task(problem);
  for (const hump::MovementResult& m : plan.movements) {
    if (!m.ok()) {
      std::printf("%s: no solution in %s\n", m.name.c_str(), hump::failure_text(m).c_str());
      continue;
    }
    std::printf("%s: ok, %s transport, %.2f s, NJS %.1f, NMU %d\n", m.name.c_str(),
                m.strategy.c_str(), m.measures.duration, m.measures.njs, m.measures.nmu);
    for (const hump::PhaseResult& phase : m.phases)
      std::printf("  %-9s from %6.3f s, %3d samples, clearance %.1f mm\n", phase.name.c_str(),
                  phase.start_time, phase.samples.samples(), phase.min_clearance * 1e3);
  }
  return plan.ok() ? 0 : 3;
}
