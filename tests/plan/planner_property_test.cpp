// Seeded random reachable move targets: every plan passes an independent, denser check, and
// every failure names its phase and reason. HUMP_PROPERTY_CASES / _SEED override 200 / 31.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/target_posture.hpp"

namespace hump {
namespace {

std::string scenario(const std::string& name) {
  return std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

// Seeded random reachable targets: palm poses of random postures in front of the robot.
TEST(PlannerProperty, RandomReachableMovesAreCheckedOrExplained) {
  Problem problem = read_scenario_file(scenario("move_free"));
  const Kinematics kin(problem.robot);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(test::property_seed(31));
  const int cases = test::property_cases(200);
  int planned = 0, failed = 0;
  for (int i = 0; i < cases; ++i) {
    // Postures whose palm is in front of the torso and above the table height.
    Eigen::VectorXd q;
    do {
      q = test::random_posture(problem.robot, rng);
      kin.forward(q, d);
    } while (kin.point(d, kPalm).x() > -0.2 || kin.point(d, kPalm).z() < 0.95);
    problem.scene.targets[0].X_WT = d.X_WF[kin.palm_frame()];
    const Plan plan = plan_task(problem);
    const MovementResult& m = plan.movements.at(0);
    if (!m.ok()) {
      ++failed;
      std::cout << "case " << i << " failed in " << m.failure_phase << " (" << m.failure_nlp()
                << "): " << m.failure_reason << "\n";
      EXPECT_FALSE(m.failure_phase.empty()) << "case " << i;
      EXPECT_FALSE(m.failure_reason.empty()) << "case " << i;
      continue;
    }
    ++planned;
    // An independent, denser check than the planner's own.
    ClearanceSet cs = make_target_clearances(problem.robot, problem.scene, {}, problem.settings);
    for (const auto& ph : m.phases) {
      const PhaseCheck c = check_phase(ph.trajectory, ph.timing.steps, 40, kin, cs,
                                       problem.robot.q_min, problem.robot.q_max);
      EXPECT_TRUE(c.ok) << "case " << i << ": " << c.reason;
    }
  }
  RecordProperty("planned", planned);
  RecordProperty("failed", failed);
  EXPECT_GT(planned, cases / 2) << "planned " << planned << " of " << cases;
}

}  // namespace
}  // namespace hump
