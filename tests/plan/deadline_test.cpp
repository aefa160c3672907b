// A caller's deadline and the planner's independence of the clock: solvers throw
// DeadlinePassed under a passed deadline, the planner turns it into a whole failed movement
// (status "deadline", no phases), a generous deadline changes nothing, and a plan made beside
// threads that keep every core busy has the same bytes as one made on an idle machine.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "../solve/test_problems.hpp"
#include "../support/example_problem.hpp"
#include "hump/io/result_json.hpp"
#include "hump/io/result_reader.hpp"
#include "hump/plan/planner.hpp"
#include "hump/solve/backends.hpp"
#include "hump/solve/deadline.hpp"
#include "hump/solve/solver.hpp"

namespace hump {
namespace {

const auto kPast = [] { return DeadlineClock::now() - std::chrono::seconds(1); };

TEST(Deadline, NoneByDefaultAndScopesNest) {
  EXPECT_FALSE(deadline_passed());
  EXPECT_NO_THROW(check_deadline());
  {
    const DeadlineScope passed(kPast(), 5.0);
    EXPECT_TRUE(deadline_passed());
    {
      const DeadlineScope none(std::nullopt);
      EXPECT_FALSE(deadline_passed());
    }
    EXPECT_TRUE(deadline_passed());
    try {
      check_deadline();
      FAIL() << "no DeadlinePassed";
    } catch (const DeadlinePassed& e) {
      EXPECT_STREQ(e.what(), "the deadline of 5 ms passed");
    }
  }
  EXPECT_FALSE(deadline_passed());
}

TEST(Deadline, EitherSolverStopsWithDeadlinePassed) {
  for (const SolverBackend backend : {SolverBackend::kDense, SolverBackend::kIpopt}) {
    if (backend == SolverBackend::kIpopt && !ipopt_available()) continue;  // built without it
    SolverOptions o;
    o.backend = backend;
    test::BoundedQuadratic p;
    ASSERT_TRUE(succeeded(solve(p, o).status)) << to_string(backend);
    const DeadlineScope scope(kPast(), 1.0);
    EXPECT_THROW(solve(p, o), DeadlinePassed) << to_string(backend);
  }
}

TEST(Deadline, SolversHaveNoWallClockLimitByDefault) {
  const PlannerSettings s;
  EXPECT_FALSE(std::isfinite(SolverOptions{}.max_wall_time));
  EXPECT_FALSE(std::isfinite(s.target_solver.max_wall_time));
  EXPECT_FALSE(std::isfinite(s.bounce_solver.max_wall_time));
}

std::string bytes(const Problem& problem, const Plan& plan) {
  return result_to_json(problem, plan, ResultOptions{.wall_clock = false});
}

TEST(Deadline, APassedDeadlineFailsTheMovementWholeAndTheResultReadsBack) {
  const Problem problem = test::load_example("pick_place_move.yaml");
  const Plan plan = plan_task(problem, PlanOptions{.deadline_ms = 1e-6});
  ASSERT_EQ(plan.movements.size(), 1u);  // the task stops at the first movement
  const MovementResult& m = plan.movements[0];
  EXPECT_FALSE(m.ok());
  EXPECT_TRUE(m.deadline_passed());
  EXPECT_TRUE(m.phases.empty());
  EXPECT_TRUE(m.nlps.empty());
  EXPECT_EQ(m.name, problem.task[0].name);
  EXPECT_EQ(m.failure_reason, "the deadline of 0 ms passed");
  EXPECT_FALSE(plan.ok());
  const std::string json = bytes(problem, plan);
  EXPECT_NE(json.find("\"status\": \"deadline\""), std::string::npos) << json.substr(0, 400);
  const ResultDocument doc = read_result_string(json, "deadline.json");
  ASSERT_EQ(doc.plan.movements.size(), 1u);
  EXPECT_TRUE(doc.plan.movements[0].deadline_passed());
  EXPECT_THROW(plan_task(problem, PlanOptions{.deadline_ms = 0.0}), std::invalid_argument);
  EXPECT_THROW(plan_task(problem, PlanOptions{.deadline_ms = -5.0}), std::invalid_argument);
}

TEST(Deadline, AGenerousDeadlineChangesNoByte) {
  const Problem problem = test::load_example("pick_place_move.yaml");
  const Plan free = plan_task(problem);
  const Plan bounded = plan_task(problem, PlanOptions{.deadline_ms = 3.6e6});
  ASSERT_TRUE(free.ok());
  EXPECT_EQ(bytes(problem, free), bytes(problem, bounded));
}

// Threads that spin until told to stop: two per core, so the planner's thread gets a fraction
// of a core, as beside a loaded build.
class CpuHog {
 public:
  CpuHog() {
    const unsigned n = 2 * std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i)
      threads_.emplace_back([this] {
        volatile double x = 1.0;
        while (!stop_.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
  }
  ~CpuHog() {
    stop_ = true;
    for (std::thread& t : threads_) t.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

TEST(Determinism, APlanBesideACpuHogHasTheBytesOfAnIdlePlan) {
  // The drink task: target postures, a bounce posture, approach and retreat phases.
  for (const char* name : {"drink_pick.yaml", "pick_place_move.yaml"}) {
    const Problem problem = test::load_example(name);
    const std::string idle = bytes(problem, plan_task(problem));
    std::string loaded;
    {
      const CpuHog hog;
      loaded = bytes(problem, plan_task(problem));
    }
    EXPECT_EQ(idle, loaded) << name;
    EXPECT_NE(idle.find("\"status\": \"ok\""), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace hump
