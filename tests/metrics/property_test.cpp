// Randomised properties of the measures, seeded. HUMP_PROPERTY_CASES (default 200) sets the
// number of cases per property, HUMP_PROPERTY_SEED (default 20240611) the seed; a failure
// prints the case index and the seed so it can be replayed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hump/io/csv.hpp"
#include "hump/metrics/measures.hpp"
#include "../support/property_env.hpp"
#include "synthetic_paths.hpp"

namespace hump {
namespace {

const int kCases = test::property_cases(200);
const auto kSeed = static_cast<std::uint64_t>(test::property_seed());

class Random {
 public:
  explicit Random(std::uint64_t salt) : engine_(kSeed ^ (salt * 0x9E3779B97F4A7C15ull)) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(engine_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(engine_); }
  Eigen::Vector3d direction() {
    std::normal_distribution<> n;
    return Eigen::Vector3d(n(engine_), n(engine_), n(engine_)).normalized();
  }
  Eigen::Isometry3d rigid_motion() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.rotate(Eigen::AngleAxisd(uniform(0.0, 3.14), direction()));
    X.translation() = uniform(0.0, 1.0) * direction();
    return X;
  }

 private:
  std::mt19937_64 engine_;
};

#define CASE_INFO(i) "case " << (i) << ", seed " << kSeed

// 1–3 overlapping or separate minimum-jerk sub-movements with random directions.
HandPath random_reach(Random& rng) {
  std::vector<test::SubMovement> parts;
  double end = 0.0;
  const int count = rng.integer(1, 3);
  for (int k = 0; k < count; ++k) {
    test::SubMovement s;
    s.onset = k == 0 ? 0.0 : rng.uniform(0.0, end);
    s.duration = rng.uniform(0.3, 1.2);
    s.displacement = rng.uniform(0.05, 0.4) * rng.direction();
    end = std::max(end, s.onset + s.duration);
    parts.push_back(s);
  }
  return test::sub_movements(parts, test::uniform_times(end, rng.uniform(200.0, 1000.0)));
}

TEST(MeasureProperties, InvariantUnderRigidMotionScalingAndTimeScaling) {
  for (int i = 0; i < kCases; ++i) {
    Random rng(static_cast<std::uint64_t>(i) + 1);
    const HandPath path = random_reach(rng);
    const double scale = std::exp(rng.uniform(std::log(0.05), std::log(5.0)));
    const double time_scale = std::exp(rng.uniform(std::log(0.3), std::log(3.0)));
    const Eigen::Isometry3d X = rng.rigid_motion();
    const HandPath moved = test::transformed(path, X, scale, 1.0);
    const HandPath stretched = test::transformed(path, X, scale, time_scale);
    const Measures m = measure(path), mm = measure(moved), ms = measure(stretched);
    constexpr double kRel = 1e-5;
    // Dimensionless measures: unchanged by all three.
    for (const Measures* other : {&mm, &ms}) {
      ASSERT_NEAR(other->njs, m.njs, kRel * m.njs) << CASE_INFO(i);
      ASSERT_NEAR(other->njs_chord, m.njs_chord, kRel * m.njs_chord) << CASE_INFO(i);
      ASSERT_NEAR(other->ldlj, m.ldlj, 1e-5) << CASE_INFO(i);
      ASSERT_EQ(other->nmu, m.nmu) << CASE_INFO(i);
    }
    // SPARC's cut-offs are in Hz, so it is only invariant in space.
    ASSERT_NEAR(mm.sparc, m.sparc, 1e-6) << CASE_INFO(i);
    // Dimensional ones scale with their units.
    ASSERT_NEAR(ms.duration, time_scale * m.duration, 1e-12 * ms.duration) << CASE_INFO(i);
    ASSERT_NEAR(ms.path_length, scale * m.path_length, 1e-9 * ms.path_length) << CASE_INFO(i);
    ASSERT_NEAR(ms.peak_speed, scale / time_scale * m.peak_speed, 1e-6 * ms.peak_speed)
        << CASE_INFO(i);
  }
}

TEST(MeasureProperties, MinimumJerkReachOnJitteredTimes) {
  for (int i = 0; i < kCases; ++i) {
    Random rng(static_cast<std::uint64_t>(i) + 100000);
    const double T = rng.uniform(0.4, 3.0), rate = rng.uniform(300.0, 2000.0);
    const Eigen::Vector3d start = rng.uniform(0.0, 1.0) * rng.direction();
    const Eigen::Vector3d goal = start + rng.uniform(0.02, 0.8) * rng.direction();
    // Times jittered by up to ±30 % of a step: the stencils must cope with uneven spacing.
    Eigen::VectorXd t = test::uniform_times(T, rate);
    const double step = T / static_cast<double>(t.size() - 1);
    for (Eigen::Index k = 1; k + 1 < t.size(); ++k) t(k) += rng.uniform(-0.3, 0.3) * step;
    Eigen::Matrix3Xd p(3, t.size());
    for (Eigen::Index k = 0; k < t.size(); ++k)
      p.col(k) = start + test::min_jerk(t(k) / T) * (goal - start);
    const HandPath path(t, p);
    ASSERT_NEAR(njs(path), std::sqrt(360.0), 0.05) << CASE_INFO(i);
    ASSERT_NEAR(njs_chord(path), std::sqrt(360.0), 0.05) << CASE_INFO(i);
    ASSERT_NEAR(ldlj(path), -std::log(204.8), 0.02) << CASE_INFO(i);
    ASSERT_EQ(nmu(path), 1) << CASE_INFO(i);
  }
}

TEST(MeasureProperties, SeparatedSubMovementsCountOneUnitEach) {
  int checked = 0;
  for (int i = 0; i < kCases; ++i) {
    Random rng(static_cast<std::uint64_t>(i) + 200000);
    const int count = rng.integer(1, 4);
    std::vector<test::SubMovement> parts;
    double onset = 0.0;
    for (int k = 0; k < count; ++k) {
      test::SubMovement s;
      s.onset = onset;
      s.duration = rng.uniform(0.2, 0.8);
      s.displacement = rng.uniform(0.05, 0.3) * rng.direction();
      onset += s.duration + rng.uniform(0.05, 0.3);  // a pause: the hand stops
      parts.push_back(s);
    }
    // Each unit must rise above 10 % of the fastest one: keep peak speeds within a factor 5.
    double fastest = 0.0, slowest = 1e9;
    for (const auto& s : parts) {
      const double peak = 1.875 * s.displacement.norm() / s.duration;
      fastest = std::max(fastest, peak);
      slowest = std::min(slowest, peak);
    }
    if (slowest < 0.2 * fastest) continue;
    const HandPath path = test::sub_movements(parts, test::uniform_times(onset, 500.0));
    ASSERT_EQ(nmu(path), count) << CASE_INFO(i);
    ++checked;
  }
  EXPECT_GE(checked, kCases / 3) << "too few usable cases";
}

TEST(MeasureProperties, CsvRoundTripIsExact) {
  for (int i = 0; i < std::min(kCases, 50); ++i) {
    Random rng(static_cast<std::uint64_t>(i) + 300000);
    const HandPath path = test::transformed(random_reach(rng), rng.rigid_motion(), 1.0, 1.0);
    std::stringstream io;
    write_hand_path_csv(io, path);
    const HandPath back = read_hand_path_csv(io, "roundtrip.csv");
    ASSERT_TRUE(back.t() == path.t()) << CASE_INFO(i);
    ASSERT_TRUE(back.position() == path.position()) << CASE_INFO(i);
  }
}

}  // namespace
}  // namespace hump
