// The measures on the test vectors of human-likeness.md, and the rules behind them.
#include "hump/metrics/measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <random>
#include <vector>

#include "synthetic_paths.hpp"

namespace hump {
namespace {

using test::SubMovement;

const double kSqrt360 = std::sqrt(360.0);

// --- Minimum-jerk straight line --------------------------------------------------------------

// Reference: NJS √360 (±0.05 at 1 kHz), LDLJ −ln 204.8 = −5.322 (±0.02), SPARC −1.4058 at
// 100 Hz (±0.01) and ≈ −1.40 otherwise (±0.02), NMU 1. The row printed is docs/metrics.md's.
class MinimumJerkAtRate : public testing::TestWithParam<double> {};

TEST_P(MinimumJerkAtRate, MatchesReference) {
  const double rate = GetParam();
  const HandPath path = test::straight_min_jerk(1.0, rate);
  const Measures m = measure(path);
  std::printf("| min-jerk 1 s, %4.0f Hz | %.4f | %.4f | %d | %.4f | %.4f |\n", rate, m.njs,
              m.njs_chord, m.nmu, m.ldlj, m.sparc);
  EXPECT_NEAR(m.njs, kSqrt360, 0.05);
  // Straight path: both length conventions agree.
  EXPECT_NEAR(m.njs_chord, kSqrt360, 0.05);
  EXPECT_NEAR(m.path_length, 0.3, 1e-12);
  EXPECT_EQ(m.nmu, 1);
  EXPECT_NEAR(m.ldlj, -std::log(204.8), 0.02);
  if (rate == 100.0) {
    EXPECT_NEAR(m.sparc, -1.4058, 0.01);
  } else {
    EXPECT_NEAR(m.sparc, -1.40, 0.02);
  }
}

INSTANTIATE_TEST_SUITE_P(HumanLikeness, MinimumJerkAtRate, testing::Values(100.0, 500.0, 1000.0),
                         [](const testing::TestParamInfo<double>& rate) {
                           return std::to_string(std::lround(rate.param)) + "Hz";
                         });

TEST(MinimumJerk, SquaredJerkIntegralIs720DSquaredOverT5) {
  const double T = 0.8, D = 0.25;
  const HandPath path =
      test::straight_min_jerk(T, 1000.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, D, 0));
  EXPECT_NEAR(squared_jerk_integral(path) / (720.0 * D * D / std::pow(T, 5)), 1.0, 1e-3);
}

TEST(MinimumJerk, SparcOfNonUniformSamplingIsResampled) {
  // Times jittered by ±20 % of a step; SPARC resamples the speed on a uniform grid.
  const HandPath uniform = test::straight_min_jerk(1.0, 200.0);
  Eigen::VectorXd t = uniform.t();
  for (Eigen::Index i = 1; i + 1 < t.size(); ++i)
    t(i) += 0.001 * static_cast<double>((i * 7919) % 5 - 2);
  Eigen::Matrix3Xd p(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) p.col(i) << 0.3 * test::min_jerk(t(i)), 0, 0;
  const HandPath jittered(t, p);
  ASSERT_FALSE(jittered.uniformly_sampled());
  EXPECT_NEAR(sparc(jittered), sparc(uniform), 0.01);
  EXPECT_NEAR(njs(jittered), kSqrt360, 0.05);
}

TEST(MinimumJerk, BellShapedSpeedPeaksAtHalfTimeAt1point875TimesMean) {
  const double T = 1.2, D = 0.3;
  const HandPath path =
      test::straight_min_jerk(T, 500.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, D));
  const SpeedPeak peak = peak_speed(path);
  EXPECT_NEAR(peak.time, T / 2, 1e-12);
  EXPECT_NEAR(peak.speed / (D / T), 1.875, 1e-6);
  EXPECT_NEAR(path.duration(), T, 1e-12);
}

// --- Movement units --------------------------------------------------------------------------

