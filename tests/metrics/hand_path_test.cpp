// HandPath: validation messages and the accuracy of its finite-difference derivatives.
#include "hump/metrics/hand_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hump {
namespace {

// Message of the std::invalid_argument thrown by HandPath(t, p), or "" if none.
std::string construction_error(const Eigen::VectorXd& t, const Eigen::Matrix3Xd& p) {
  try {
    HandPath path(t, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HandPathValidation, RejectsTooFewSamples) {
  EXPECT_NE(construction_error(Eigen::VectorXd::LinSpaced(3, 0, 1), Eigen::Matrix3Xd::Zero(3, 3))
                .find("at least 4"),
            std::string::npos);
  EXPECT_EQ(construction_error(Eigen::VectorXd::LinSpaced(4, 0, 1), Eigen::Matrix3Xd::Zero(3, 4)),
            "");
}

TEST(HandPathValidation, RejectsSizeMismatch) {
  EXPECT_NE(construction_error(Eigen::VectorXd::LinSpaced(5, 0, 1), Eigen::Matrix3Xd::Zero(3, 6))
                .find("5 times but 6 positions"),
            std::string::npos);
}

TEST(HandPathValidation, NamesTheNonIncreasingSample) {
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(8, 0, 1);
  t(5) = t(4);
  const std::string message = construction_error(t, Eigen::Matrix3Xd::Zero(3, 8));
  EXPECT_NE(message.find("sample 5"), std::string::npos) << message;
  EXPECT_NE(message.find("strictly increasing"), std::string::npos) << message;
}

TEST(HandPathValidation, NamesTheNonFiniteSample) {
  Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Zero(3, 8);
  p(1, 6) = std::numeric_limits<double>::infinity();
  const std::string message = construction_error(Eigen::VectorXd::LinSpaced(8, 0, 1), p);
  EXPECT_NE(message.find("sample 6"), std::string::npos) << message;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(8, 0, 1);
  t(2) = std::nan("");
  EXPECT_NE(construction_error(t, Eigen::Matrix3Xd::Zero(3, 8)).find("sample 2"),
            std::string::npos);
}

// Degree-6 polynomial per axis: the 7-point stencil differentiates it exactly.
struct Polynomial {
  Eigen::Matrix<double, 3, 7> c;  // c(k, m): coefficient of t^m on axis k
  Eigen::Vector3d derivative(double t, int order) const {
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int m = order; m < 7; ++m) {
      double factor = 1.0;
      for (int q = 0; q < order; ++q) factor *= m - q;
      out += c.col(m) * factor * std::pow(t, m - order);
    }
    return out;
  }
};

void expect_exact_derivatives(const Eigen::VectorXd& t, const Polynomial& poly, double tol) {
  Eigen::Matrix3Xd p(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) p.col(i) = poly.derivative(t(i), 0);
  const HandPath path(t, p);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    ASSERT_LT((path.velocity().col(i) - poly.derivative(t(i), 1)).norm(), tol) << "sample " << i;
    ASSERT_LT((path.acceleration().col(i) - poly.derivative(t(i), 2)).norm(), tol)
        << "sample " << i;
    ASSERT_LT((path.jerk().col(i) - poly.derivative(t(i), 3)).norm(), tol) << "sample " << i;
  }
}

Polynomial sample_polynomial() {
  Polynomial poly;
  poly.c << 0.1, 0.5, -0.3, 0.2, 0.4, -0.6, 0.3,  //
      -0.2, 0.1, 0.7, -0.5, 0.3, 0.2, -0.4,       //
      0.3, -0.4, 0.2, 0.6, -0.7, 0.5, 0.1;
  return poly;
}

TEST(HandPathDerivatives, ExactForDegreeSixOnUniformTimes) {
  expect_exact_derivatives(Eigen::VectorXd::LinSpaced(41, 0.0, 1.0), sample_polynomial(), 1e-7);
}

TEST(HandPathDerivatives, ExactForDegreeSixOnNonUniformTimes) {
  Eigen::VectorXd t(30);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double u = static_cast<double>(i) / 29.0;
    t(i) = u + 0.01 * std::sin(17.0 * u);  // uneven but increasing
  }
  expect_exact_derivatives(t, sample_polynomial(), 1e-6);
}

TEST(HandPathDerivatives, FourSamplesDifferentiateACubic) {
  Polynomial cubic = sample_polynomial();
  cubic.c.rightCols<3>().setZero();
  expect_exact_derivatives((Eigen::VectorXd(4) << 0.0, 0.3, 0.5, 1.0).finished(), cubic, 1e-9);
}

TEST(HandPathDerivatives, SineConvergesAtHighOrder) {
  // Jerk of sin(2πt): error ∝ h^4 in the interior; halving h must cut it by > 8.
  auto max_jerk_error = [](int n) {
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
    Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Zero(3, n);
    const double w = 2.0 * std::numbers::pi;
    for (Eigen::Index i = 0; i < n; ++i) p(0, i) = std::sin(w * t(i));
    const HandPath path(t, p);
    double error = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      error = std::max(error, std::abs(path.jerk()(0, i) + w * w * w * std::cos(w * t(i))));
    return error;
  };
  const double coarse = max_jerk_error(51), fine = max_jerk_error(101);
  EXPECT_LT(fine, coarse / 8.0);
  EXPECT_LT(fine, 1e-2 * std::pow(2.0 * std::numbers::pi, 3));
}

TEST(Trapezoid, IntegratesLinearExactly) {
  const Eigen::VectorXd t = (Eigen::VectorXd(4) << 0.0, 0.1, 0.5, 2.0).finished();
  const Eigen::VectorXd y = 3.0 * t.array() + 1.0;
  EXPECT_NEAR(trapezoid(t, y), 1.5 * 4.0 + 2.0, 1e-12);
}

TEST(HandPath, UniformSamplingIsDetected) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  EXPECT_TRUE(HandPath(t, Eigen::Matrix3Xd::Zero(3, 11)).uniformly_sampled());
  Eigen::VectorXd uneven = t;
  uneven(3) += 0.01;
  EXPECT_FALSE(HandPath(uneven, Eigen::Matrix3Xd::Zero(3, 11)).uniformly_sampled());
}

}  // namespace
}  // namespace hump
