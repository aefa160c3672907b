// ARoS's plans of the example tasks, pinned: per phase its duration, whether it bounced and
// its end posture, to 1e-7. A change to the robot model, the kinematics or the planner that
// moves any of them fails here. After an intended change, rewrite the file with
// HUMP_WRITE_GOLDEN=1 and say in the commit why the plans moved.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"

namespace hump {
namespace {

const char* const kScenarios[] = {"move_free", "drink_pick", "drink_serving", "pick_place_move",
                                  "toy_vehicle"};

std::string golden_path() {
  return std::string(HUMP_SOURCE_DIR) + "/tests/data/golden/aros_example_plans.txt";
}

// One line per phase: scenario movement phase bounce duration q_end…, 17 significant digits.
std::vector<std::string> plan_lines() {
  std::vector<std::string> lines;
  for (const char* name : kScenarios) {
    const Problem problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                               "/examples/scenarios/" + name + ".yaml");
    const Plan plan = plan_task(problem);
    for (const MovementResult& m : plan.movements) {
      if (!m.ok()) {
        lines.push_back(std::string(name) + " " + m.name + " failed");
        continue;
      }
      for (const PhaseResult& ph : m.phases) {
        std::ostringstream out;
        out.precision(17);
        out << name << " " << m.name << " " << ph.name << " " << (ph.bounce_used ? 1 : 0) << " "
            << ph.trajectory.duration();
        const Eigen::VectorXd q = ph.trajectory.end_state().q;
        for (Eigen::Index i = 0; i < q.size(); ++i) out << " " << q[i];
        lines.push_back(out.str());
      }
    }
  }
  return lines;
}

TEST(ArosGolden, TheExamplePlansAreUnchanged) {
  const std::vector<std::string> now = plan_lines();
  if (std::getenv("HUMP_WRITE_GOLDEN") != nullptr) {
    std::ofstream out(golden_path());
    for (const std::string& l : now) out << l << "\n";
    GTEST_SKIP() << "wrote " << golden_path();
  }
  std::ifstream in(golden_path());
  ASSERT_TRUE(in) << "no " << golden_path();
  std::vector<std::string> then;
  for (std::string l; std::getline(in, l);) then.push_back(l);
  ASSERT_EQ(now.size(), then.size());
  for (std::size_t k = 0; k < now.size(); ++k) {
    std::istringstream a(now[k]), b(then[k]);
    std::string sa, sb;
    for (int field = 0; field < 4; ++field) {
      a >> sa;
      b >> sb;
      ASSERT_EQ(sa, sb) << "line " << k + 1 << ": " << then[k];
    }
    double x = 0, y = 0;
    int values = 0;
    while (b >> y) {
      ASSERT_TRUE(static_cast<bool>(a >> x)) << "line " << k + 1;
      EXPECT_NEAR(x, y, 1e-7) << "line " << k + 1 << " value " << values << ": " << then[k];
      ++values;
    }
    EXPECT_FALSE(static_cast<bool>(a >> x)) << "line " << k + 1 << " has more values";
  }
}

}  // namespace
}  // namespace hump