TEST(MovementUnits, TwoSeparatedSubMovementsGiveTwo) {
  const HandPath path = test::sub_movements({{0.0, 0.5, {0.15, 0, 0}}, {0.8, 0.5, {0.10, 0.05, 0}}},
                                            test::uniform_times(1.3, 500.0));
  EXPECT_EQ(nmu(path), 2);
}

TEST(MovementUnits, StronglyOverlappingSubMovementsBlendIntoOne) {
  // 0.1 s apart out of 0.6 s: a single speed peak.
  const HandPath path = test::sub_movements({{0.0, 0.6, {0.15, 0, 0}}, {0.1, 0.6, {0.10, 0, 0}}},
                                            test::uniform_times(0.7, 500.0));
  EXPECT_EQ(nmu(path), 1);
}

TEST(MovementUnits, RuleCountsOnlyRisesAboveThreshold) {
  // Peak 1; rises 0→1 (1), 0.75→0.875 (0.125), 0.8125→0.875 (0.0625); all exact in binary.
  const Eigen::VectorXd speed =
      (Eigen::VectorXd(9) << 0.0, 0.5, 1.0, 0.75, 0.875, 0.8125, 0.875, 0.25, 0.0).finished();
  EXPECT_EQ(count_movement_units(speed, 0.10), 2);
  EXPECT_EQ(count_movement_units(speed, 0.20), 1);
  EXPECT_EQ(count_movement_units(speed, 0.05), 3);
  // A rise of exactly the threshold does not exceed it.
  EXPECT_EQ(count_movement_units(speed, 0.125), 1);
  EXPECT_EQ(count_movement_units(speed, 0.0625), 2);
  // The threshold is relative to the peak: scaling the profile changes nothing.
  EXPECT_EQ(count_movement_units(7.0 * speed, 0.10), 2);
}

TEST(MovementUnits, PlateausAndEndpointsAreExtrema) {
  // Rise, plateau, rise again (one unit: the plateau is not a minimum), end while rising.
  const Eigen::VectorXd rising =
      (Eigen::VectorXd(7) << 0.0, 0.4, 0.4, 0.4, 0.7, 0.7, 1.0).finished();
  EXPECT_EQ(count_movement_units(rising, 0.10), 1);
  // Starts at its peak and only slows down: no acceleration phase, no unit.
  const Eigen::VectorXd falling = (Eigen::VectorXd(4) << 1.0, 0.7, 0.2, 0.0).finished();
  EXPECT_EQ(count_movement_units(falling, 0.10), 0);
  EXPECT_EQ(count_movement_units(Eigen::VectorXd::Zero(5), 0.10), 0);
}

TEST(MovementUnits, ThresholdOutsideUnitIntervalThrows) {
  const Eigen::VectorXd speed = Eigen::VectorXd::LinSpaced(4, 0.0, 1.0);
  EXPECT_THROW(count_movement_units(speed, -0.1), std::invalid_argument);
  EXPECT_THROW(count_movement_units(speed, 1.5), std::invalid_argument);
  EXPECT_THROW(count_movement_units(speed, std::nan("")), std::invalid_argument);
}

// --- Invariances (deterministic examples; property_test.cpp randomises them) -----------------

TEST(Invariance, NjsUnchangedByRigidMotionAndTimeScaling) {
  const HandPath path = test::transport_lift(0.10);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  X.translation() << 0.4, -0.2, 0.9;
  const HandPath moved = test::transformed(path, X, 1.0, 1.0);
  EXPECT_NEAR(njs(moved), njs(path), 1e-6 * njs(path));
  EXPECT_NEAR(njs_chord(moved), njs_chord(path), 1e-6 * njs_chord(path));
  const HandPath slower = test::transformed(path, Eigen::Isometry3d::Identity(), 1.0, 2.5);
  EXPECT_NEAR(njs(slower), njs(path), 1e-6 * njs(path));
  EXPECT_NEAR(ldlj(slower), ldlj(path), 1e-6);
}

