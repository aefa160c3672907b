// Barrett closure equation: the published check values, round trips and range errors.
#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "hump/robot/aros.hpp"
#include "hump/robot/hand.hpp"

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(BarrettClosure, PublishedCheckValues) {
  const BarrettHand hand = make_aros(ArmSide::kRight).hand;
  // aros.md: d_obj = 90 mm gives θ ≈ 58.3°, 108 mm gives θ ≈ 53.4°.
  EXPECT_NEAR(barrett_closure_angle(hand, 0.090, 140 * kDeg) / kDeg, 58.3, 0.05);
  EXPECT_NEAR(barrett_closure_angle(hand, 0.108, 140 * kDeg) / kDeg, 53.4, 0.05);
}

TEST(BarrettClosure, RoundTripAndMonotone) {
  const BarrettHand hand = make_aros(ArmSide::kRight).hand;
  double previous = -1.0;
  for (double width = 0.20; width >= 0.03; width -= 0.005) {
    const double theta = barrett_closure_angle(hand, width, 140 * kDeg);
    EXPECT_NEAR(barrett_grip_width(hand, theta), width, 1e-12);
    EXPECT_GT(theta, previous) << "narrower objects need more flexion";
    previous = theta;
  }
}

TEST(BarrettClosure, PalmDistanceAtKnownAngle) {
  const BarrettHand h = make_aros(ArmSide::kRight).hand;
  const double t = 58.3 * kDeg, b = 4.0 * t / 3.0 + h.phi2 + h.phi3;
  EXPECT_NEAR(barrett_palm_distance(h, t),
              h.A3 * std::sin(b) + h.D3 * std::cos(b) + h.A2 * std::sin(t + h.phi2), 1e-15);
}

TEST(BarrettClosure, WidthOutsideTheGripRangeThrows) {
  const BarrettHand hand = make_aros(ArmSide::kRight).hand;
  EXPECT_THROW(barrett_closure_angle(hand, 0.5, 140 * kDeg), std::domain_error);
  EXPECT_THROW(barrett_closure_angle(hand, -0.01, 140 * kDeg), std::domain_error);
}

}  // namespace
}  // namespace hump
