// The solver choice of `hump plan --solver` and `hump bench` (settings.hpp).
#include "hump/plan/settings.hpp"

namespace hump {

std::optional<SolverChoice> solver_choice_from_string(std::string_view name) {
  if (name == "default") return SolverChoice::kDefault;
  if (name == "ipopt") return SolverChoice::kIpopt;
  if (name == "dense") return SolverChoice::kDense;
  return std::nullopt;
}

void apply_solver_choice(PlannerSettings& settings, SolverChoice choice) {
  if (choice == SolverChoice::kDefault) return;
  const SolverBackend backend =
      choice == SolverChoice::kIpopt ? SolverBackend::kIpopt : SolverBackend::kDense;
  settings.target_solver.backend = backend;
  settings.bounce_solver.backend = backend;
}

}  // namespace hump
