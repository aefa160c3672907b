#include "hump/metrics/hand_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hump {
namespace {

constexpr int kMaxOrder = 3;  // velocity, acceleration, jerk
using Weights = std::array<std::array<double, HandPath::kStencilSize>, kMaxOrder + 1>;

// Fornberg (1998), "Calculation of weights in finite difference formulas": w[m][j] is the
// weight of sample x[j] in the m-th derivative at z of the polynomial through all n samples.
Weights fornberg_weights(const double* x, int n, double z) {
  Weights w{};
  double c1 = 1.0;
  double c4 = x[0] - z;
  w[0][0] = 1.0;
  for (int i = 1; i < n; ++i) {
    const int mn = std::min(i, kMaxOrder);
    double c2 = 1.0;
    const double c5 = c4;
    c4 = x[i] - z;
    for (int j = 0; j < i; ++j) {
      const double c3 = x[i] - x[j];
      c2 *= c3;
      if (j == i - 1) {
        for (int k = mn; k >= 1; --k) w[k][i] = c1 * (k * w[k - 1][i - 1] - c5 * w[k][i - 1]) / c2;
        w[0][i] = -c1 * c5 * w[0][i - 1] / c2;
      }
      for (int k = mn; k >= 1; --k) w[k][j] = (c4 * w[k][j] - k * w[k - 1][j]) / c3;
      w[0][j] = c4 * w[0][j] / c3;
    }
    c1 = c2;
  }
  return w;
}

void validate(const Eigen::VectorXd& t, const Eigen::Matrix3Xd& p) {
  if (t.size() != p.cols())
    throw std::invalid_argument("hand path: " + std::to_string(t.size()) + " times but " +
                                std::to_string(p.cols()) + " positions, expected equal counts");
  if (t.size() < HandPath::kMinSamples)
    throw std::invalid_argument(
        "hand path: " + std::to_string(t.size()) + " samples, expected at least " +
        std::to_string(HandPath::kMinSamples) + " (the jerk needs 4 samples)");
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t(i)) || !p.col(i).allFinite())
      throw std::invalid_argument("hand path: sample " + std::to_string(i) +
                                  " is not finite, expected finite t, x, y, z");
    if (i > 0 && !(t(i) > t(i - 1)))
      throw std::invalid_argument("hand path: sample " + std::to_string(i) +
                                  " has t = " + std::to_string(t(i)) + " s, not after sample " +
                                  std::to_string(i - 1) + " at " + std::to_string(t(i - 1)) +
                                  " s; expected strictly increasing times");
  }
}

}  // namespace

HandPath::HandPath(Eigen::VectorXd t_s, Eigen::Matrix3Xd p_W)
    : t_(std::move(t_s)), p_(std::move(p_W)) {
  validate(t_, p_);
  const Eigen::Index n = t_.size();
  const Eigen::Index width = std::min(n, kStencilSize);
  v_.resize(3, n);
  a_.resize(3, n);
  j_.resize(3, n);
  std::array<double, kStencilSize> dt{};
  for (Eigen::Index i = 0; i < n; ++i) {
    // Centred stencil, shifted inwards at the ends.
    const Eigen::Index first = std::clamp<Eigen::Index>(i - width / 2, 0, n - width);
    // Times and positions relative to sample i keep the weights and sums well scaled.
    for (Eigen::Index k = 0; k < width; ++k) dt[k] = t_(first + k) - t_(i);
    const Weights w = fornberg_weights(dt.data(), static_cast<int>(width), 0.0);
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), a = v, j = v;
    for (Eigen::Index k = 0; k < width; ++k) {
      const Eigen::Vector3d dp = p_.col(first + k) - p_.col(i);
      v += w[1][k] * dp;
      a += w[2][k] * dp;
      j += w[3][k] * dp;
    }
    v_.col(i) = v;
    a_.col(i) = a;
    j_.col(i) = j;
  }
}

Eigen::VectorXd HandPath::speed() const { return v_.colwise().norm().transpose(); }

bool HandPath::uniformly_sampled(double rel_tol) const {
  const double mean_step = duration() / static_cast<double>(size() - 1);
  for (Eigen::Index i = 1; i < size(); ++i)
    if (std::abs(t_(i) - t_(i - 1) - mean_step) > rel_tol * mean_step) return false;
  return true;
}

double trapezoid(const Eigen::VectorXd& t, const Eigen::VectorXd& y) {
  double sum = 0.0;
  for (Eigen::Index i = 1; i < t.size(); ++i) sum += 0.5 * (t(i) - t(i - 1)) * (y(i) + y(i - 1));
  return sum;
}

}  // namespace hump
