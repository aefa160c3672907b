// The random stress's reproducers (tests/stress/data/, docs/random-scenarios.md), as
// regression tests: what the planner hands out verifies clean on the true geometry, and a
// movement it refuses says where and why.
//   grasp_depth_cylinder: the distal links were 6.4 mm inside a 60 mm cylinder at the grasp;
//   limit_q2_left/right: a pick transport passed q2's −95° limit between the planner's samples.
#include <gtest/gtest.h>

#include <string>

#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

std::string data(const std::string& name) {
  return std::string(HUMP_SOURCE_DIR) + "/tests/stress/data/" + name + ".yaml";
}

// Every ok movement clean; every failed one explained. Returns the number planned ok.
int expect_checked(const std::string& name) {
  const Problem problem = read_scenario_file(data(name));
  const Plan plan = plan_task(problem);
  const VerifyReport report = verify_plan(problem, plan);
  int ok = 0;
  for (std::size_t k = 0; k < plan.movements.size(); ++k) {
    const MovementResult& m = plan.movements[k];
    if (!m.ok()) {
      EXPECT_FALSE(m.failure_phase.empty()) << name << "/" << m.name;
      EXPECT_FALSE(m.failure_reason.empty()) << name << "/" << m.name;
      continue;
    }
    ++ok;
    EXPECT_TRUE(report.movements.at(k).clean()) << name << "/" << m.name << ": "
                                                << verify_summary(report);
  }
  return ok;
}

TEST(StressReproducers, TheGraspOfASmallCylinderKeepsTheFingersOutOfIt) {
  EXPECT_EQ(expect_checked("grasp_depth_cylinder"), 3) << "pick, place and move home plan";
}

TEST(StressReproducers, NoJointPassesItsLimitBetweenSamples) {
  for (const char* name : {"limit_q2_left", "limit_q2_right"}) expect_checked(name);
}

}  // namespace
}  // namespace hump
