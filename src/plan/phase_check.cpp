#include "hump/detail/phase_check.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

namespace hump {

namespace {
// rad: the NLPs keep 5 % of the cone in hand (ClearanceSet::upright_value), far above this.
constexpr double kTiltSlack = 1e-9;
}  // namespace

PhaseCheck check_phase(const Phase& phase, int steps, int factor, const Kinematics& kin,
                       const ClearanceSet& clearances, const Eigen::VectorXd& q_min,
                       const Eigen::VectorXd& q_max, double limit_slack, bool screen_pairs) {
  PhaseCheck out;
  out.ok = true;  // until a sample or an interval fails
  const int intervals = std::max(1, steps) * std::max(1, factor);
  const double T = phase.duration();
  const double h = T / intervals;
  KinematicsData data = kin.make_data();
  JointSample sample;
  std::vector<JointSample> at(static_cast<size_t>(intervals) + 1);
  const Eigen::Index dof = q_min.size();
  Eigen::VectorXd max_acc = Eigen::VectorXd::Zero(dof), max_jerk = Eigen::VectorXd::Zero(dof);
  // Pair screening: g_k is 1-Lipschitz in each of its sphere centres, so since its last
  // evaluation it can have fallen by at most how far its spheres travelled (the sum of their
  // chord lengths bounds it at the samples). A pair whose bound stays above the smallest g seen
  // so far cannot set the minimum or fail, and is not evaluated: the result is the exhaustive
  // one, bit for bit (tests/plan/phase_check_test.cpp compares them).
  const auto n_spheres = clearances.spheres().size();
  const auto n_pairs = static_cast<size_t>(clearances.size());
  std::vector<Eigen::Vector3d> centres, previous;
  std::vector<double> travelled(n_spheres, 0.0);  // path of each sphere centre so far (m)
  // Not yet evaluated: −∞, so the bound never skips it.
  std::vector<double> g_last(n_pairs, -std::numeric_limits<double>::infinity());
  std::vector<double> travel_last(n_pairs, 0.0);
  const auto travel = [&](const ClearancePair& p) {
    return travelled[static_cast<size_t>(p.sphere)] +
           (p.self() ? travelled[static_cast<size_t>(p.other_sphere)] : 0.0);
  };
  constexpr double kRoundoff = 1e-9;  // m, far above the rounding of g
  const std::optional<UprightConstraint>& upright = clearances.upright();
  Eigen::Matrix3Xd J_axis(3, kin.dof());
  int min_pair = -1;  // the pair of out.min_clearance
  double tilt_prev = 0.0, rate_prev = 0.0;  // the previous sample's tilt (rad), |u̇| (rad/s)
  for (int i = 0; i <= intervals; ++i) {
    const double tau = static_cast<double>(i) / intervals;
    const double t = tau * T;
    phase.evaluate(t, sample);
    at[static_cast<size_t>(i)] = sample;
    max_acc = max_acc.cwiseMax(sample.qdd.cwiseAbs());
    max_jerk = max_jerk.cwiseMax(sample.qddd.cwiseAbs());
    kin.forward(sample.q, data);
    if (upright) {
      const Eigen::Vector3d u = data.X_WF[static_cast<size_t>(upright->frame)].linear() * upright->axis_P;
      kin.axis_jacobian(data, upright->frame, u, J_axis);
      const double tilt = clearances.tilt(data), rate = (J_axis * sample.qd).norm();
      double bound = tilt;
      if (i > 0) bound = std::max(bound, 0.5 * (tilt + tilt_prev + h * std::max(rate, rate_prev)));
      if (bound > out.max_tilt) {
        out.max_tilt = bound;
        out.max_tilt_time = t;
      }
      tilt_prev = tilt;
      rate_prev = rate;
    }
    clearances.centres(data, centres);
    if (i > 0)
      for (size_t s = 0; s < n_spheres; ++s) travelled[s] += (centres[s] - previous[s]).norm();
    std::swap(centres, previous);  // previous = this sample's centres
    for (int k = 0; k < clearances.size(); ++k) {
      const ClearancePair& pair = clearances.pairs()[static_cast<size_t>(k)];
      if (tau > pair.active_until + 1e-12) continue;
      const auto kk = static_cast<size_t>(k);
      if (screen_pairs &&
          g_last[kk] - (travel(pair) - travel_last[kk]) - kRoundoff > out.min_clearance)
        continue;
      const double g = clearances.value(k, previous);
      g_last[kk] = g;
      travel_last[kk] = travel(pair);
      if (g < out.min_clearance) {
        out.min_clearance = g;
        min_pair = k;  // named once at the end (a name is a string built per call)
        out.min_time = t;
      }
    }
  }
  if (min_pair >= 0) out.min_pair = clearances.pair_name(min_pair);
  // Joint limits hold between the samples too (the random stress found joints 2e-4 rad past a
  // limit between samples): an interval whose ends are within h²/8·(max|q̈| + h·max|jerk|) of
  // a limit — how far a joint can pass the chord — is bounded from both ends by the Taylor
  // polynomials with the interval's jerk range [J⁻, J⁺], q(t) ≥ q_a + q̇_a t + ½q̈_a t² + J⁻t³/6
  // (and from the other end), evaluated across it. A joint leaving its stop (the spread) passes.
  // That bound is exact for a jerk linear in t and O(h⁴) off otherwise: on one 50 ms interval
  // it was 1.3e-7 rad off the true minimum, both ways (a pick rejected whose q2 crept along
  // its limit; a 1e-8 rad excursion passed), and verify, sampling every ms, disagreed. So
  // such an interval is split into kSplit pieces at exact samples of the closed form, and a
  // piece near the limit is bisected down to kFinest (verify's default sample period).
  constexpr int kSplit = 8;
  constexpr double kFinest = 1e-3;  // s
  constexpr int kMaxDepth = 24;
  const Eigen::VectorXd chord = h * h / 8.0 * (max_acc + h * max_jerk);
  const auto extreme = [&](const JointSample& a, const JointSample& b, Eigen::Index j,
                           double sign, double span) {  // sign −1: lowest, +1: highest value
    // The interval's jerk range: its ends' values widened by how much it changes across it
    // (exact for a jerk linear in t, within O(h⁴) of q otherwise).
    const double change = std::abs(b.qddd[j] - a.qddd[j]);
    const double jerk_lo = std::min(a.qddd[j], b.qddd[j]) - change;
    const double jerk_hi = std::max(a.qddd[j], b.qddd[j]) + change;
    double worst = -sign * 1e300;
    for (int m = 0; m <= 8; ++m) {
      const double t = span * m / 8.0, r = span - t;
      const double from_a = a.q[j] + a.qd[j] * t + 0.5 * a.qdd[j] * t * t;
      const double from_b = b.q[j] - b.qd[j] * r + 0.5 * b.qdd[j] * r * r;
      // The lowest (highest) value the cubic remainder allows from each end.
      const double left = from_a + (sign < 0 ? jerk_lo : jerk_hi) * t * t * t / 6.0;
      const double right = from_b - (sign < 0 ? jerk_hi : jerk_lo) * r * r * r / 6.0;
      const double bound = sign < 0 ? std::max(left, right) : std::min(left, right);
      worst = sign < 0 ? std::min(worst, bound) : std::max(worst, bound);
    }
    return worst;
  };
  const auto past = [&](double value, Eigen::Index j) {
    return value < q_min[j] - limit_slack || value > q_max[j] + limit_slack;
  };
  // The lowest (sign −1) or highest (+1) value joint j takes on [t_a, t_a + span] between the
  // exact samples a and b, or a value past the limits. A piece is proved by its chord bound
  // (its acceleration bounded from its ends' acceleration and jerk), else bisected at exact
  // samples down to kFinest, where the Taylor bound is within O(kFinest⁴) of the truth.
  JointSample mid;
  const std::function<double(const JointSample&, const JointSample&, double, double, Eigen::Index,
                             double, int)>
      bisected = [&](const JointSample& a, const JointSample& b, double t_a, double span,
                     Eigen::Index j, double sign, int depth) {
        const double jerk = std::max(std::abs(a.qddd[j]), std::abs(b.qddd[j])) +
                            std::abs(b.qddd[j] - a.qddd[j]);
        const double acc = std::max(std::abs(a.qdd[j]), std::abs(b.qdd[j])) + span * jerk;
        const double sag = span * span / 8.0 * acc;
        const double end = sign < 0 ? std::min(a.q[j], b.q[j]) - sag : std::max(a.q[j], b.q[j]) + sag;
        if (!past(end, j)) return end;
        if (span <= kFinest || depth == kMaxDepth) return extreme(a, b, j, sign, span);
        phase.evaluate(std::min(T, t_a + 0.5 * span), mid);
        if (past(mid.q[j], j)) return mid.q[j];
        const JointSample m = mid;
        const double left = bisected(a, m, t_a, 0.5 * span, j, sign, depth + 1);
        if (past(left, j)) return left;
        const double right = bisected(m, b, t_a + 0.5 * span, 0.5 * span, j, sign, depth + 1);
        return sign < 0 ? std::min(left, right) : std::max(left, right);
      };
  std::vector<JointSample> pieces(kSplit + 1);
  int pieces_of = -1;  // the interval `pieces` splits (sampled once, for every joint near a limit)
  const auto bounded = [&](int i, Eigen::Index j, double sign) {  // interval i, split
    if (pieces_of != i) {
      pieces.front() = at[static_cast<size_t>(i)];
      pieces.back() = at[static_cast<size_t>(i) + 1];
      for (int k = 1; k < kSplit; ++k) {
        const double t = std::min(T, (i + static_cast<double>(k) / kSplit) * h);
        phase.evaluate(t, pieces[static_cast<size_t>(k)]);
      }
      pieces_of = i;
    }
    double worst = -sign * 1e300;
    for (size_t k = 0; k < kSplit; ++k) {
      const double t_k = (i + static_cast<double>(k) / kSplit) * h;
      const double e = bisected(pieces[k], pieces[k + 1], t_k, h / kSplit, j, sign, 0);
      worst = sign < 0 ? std::min(worst, e) : std::max(worst, e);
      if (past(e, j)) break;
    }
    return worst;
  };
  for (int i = 0; i <= intervals && out.ok; ++i) {
    const JointSample& a = at[static_cast<size_t>(i)];
    for (Eigen::Index j = 0; j < a.q.size() && out.ok; ++j) {
      double value = a.q[j];
      if (i < intervals) {
        const JointSample& b = at[static_cast<size_t>(i) + 1];
        const double lo = std::min(a.q[j], b.q[j]), hi = std::max(a.q[j], b.q[j]);
        if (lo - chord[j] < q_min[j]) value = std::min(value, bounded(i, j, -1.0));
        if (hi + chord[j] > q_max[j]) value = std::max(value, bounded(i, j, +1.0));
      }
      if (past(value, j) || past(a.q[j], j)) {
        std::ostringstream why;
        why << "joint " << j + 1 << " at " << (value != a.q[j] ? value : a.q[j])
            << " rad leaves its limits [" << q_min[j] << ", " << q_max[j] << "]"
            << (value != a.q[j] ? " between samples" : "") << " at t = " << i * h << " s";
        out.reason = why.str();
        out.ok = false;
        out.limit_time = i * h;
      }
    }
  }
  if (upright && out.max_tilt > upright->max_tilt + kTiltSlack) {
    std::ostringstream why;
    why.precision(3);
    why << upright->object << " tilts " << out.max_tilt * 180.0 / std::numbers::pi
        << " deg from upright, more than its " << upright->max_tilt * 180.0 / std::numbers::pi
        << " deg, near t = " << out.max_tilt_time << " s";
    if (out.ok) out.reason = why.str();
    out.ok = false;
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

std::optional<Shortfall> last_shortfall(const Phase& phase, int steps, int factor,
                                        const Kinematics& kin, const ClearanceSet& clearances) {
  const int intervals = std::max(1, steps) * std::max(1, factor);
  KinematicsData data = kin.make_data();
  JointSample sample;
  std::vector<Eigen::Vector3d> centres;
  for (int i = intervals; i >= 0; --i) {  // from the end: the first short instant found is it
    const double tau = static_cast<double>(i) / intervals;
    phase.evaluate(tau * phase.duration(), sample);
    kin.forward(sample.q, data);
    clearances.centres(data, centres);
    int shortest = -1;
    double g_min = 0.0;
    for (int k = 0; k < clearances.size(); ++k) {
      if (tau > clearances.pairs()[static_cast<size_t>(k)].active_until + 1e-12) continue;
      const double g = clearances.value(k, centres);
      if (g < g_min) {
        g_min = g;
        shortest = k;
      }
    }
    if (shortest >= 0) return Shortfall{tau, clearances.pair_name(shortest), g_min};
  }
  return std::nullopt;
}

}  // namespace hump
