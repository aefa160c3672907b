// Back-and-forth shape (14) and its τ-derivatives, derived in docs/trajectory.md.
//
// With u = τ^ϑ, h = sin²(πu), S = sin(2πu), C = cos(2πu), R = S/u (→ 2π as u → 0) and
// c = 1/(t_b(1−t_b)):
//   s    = c τ(1−τ) h
//   s'   = c [(1−2τ) h + (1−τ) πϑ u S]
//   s''  = c [−2h + τ^(2ϑ−1) (2(1−2τ)πϑR + (1−τ)(2π²ϑ²C + πϑ(ϑ−1)R))]
//   s''' = c τ^(2ϑ−2) [−6πϑτR + 3(1−2τ)(2π²ϑ²C + πϑ(ϑ−1)R)
//                      + (1−τ)(−4π³ϑ³uS + 6π²ϑ²(ϑ−1)C + πϑ(ϑ−1)(ϑ−2)R)]
// Writing the τ^(ϑ−k) factors of the chain rule as τ^(2ϑ−k)·R keeps every bracket bounded,
// so the only singular factors are the explicit powers, whose limits at τ = 0 are known.
#include "hump/trajectory/closed_forms.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hump {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One-sided limits at τ = 0 (s ≈ cπ² τ^(1+2ϑ) for small τ).
ShapeDerivatives shape_at_zero(double theta, double c) {
  ShapeDerivatives d;
  // s'' ≈ c π² (1+2ϑ) 2ϑ τ^(2ϑ−1)
  if (theta < 0.5)
    d.d2s = kInf;
  else if (theta == 0.5)
    d.d2s = 2.0 * kPi * kPi * c;
  // s''' ≈ c π² (1+2ϑ) 2ϑ (2ϑ−1) τ^(2ϑ−2); at ϑ = 1/2 the next order of
  // sin²(π√τ) = π²τ − π⁴τ²/3 gives s = c(π²τ² − (π² + π⁴/3)τ³ + …).
  if (theta < 0.5)
    d.d3s = -kInf;
  else if (theta == 0.5)
    d.d3s = -6.0 * c * (kPi * kPi + kPi * kPi * kPi * kPi / 3.0);
  else if (theta < 1.0)
    d.d3s = kInf;
  else if (theta == 1.0)
    d.d3s = 6.0 * kPi * kPi * c;
  return d;
}

}  // namespace

double back_and_forth_exponent(double t_b) {
  if (!(t_b > 0.0 && t_b < 1.0))
    throw std::invalid_argument("back-and-forth: t_b = " + std::to_string(t_b) +
                                " should lie in (0, 1)");
  // Exact at the two values where the τ = 0 limits change form.
  if (t_b == 0.5) return 1.0;
  if (t_b == 0.25) return 0.5;
  return -std::log(2.0) / std::log(t_b);
}

ShapeDerivatives back_and_forth_shape(double tau, double t_b) {
  if (!(tau >= 0.0 && tau <= 1.0))
    throw std::out_of_range("back-and-forth: tau = " + std::to_string(tau) +
                            " should lie in [0, 1]");
  const double theta = back_and_forth_exponent(t_b);
  const double c = 1.0 / (t_b * (1.0 - t_b));
  if (tau == 0.0) return shape_at_zero(theta, c);

  const double u = std::pow(tau, theta);
  const double sn = std::sin(kPi * u);
  const double cs = std::cos(kPi * u);
  const double h = sn * sn;
  const double S = 2.0 * sn * cs;
  const double C = cs * cs - sn * sn;
  // u underflows to 0 only for τ^ϑ < 1e-308, where sin(2πu)/u is its limit 2π.
  const double R = u > 0.0 ? S / u : 2.0 * kPi;
  const double p1 = std::pow(tau, 2.0 * theta - 1.0);
  const double p2 = std::pow(tau, 2.0 * theta - 2.0);
  const double g = tau * (1.0 - tau);
  const double dg = 1.0 - 2.0 * tau;
  const double pt = kPi * theta;
  const double pt2 = pt * pt;

  ShapeDerivatives d;
  d.s = c * g * h;
  d.ds = c * (dg * h + (1.0 - tau) * pt * u * S);
  // τ·h'' / τ^(2ϑ−2) and τ·h''' / τ^(2ϑ−2), both bounded.
  const double th2 = 2.0 * pt2 * C + pt * (theta - 1.0) * R;
  const double th3 = -4.0 * pt2 * pt * u * S + 6.0 * pt2 * (theta - 1.0) * C +
                     pt * (theta - 1.0) * (theta - 2.0) * R;
  d.d2s = c * (-2.0 * h + p1 * (2.0 * dg * pt * R + (1.0 - tau) * th2));
  const double bracket3 = -6.0 * pt * tau * R + 3.0 * dg * th2 + (1.0 - tau) * th3;
  // p2 may overflow to ∞ for tiny τ when ϑ < 1; keep ∞·0 from becoming NaN.
  d.d3s = (bracket3 == 0.0) ? 0.0 : c * p2 * bracket3;
  return d;
}

}  // namespace hump
