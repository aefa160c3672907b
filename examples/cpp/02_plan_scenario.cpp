// Plan a scenario file, print each movement's measures, check the plan on the true shapes and
// write the result document:
//   build/examples/cpp/hump_example_plan_scenario examples/scenarios/drink_pick.yaml [out.json]
// Exit codes as the CLI's: 0 planned and clean, 2 invalid input, 3 no solution, 4 violations.
#include <cstdio>
#include <exception>

#include "hump/hump.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml [RESULT.json]\n", argv[0]);
    return 2;
  }
  hump::Problem problem;
  try {
    problem = hump::read_scenario_file(argv[1]);  // validated, SI units
  } catch (const hump::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // FILE:LINE:COL: field: what, expected what
    return 2;
  }

  const hump::Plan plan = hump::plan_task(problem);
  std::printf("%-14s %-6s %9s %8s %4s %8s %8s\n", "movement", "status", "duration", "NJS", "NMU",
              "LDLJ", "SPARC");
  for (const hump::MovementResult& m : plan.movements) {
    if (!m.ok()) {
      std::printf("%-14s failed in %s: %s\n", m.name.c_str(), m.failure_phase.c_str(),
                  m.failure_reason.c_str());
      continue;
    }
    const hump::Measures& s = m.measures;
    std::printf("%-14s %-6s %7.2f s %8.1f %4d %8.2f %8.3f\n", m.name.c_str(), "ok", s.duration,
                s.njs, s.nmu, s.ldlj, s.sparc);
  }
  if (!plan.ok()) return 3;

  // An independent check: FCL on the true shapes, joint limits, continuity, target error.
  const hump::VerifyReport report = hump::verify_plan(problem, plan);
  std::printf("verify: %s, %lld instants checked\n", report.clean() ? "clean" : "violations",
              report.samples);
  for (const std::string& v : report.violations()) std::printf("  %s\n", v.c_str());

  if (argc == 3) {
    hump::write_result_file(argv[2], problem, plan);  // docs/result-format.md
    std::printf("wrote %s\n", argv[2]);
  }
  return report.clean() ? 0 : 4;
}
