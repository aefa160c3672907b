// Scalar building blocks of the paper's closed forms, in normalized time τ = t/T ∈ [0, 1].
// The bounce-posture NLP (17)–(20) needs the back-and-forth shape on its own: the composite
// movement (23) is linear in θ_b with coefficient s(τ_i) at sample i.
#pragma once

namespace hump {

/// A scalar function of τ and its first three τ-derivatives (divide the k-th by T^k for
/// time derivatives).
struct ShapeDerivatives {
  double s = 0.0;
  double ds = 0.0;
  double d2s = 0.0;
  double d3s = 0.0;
};

/// Below this t_b (i.e. ϑ ≤ 1/2) the back-and-forth movement does NOT start with zero
/// acceleration: d²s/dτ² at τ = 0 is 2π²/(t_b(1−t_b)) at t_b = 1/4 and +∞ below. For
/// t_b ∈ (1/4, 1/2) the acceleration starts at zero but the jerk is unbounded at τ = 0.
inline constexpr double kMinSmoothBounceTime = 0.25;

/// Exponent ϑ = −ln 2 / ln t_b of (14), so that t_b^ϑ = 1/2. Exactly 1 at t_b = 1/2.
/// Throws std::invalid_argument unless 0 < t_b < 1.
double back_and_forth_exponent(double t_b);

/// Back-and-forth shape of (14) with unit amplitude (θ_b − θ₀ = 1):
///   s(τ) = τ(1−τ) / (t_b(1−t_b)) · sin²(π τ^ϑ),
/// with s(0) = s(1) = 0 and s(t_b) = 1 (θ_b is passed at τ = t_b; it is the extremum only
/// for t_b = 1/2). τ must lie in [0, 1] (throws std::out_of_range otherwise).
/// Evaluated without 0·∞ at τ = 0: where the true one-sided limit is infinite (see
/// kMinSmoothBounceTime) the result is ±∞, never NaN.
ShapeDerivatives back_and_forth_shape(double tau, double t_b);

}  // namespace hump
