// The planner's retry layers on scenarios where the paper's single start fails: another
// target posture from the seeds over the arm's redundancy, and no NLP solved twice.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>

#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

Problem scenario(const std::string& name) {
  return read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/tests/data/scenarios/" + name + ".yaml");
}

// Regression (hump random --seed 4242, scenario 3): the paper's transport target posture of the
// pick leads into an approach that brings the forearm 3.3 mm into the torso's clearance; the
// movement failed there. Now a target posture from another start is taken, and the task plans
// and verifies.
TEST(PlannerRetries, APickWhoseApproachFailsTakesAnotherTargetPosture) {
  const Problem problem = scenario("random_4242_3_approach_into_torso");
  const Plan plan = plan_task(problem);
  ASSERT_FALSE(plan.movements.empty());
  const MovementResult& pick = plan.movements[0];
  ASSERT_TRUE(pick.ok()) << pick.failure_phase << ": " << pick.failure_reason;
  ASSERT_TRUE(plan.ok()) << plan.movements.back().name << ": " << plan.movements.back().failure_reason;
  // The paper's three target postures, then seeded ones: more than three target NLPs.
  int targets = 0;
  for (const NlpRecord& r : pick.nlps) targets += r.name == "target posture" ? 1 : 0;
  EXPECT_GT(targets, 3);
  const VerifyReport report = verify_plan(problem, plan);
  EXPECT_TRUE(report.clean()) << (report.violations().empty() ? "" : report.violations().front());
}

// hump random --seed 4242, scenario 2: the move home cannot be planned (it reaches home through
// the placed box, where no bounce helps). The wider-margin retries pose the identical bounce
// NLPs again (a move to a posture has no target posture the margin could change): they are
// reused, not solved again, and the failure says where and why.
TEST(PlannerRetries, AnIdenticalNlpIsSolvedOnlyOnce) {
  const Problem problem = scenario("random_4242_2_move_home_blocked");
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 3u);
  const MovementResult& home = plan.movements[2];
  ASSERT_FALSE(home.ok());
  EXPECT_EQ(home.failure_phase, "transport");
  EXPECT_EQ(home.failure, FailureKind::kBouncePosture) << to_string(home.failure);
  EXPECT_NE(home.failure_reason.find("no bounce can clear it"), std::string::npos)
      << home.failure_reason;
  EXPECT_GE(home.nlps_reused, 1);
  // Every solved NLP differs from the others in what it found.
  std::set<std::tuple<std::string, int, int, double>> seen;
  for (const NlpRecord& r : home.nlps)
    EXPECT_TRUE(seen.insert({r.name, r.iterations, r.constraints, r.objective}).second)
        << r.name << " solved twice (" << r.iterations << " iterations)";
}

}  // namespace
}  // namespace hump
