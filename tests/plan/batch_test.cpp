// plan_tasks: many problems on several threads give the plans of plan_task one after the
// other, bit for bit but for the wall-clock fields; the IPOPT backend among them. Run once
// under ThreadSanitizer too (docs/performance.md, "Many plans at once").
#include <gtest/gtest.h>

#include <stdexcept>

#include "../support/example_problem.hpp"
#include "hump/plan/batch.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/settings.hpp"
#include "hump/solve/backends.hpp"

namespace hump {
namespace {

using test::load_example;

// Everything a plan says but its wall-clock fields (solve_ms).
void expect_same_plan(const Plan& a, const Plan& b, const std::string& what) {
  ASSERT_EQ(a.movements.size(), b.movements.size()) << what;
  for (size_t i = 0; i < a.movements.size(); ++i) {
    const MovementResult &x = a.movements[i], &y = b.movements[i];
    const std::string where = what + " movement " + x.name;
    EXPECT_EQ(x.ok(), y.ok()) << where;
    EXPECT_EQ(x.strategy, y.strategy) << where;
    EXPECT_EQ(x.failure_reason, y.failure_reason) << where;
    EXPECT_EQ(x.nlps_reused, y.nlps_reused) << where;
    ASSERT_EQ(x.nlps.size(), y.nlps.size()) << where;
    for (size_t k = 0; k < x.nlps.size(); ++k) {
      EXPECT_EQ(x.nlps[k].iterations, y.nlps[k].iterations) << where << " NLP " << k;
      EXPECT_EQ(x.nlps[k].objective, y.nlps[k].objective) << where << " NLP " << k;
      EXPECT_EQ(x.nlps[k].backend, y.nlps[k].backend) << where << " NLP " << k;
    }
    EXPECT_EQ(x.measures_all_phases.njs, y.measures_all_phases.njs) << where;
    EXPECT_EQ(x.end_state.q, y.end_state.q) << where;
    ASSERT_EQ(x.phases.size(), y.phases.size()) << where;
    for (size_t j = 0; j < x.phases.size(); ++j) {
      const PhaseResult &p = x.phases[j], &q = y.phases[j];
      EXPECT_EQ(p.trajectory.duration(), q.trajectory.duration()) << where << " " << p.name;
      EXPECT_EQ(p.samples.q, q.samples.q) << where << " " << p.name;
      EXPECT_EQ(p.samples.qd, q.samples.qd) << where << " " << p.name;
      EXPECT_EQ(p.samples.qdd, q.samples.qdd) << where << " " << p.name;
      EXPECT_EQ(p.min_clearance, q.min_clearance) << where << " " << p.name;
    }
  }
}

std::vector<Problem> batch() {
  std::vector<Problem> out;
  for (const char* name : {"drink_pick.yaml", "move_free.yaml", "toy_vehicle.yaml",
                           "pick_place_move.yaml", "obstacle_study/T1O1SN.yaml"})
    out.push_back(load_example(name));
  // The paper's solver too: its solves are serialised, the plans must not notice.
  // (T1O1SN above fails its place: obstacle avoidance is off there.)
  if (ipopt_available()) {  // in a build with IPOPT, one planned with it too
    Problem ipopt = load_example("drink_pick.yaml");
    apply_solver_choice(ipopt.settings, SolverChoice::kIpopt);
    out.push_back(std::move(ipopt));
  }
  return out;
}

TEST(PlanTasks, ThreadsGiveTheSequentialPlans) {
  const std::vector<Problem> problems = batch();
  std::vector<Plan> sequential;
  for (const Problem& p : problems) sequential.push_back(plan_task(p));
  for (int threads : {1, 2, 3}) {
    const std::vector<Plan> plans = plan_tasks(problems, threads);
    ASSERT_EQ(plans.size(), problems.size());
    for (size_t i = 0; i < plans.size(); ++i)
      expect_same_plan(sequential[i], plans[i],
                       problems[i].source + " on " + std::to_string(threads) + " threads");
  }
  // Every plan succeeds but T1O1SN's, whose place has obstacle avoidance off: a failure is
  // compared too.
  for (size_t i = 0; i < sequential.size(); ++i)
    EXPECT_EQ(sequential[i].ok(), problems[i].source.find("T1O1SN") == std::string::npos)
        << problems[i].source;
}

TEST(PlanTasks, RejectsNoThreadsAndTakesAnEmptyBatch) {
  EXPECT_THROW(plan_tasks({}, 0), std::invalid_argument);
  EXPECT_TRUE(plan_tasks({}, 2).empty());
}

}  // namespace
}  // namespace hump
