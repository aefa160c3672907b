// Closed-form phases and the timing law: the composite movement is evaluated at every
// sample of every bounce-posture NLP iteration, the timing once per phase.
#include <benchmark/benchmark.h>

#include <numbers>

#include "hump/trajectory/phase.hpp"
#include "hump/trajectory/timing.hpp"

namespace {

constexpr int kDof = 11;  // ARoS: 7 arm joints + 4 hand joints
constexpr double kDeg = std::numbers::pi / 180.0;

hump::Phase make_transport() {
  const Eigen::VectorXd q0 = Eigen::VectorXd::LinSpaced(kDof, -0.8, 0.6);
  const Eigen::VectorXd q1 = Eigen::VectorXd::LinSpaced(kDof, 0.4, -0.3);
  const Eigen::VectorXd qb = Eigen::VectorXd::LinSpaced(kDof, 0.9, 0.2);
  const Eigen::VectorXd w1 = Eigen::VectorXd::Constant(kDof, 0.05);
  return hump::Phase::composite(hump::JointState::at_rest(q0),
                                {q1, w1, Eigen::VectorXd::Zero(kDof)}, hump::Bounce{qb, 0.5}, 2.0);
}

void BM_CompositeEvaluate1000(benchmark::State& state) {
  const hump::Phase phase = make_transport();
  hump::JointSample sample;
  phase.evaluate(0.0, sample);  // size the workspace once
  const double dt = phase.duration() / 999.0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      phase.evaluate(i * dt, sample);
      benchmark::DoNotOptimize(sample.qddd.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_CompositeEvaluate1000);

void BM_TimingComposite(benchmark::State& state) {
  const hump::Phase phase = make_transport();
  hump::TimingOptions o;
  o.q_min = Eigen::VectorXd::Constant(kDof, -2.0);
  o.q_max = Eigen::VectorXd::Constant(kDof, 2.0);
  o.lambda = Eigen::VectorXd::Constant(kDof, 0.2);
  o.omega_max = Eigen::VectorXd::Constant(kDof, 50 * kDeg);
  o.alpha_max = Eigen::VectorXd::Constant(kDof, 10 * kDeg);
  hump::TimingResult r;
  for (auto _ : state) {
    r = hump::compute_timing(phase, o);
    benchmark::DoNotOptimize(r.time_step);
  }
  state.counters["steps"] = r.steps;
  state.counters["rounds"] = r.rounds;
  state.counters["T_final_s"] = r.final_duration;
}
BENCHMARK(BM_TimingComposite);

}  // namespace