TEST(Invariance, NmuAndNjsOfAScaledPathUnchanged) {
  const HandPath path = test::transport_lift(0.14);
  const HandPath big = test::transformed(path, Eigen::Isometry3d::Identity(), 3.0, 1.0);
  const HandPath small = test::transformed(path, Eigen::Isometry3d::Identity(), 0.01, 1.0);
  EXPECT_EQ(nmu(big), nmu(path));
  EXPECT_EQ(nmu(small), nmu(path));
  EXPECT_NEAR(njs(big), njs(path), 1e-6 * njs(path));
  EXPECT_NEAR(sparc(big), sparc(path), 1e-9);
}

// --- Torsion ---------------------------------------------------------------------------------

TEST(Torsion, HelixHasConstantTorsion) {
  const double a = 0.10, c = 0.05;
  const HandPath path = test::helix(a, c, 2.0, 3.0, 200.0);
  const Eigen::VectorXd torsion = hand_torsion(path);
  const double expected = c / (a * a + c * c);  // 4 1/m
  for (Eigen::Index i = 0; i < torsion.size(); ++i)
    ASSERT_NEAR(torsion(i), expected, 1e-4 * expected) << "sample " << i;
}

TEST(Torsion, LeftHandedHelixHasNegativeTorsion) {
  const HandPath path = test::helix(0.10, -0.05, 2.0, 3.0, 200.0);
  const Eigen::VectorXd torsion = hand_torsion(path);
  EXPECT_NEAR(torsion(torsion.size() / 2), -4.0, 1e-4);
}

// Samples of a tilted copy of a planar path, so the plane is not a coordinate plane.
HandPath tilted(const HandPath& path) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, 1.0, -0.6).normalized()));
  X.translation() << 0.2, 0.1, -0.3;
  return test::transformed(path, X, 1.0, 1.0);
}

