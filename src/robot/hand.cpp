#include "hump/robot/hand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hump {

namespace {
double distal_angle(const BarrettHand& h, double theta) {
  return theta * (1.0 + h.distal_coupling) + h.phi2 + h.phi3;
}
}  // namespace

double barrett_grip_width(const BarrettHand& h, double theta) {
  const double b = distal_angle(h, theta);
  return 2.0 * h.A1 + 2.0 * h.A2 * std::cos(theta + h.phi2) + 2.0 * h.A3 * std::cos(b) -
         2.0 * h.D3 * std::sin(b);
}

double barrett_palm_distance(const BarrettHand& h, double theta) {
  const double b = distal_angle(h, theta);
  return h.A3 * std::sin(b) + h.D3 * std::cos(b) + h.A2 * std::sin(theta + h.phi2);
}

double barrett_closure_angle(const BarrettHand& h, double width, double theta_max) {
  // The width falls monotonically from theta = 0 while the distal link turns inwards; search
  // only that branch so the answer is unique.
  double lo = 0.0, hi = theta_max;
  const double w_lo = barrett_grip_width(h, lo);
  // Find the end of the decreasing branch (first local minimum) within [0, theta_max].
  const int kScan = 2000;
  double prev = w_lo;
  for (int i = 1; i <= kScan; ++i) {
    const double t = theta_max * i / kScan;
    const double w = barrett_grip_width(h, t);
    if (w > prev) {
      hi = theta_max * (i - 1) / kScan;
      break;
    }
    prev = w;
  }
  const double w_hi = barrett_grip_width(h, hi);
  if (!(width > 0.0 && width <= w_lo && width >= w_hi))
    throw std::domain_error("barrett_closure_angle: width " + std::to_string(width) +
                            " m is outside the hand's grip range (" + std::to_string(std::max(w_hi, 0.0)) +
                            ", " + std::to_string(w_lo) + "] m");
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (barrett_grip_width(h, mid) > width)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace hump
