#include "hump/plan/phase_check.hpp"

#include <sstream>

namespace hump {

PhaseCheck check_phase(const Phase& phase, int steps, int factor, const Kinematics& kin,
                       const ClearanceSet& clearances, const Eigen::VectorXd& q_min,
                       const Eigen::VectorXd& q_max, double limit_slack) {
  PhaseCheck out;
  const int intervals = std::max(1, steps) * std::max(1, factor);
  const double T = phase.duration();
  KinematicsData data = kin.make_data();
  JointSample sample;
  Eigen::VectorXd g(clearances.size());
  for (int i = 0; i <= intervals; ++i) {
    const double tau = static_cast<double>(i) / intervals;
    const double t = tau * T;
    phase.evaluate(t, sample);
    for (int j = 0; j < sample.q.size(); ++j) {
      if (sample.q[j] < q_min[j] - limit_slack || sample.q[j] > q_max[j] + limit_slack) {
        if (out.ok) {
          std::ostringstream why;
          why << "joint " << j + 1 << " at " << sample.q[j] << " rad leaves its limits ["
              << q_min[j] << ", " << q_max[j] << "] at t = " << t << " s";
          out.reason = why.str();
        }
        out.ok = false;
      }
    }
    kin.forward(sample.q, data);
    clearances.evaluate(data, g);
    for (int k = 0; k < clearances.size(); ++k) {
      if (tau > clearances.pairs()[k].active_until + 1e-12) continue;
      if (g[k] < out.min_clearance) {
        out.min_clearance = g[k];
        out.min_pair = clearances.pair_name(k);
        out.min_time = t;
      }
    }
  }
  if (out.min_clearance < 0.0) {
    std::ostringstream why;
    why << "clearance " << out.min_pair << " short by " << -out.min_clearance * 1000.0
        << " mm at t = " << out.min_time << " s";
    if (out.ok) out.reason = why.str();
    out.ok = false;
  }
  return out;
}

}  // namespace hump