TEST(Torsion, TiltedTransportLiftIsPlanarAwayFromEndsAndApex) {
  const HandPath path = tilted(test::transport_lift(0.14));
  const Eigen::VectorXd torsion = hand_torsion(path);
  const double T = path.duration();
  int checked = 0;
  for (Eigen::Index i = 0; i < path.size(); ++i) {
    const double tau = path.t()(i) / T;
    // The ends (rest) and the apex τ = ½ (zero acceleration) are where torsion is undefined.
    if (tau < 0.1 || tau > 0.9 || std::abs(tau - 0.5) < 0.05) continue;
    ASSERT_TRUE(std::isfinite(torsion(i))) << "sample " << i;
    ASSERT_LT(std::abs(torsion(i)), 1e-4) << "sample " << i << " (1/m)";
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(Torsion, TiltedEllipseIsPlanarEverywhereButTheEnds) {
  // Half an ellipse traversed with a minimum-jerk time law.
  const Eigen::VectorXd t = test::uniform_times(1.0, 500.0);
  Eigen::Matrix3Xd p(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double phi = std::numbers::pi * test::min_jerk(t(i));
    p.col(i) << 0.2 * std::cos(phi), 0.08 * std::sin(phi), 0.0;
  }
  const HandPath path = tilted(HandPath(t, p));
  const Eigen::VectorXd torsion = hand_torsion(path);
  for (Eigen::Index i = 25; i + 25 < path.size(); ++i)
    ASSERT_LT(std::abs(torsion(i)), 1e-4) << "sample " << i;
}

TEST(Torsion, UndefinedOnAStraightLine) {
  const Eigen::VectorXd torsion = hand_torsion(tilted(test::straight_min_jerk(1.0, 200.0)));
  for (Eigen::Index i = 0; i < torsion.size(); ++i)
    EXPECT_TRUE(std::isnan(torsion(i))) << "sample " << i;
}

// --- Transport / lift decomposition ----------------------------------------------------------

TEST(Components, TransportLiftVectorDecomposes) {
  const double H = 0.14, T = 1.2;
  const HandPath path = tilted(test::transport_lift(H, T));
  const PathComponents c = transport_lift_components(path);
  const Eigen::Index n = path.size(), mid = (n - 1) / 2;
  EXPECT_NEAR(c.transport(0), 0.0, 1e-12);
  EXPECT_NEAR(c.transport(n - 1), 0.30, 1e-12);
  Eigen::Index top = 0;
  EXPECT_NEAR(c.lift.maxCoeff(&top), H, 1e-9);
  EXPECT_EQ(top, mid);
  EXPECT_NEAR(c.lift(0), 0.0, 1e-12);
  EXPECT_NEAR(c.lift(n - 1), 0.0, 1e-12);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double tau = path.t()(i) / T;
    const Eigen::Vector3d expected = test::transport_lift_point(path.t()(i), H, T, 0.30);
    ASSERT_NEAR(c.transport(i), expected.x(), 1e-12) << "sample " << i;
    ASSERT_NEAR(c.lift(i), expected.z(), 1e-12) << "sample " << i;
    // Transport speed 0.3/T · s'(τ); the lift rises in the first half, falls in the second.
    const double s_rate = 30 * tau * tau * (1 - tau) * (1 - tau);
    ASSERT_NEAR(c.transport_rate(i), 0.30 / T * s_rate, 1e-8) << "sample " << i;
    if (tau > 0.02 && tau < 0.48) {
      ASSERT_GT(c.lift_rate(i), 0.0) << "sample " << i;
    }
    if (tau > 0.52 && tau < 0.98) {
      ASSERT_LT(c.lift_rate(i), 0.0) << "sample " << i;
    }
    // For a path in a plane through the start→goal line, eq. 41 is the hand speed.
    ASSERT_NEAR(c.tangential_speed(i), path.velocity().col(i).norm(), 1e-9) << "sample " << i;
  }
}

TEST(Components, ClosedPathHasNoDirection) {
  const HandPath out_and_back = test::sub_movements(
      {{0.0, 0.5, {0.1, 0, 0}}, {0.5, 0.5, {-0.1, 0, 0}}}, test::uniform_times(1.0, 100.0));
  EXPECT_THROW(transport_lift_components(out_and_back), std::invalid_argument);
  EXPECT_TRUE(std::isnan(njs_chord(out_and_back)));
  EXPECT_TRUE(std::isfinite(njs(out_and_back)));
}

TEST(TransportLift, NjsConvergesToTheAnalyticValue) {
  // ∫|jerk|² = (720·0.3² + 2·720·H²·2⁵)/T⁵, so NJS(L = chord) = sqrt(360 + 256000 H²).
  // The lift's jerk jumps at the apex; the estimate converges as the sampling gets finer.
  const double H = 0.14, exact = std::sqrt(360.0 + 256000.0 * H * H);
  const double coarse = njs_chord(test::transport_lift(H, 1.2, 500.0));
  const double fine = njs_chord(test::transport_lift(H, 1.2, 5000.0));
  EXPECT_NEAR(coarse, exact, 0.005 * exact);
  EXPECT_NEAR(fine, exact, 0.0005 * exact);
  EXPECT_LT(std::abs(fine - exact), std::abs(coarse - exact));
}

// --- Synthetic table of human-likeness.md ----------------------------------------------------

struct TableRow {
  double height, path, njs_path, njs_chord, ldlj, sparc;
  int nmu;
};

// Reference values of human-likeness.md, given to 3 digits. Tolerances (docs/metrics.md):
// path ±0.001 m, NJS ±1 % (the lift's jerk jumps at the apex; how a scheme smooths it moves
// the last digit), LDLJ ±0.02, SPARC ±0.01, NMU exact.
const TableRow kTable[] = {
    {0.00, 0.300, 18.9, 18.9, -5.32, -1.40, 1},  {0.05, 0.326, 28.9, 31.5, -6.33, -1.56, 1},
    {0.10, 0.387, 41.6, 53.7, -7.40, -1.67, 1},  {0.14, 0.446, 49.0, 72.8, -7.79, -1.88, 2},
    {0.28, 0.686, 62.0, 142.0, -8.01, -2.12, 2},
};

void PrintTo(const TableRow& row, std::ostream* os) { *os << "H = " << row.height << " m"; }

class SyntheticTable : public testing::TestWithParam<TableRow> {};

TEST_P(SyntheticTable, MatchesReference) {
  const TableRow& ref = GetParam();
  const Measures m = measure(test::transport_lift(ref.height));
  std::printf("| %.2f | %.4f | %.2f | %.2f | %.3f | %.3f | %d |\n", ref.height, m.path_length,
              m.njs, m.njs_chord, m.ldlj, m.sparc, m.nmu);
  EXPECT_NEAR(m.path_length, ref.path, 0.001);
  EXPECT_NEAR(m.njs, ref.njs_path, 0.01 * ref.njs_path);
  EXPECT_NEAR(m.njs_chord, ref.njs_chord, 0.01 * ref.njs_chord);
  EXPECT_NEAR(m.ldlj, ref.ldlj, 0.02);
  EXPECT_NEAR(m.sparc, ref.sparc, 0.01);
  EXPECT_EQ(m.nmu, ref.nmu);
}

INSTANTIATE_TEST_SUITE_P(HumanLikeness, SyntheticTable, testing::ValuesIn(kTable),
                         [](const testing::TestParamInfo<TableRow>& row) {
                           return "H" + std::to_string(std::lround(row.param.height * 100)) + "cm";
                         });

}  // namespace
}  // namespace hump

