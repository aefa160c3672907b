// plan_task with a caller's deadline: a DeadlineScope around the planner, which every solver
// iteration checks (deadline.hpp); the planner turns DeadlinePassed into a failed movement.
#include "plan_deadline.hpp"

#include <cmath>
#include <stdexcept>

#include "hump/plan/planner.hpp"

namespace hump {
namespace detail {

MovementResult deadline_failure(const MovementSpec& spec, const DeadlinePassed& e) {
  MovementResult m;
  m.name = spec.name;
  m.type = spec.type;
  m.failure = FailureKind::kDeadline;
  m.failure_phase = "";
  m.failure_reason = e.what();
  return m;
}

}  // namespace detail

Plan plan_task(const Problem& problem, const PlanOptions& options) {
  if (!options.deadline_ms) return plan_task(problem);
  const double ms = *options.deadline_ms;
  if (!(ms > 0.0) || !std::isfinite(ms))
    throw std::invalid_argument("plan_task: deadline_ms should be finite and > 0");
  const auto at = DeadlineClock::now() +
                  std::chrono::duration_cast<DeadlineClock::duration>(
                      std::chrono::duration<double, std::milli>(ms));
  const DeadlineScope scope(at, ms);
  return plan_task(problem);
}

}  // namespace hump
