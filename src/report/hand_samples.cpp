#include "hump/report/hand_samples.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hump/robot/kinematics.hpp"

namespace hump {

Eigen::VectorXd HandSamples::speed() const { return v.colwise().norm().transpose(); }

HandPath HandSamples::path() const { return HandPath(t, p); }

HandSamples sample_hand(const RobotModel& robot, const Plan& plan,
                        const std::vector<PhaseRef>& phases, double rate_hz) {
  if (phases.empty()) throw std::invalid_argument("sample_hand: no phases to sample");
  if (!(rate_hz >= 10.0)) throw std::invalid_argument("sample_hand: rate must be at least 10 Hz");
  // Count first, so the matrices are allocated once.
  struct Piece {
    const MovementResult* m;
    const PhaseResult* ph;
    int intervals;
    bool shares_first;
  };
  std::vector<Piece> pieces;
  Eigen::Index total = 0;
  double prev_end = -1.0;
  for (const PhaseRef& r : phases) {
    if (r.movement < 0 || r.movement >= static_cast<int>(plan.movements.size()))
      throw std::invalid_argument("sample_hand: no movement " + std::to_string(r.movement));
    const MovementResult& m = plan.movements[static_cast<std::size_t>(r.movement)];
    if (r.phase < 0 || r.phase >= static_cast<int>(m.phases.size()))
      throw std::invalid_argument("sample_hand: movement " + m.name + " has no phase " +
                                  std::to_string(r.phase));
    const PhaseResult& ph = m.phases[static_cast<std::size_t>(r.phase)];
    const double T = ph.trajectory.duration();
    const int n = std::max(8, static_cast<int>(std::ceil(T * rate_hz)));
    const bool shares = !pieces.empty() && std::abs(ph.start_time - prev_end) < 1e-9;
    pieces.push_back({&m, &ph, n, shares});
    total += n + (shares ? 0 : 1);
    prev_end = ph.start_time + T;
  }

  HandSamples out;
  out.t.resize(total);
  out.p.resize(3, total);
  out.v.resize(3, total);
  const Kinematics kin(robot);
  KinematicsData d = kin.make_data();
  Eigen::Matrix3Xd J(3, kin.dof());
  JointSample s;
  Eigen::Index k = 0;
  for (const Piece& piece : pieces) {
    const Phase& phase = piece.ph->trajectory;
    const double T = phase.duration();
    PhaseSpan span{piece.m->name,
                   piece.ph->name,
                   piece.ph->start_time,
                   piece.ph->start_time + T,
                   piece.shares_first ? k - 1 : k,
                   0};
    for (int i = piece.shares_first ? 1 : 0; i <= piece.intervals; ++i, ++k) {
      const double t = T * i / piece.intervals;
      phase.evaluate(t, s);
      kin.forward(s.q, d);
      kin.key_point_jacobian(d, kPalm, J);
      out.t[k] = piece.ph->start_time + t;
      out.p.col(k) = kin.point(d, kPalm);
      out.v.col(k) = J * s.qd;
    }
    span.last = k - 1;
    out.spans.push_back(span);
    if (phase.end_state().qd.cwiseAbs().maxCoeff() < 1e-9) out.stops.push_back(span.t1);
  }
  return out;
}

std::vector<PhaseRef> all_phases(const Plan& plan) {
  std::vector<PhaseRef> out;
  for (int m = 0; m < static_cast<int>(plan.movements.size()); ++m)
    for (int p = 0; p < static_cast<int>(plan.movements[static_cast<std::size_t>(m)].phases.size());
         ++p)
      out.push_back({m, p});
  return out;
}

std::vector<PhaseRef> movement_phases(const Plan& plan, int movement, bool without_retreat) {
  std::vector<PhaseRef> out;
  if (movement < 0 || movement >= static_cast<int>(plan.movements.size())) return out;
  const auto& phases = plan.movements[static_cast<std::size_t>(movement)].phases;
  for (int p = 0; p < static_cast<int>(phases.size()); ++p)
    if (!(without_retreat && phases[static_cast<std::size_t>(p)].name == "retreat"))
      out.push_back({movement, p});
  return out;
}

std::vector<PhaseRef> avoidance_segment(const Plan& plan, int movement) {
  const int n = static_cast<int>(plan.movements.size());
  if (movement < 0 || movement + 1 >= n) return {};
  const MovementResult& pick = plan.movements[static_cast<std::size_t>(movement)];
  const MovementResult& place = plan.movements[static_cast<std::size_t>(movement + 1)];
  if (pick.type != MovementType::kPick || place.type != MovementType::kPlace || !pick.ok() ||
      !place.ok())
    return {};
  if (pick.phases.empty() || pick.phases.back().name != "retreat") return {};
  std::vector<PhaseRef> out{{movement, static_cast<int>(pick.phases.size()) - 1}};
  for (int p = 0; p < static_cast<int>(place.phases.size()); ++p) {
    const std::string& name = place.phases[static_cast<std::size_t>(p)].name;
    if (name == "transport" || name == "approach") out.push_back({movement + 1, p});
  }
  return out;
}

}  // namespace hump