namespace hump {
namespace {

// SPARC from its definition with a direct O(n²) DFT (no FFT library), for short profiles.
double sparc_by_direct_dft(const Eigen::VectorXd& speed, double rate, const SparcOptions& o) {
  int bits = 0;
  while ((Eigen::Index{1} << bits) < speed.size()) ++bits;
  const Eigen::Index n = Eigen::Index{1} << (bits + o.pad_level);
  std::vector<double> mag(static_cast<std::size_t>(n));
  double peak = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    std::complex<double> x = 0.0;
    for (Eigen::Index i = 0; i < speed.size(); ++i)
      x += speed(i) * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k * i) /
                                          static_cast<double>(n));
    mag[static_cast<std::size_t>(k)] = std::abs(x);
    peak = std::max(peak, std::abs(x));
  }
  const auto last_bin = std::min<Eigen::Index>(
      n - 1, static_cast<Eigen::Index>(std::floor(o.cutoff_hz / (rate / static_cast<double>(n)))));
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index k = 0; k <= last_bin; ++k)
    if (mag[static_cast<std::size_t>(k)] / peak >= o.amplitude_threshold) {
      if (first < 0) first = k;
      last = k;
    }
  if (first < 0 || last == first) return 0.0;
  double arc = 0.0;
  for (Eigen::Index k = first + 1; k <= last; ++k) {
    const auto at = static_cast<std::size_t>(k);
    const double dm = (mag[at] - mag[at - 1]) / peak;
    arc += std::hypot(1.0 / static_cast<double>(last - first), dm);
  }
  return -arc;
}

// The FFT path (half spectrum below Nyquist, full above; one plan reused per thread) against
// the definition: seeded random non-negative profiles, rates and cut-offs on both sides of
// Nyquist, called in an order that reuses and changes the FFT length.
TEST(Sparc, MatchesTheDefinitionByDirectDft) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < 60; ++c) {
    const int samples = 8 + static_cast<int>(56 * u(rng));
    Eigen::VectorXd speed(samples);
    for (int i = 0; i < samples; ++i)
      speed(i) = std::sin(std::numbers::pi * i / (samples - 1)) * (1.0 + 0.3 * u(rng));
    SparcOptions o;
    o.pad_level = c % 3;
    o.amplitude_threshold = 0.02 + 0.1 * u(rng);
    const double rate = 20.0 + 200.0 * u(rng);
    o.cutoff_hz = (c % 4 == 0 ? 0.99 : 0.05 + 0.4 * u(rng)) * rate;  // above Nyquist every 4th
    EXPECT_NEAR(sparc_of_speed(speed, rate, o), sparc_by_direct_dft(speed, rate, o), 1e-9)
        << "case " << c;
  }
}

}  // namespace
}  // namespace hump
