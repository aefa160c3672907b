// How a movement's transport was made (movement_strategy.hpp).
#include "hump/plan/movement_strategy.hpp"

#include <string>

namespace hump {

std::string movement_strategy(const MovementResult& m) {
  if (!m.ok()) return "";
  for (const PhaseResult& ph : m.phases) {
    if (ph.name != "transport") continue;
    if (ph.trajectory.kind() == PhaseKind::kVia)
      return "via(" + std::to_string(ph.trajectory.via_times().size()) + ")";
    return ph.bounce_used ? "bounce" : "direct";
  }
  return "direct";  // no transport phase: nothing had to be avoided
}

}  // namespace hump
