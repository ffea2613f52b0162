// Google Benchmark: cost of one right-hand-side evaluation (ẋ = f(x, u)) of
// each plant for N = 3 … 48 quadrotors, at a swinging, non-equilibrium state.
// Run: build/bin/slung_benchmark  (see docs/performance.md).

#include <random>

#include <benchmark/benchmark.h>

#include "plant_factory.h"

namespace {

using slung::experiments::MakePlant;
using slung::experiments::RingDescription;

void RunRhs(benchmark::State& bench, const std::string& kind) {
  const int n = static_cast<int>(bench.range(0));
  const auto plant = MakePlant(kind, RingDescription(n));
  auto context = plant->CreateDefaultContext();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  slung::plant::SlungLoadState s = slung::plant::SlungLoadState::AtRest(n);
  s.p_IP_I_m = {1.0, 2.0, -10.0};
  s.w_IP_P_radps = {u(rng), u(rng), u(rng)};
  for (int j = 0; j < n; ++j) {
    s.cable_tip_I_m[j] = {u(rng), u(rng)};
    s.cable_tip_velocity_I_mps[j] = {u(rng), u(rng)};
  }
  plant->SetState(context.get(), s);
  const auto& d = plant->description();
  Eigen::VectorXd thrust(n);
  for (int j = 0; j < n; ++j) thrust(j) = d.HoverThrust(j);
  plant->GetInputPort("thrust").FixValue(context.get(), thrust);
  plant->GetInputPort("torque").FixValue(context.get(), Eigen::VectorXd::Zero(3 * n));
  plant->GetInputPort("disturbance_payload_force").FixValue(context.get(), Eigen::VectorXd::Zero(3));
  plant->GetInputPort("disturbance_payload_torque").FixValue(context.get(), Eigen::VectorXd::Zero(3));
  plant->GetInputPort("disturbance_quad_force").FixValue(context.get(), Eigen::VectorXd::Zero(3 * n));
  // Alternate between two nearby states so that neither the output cache nor
  // Simbody's own realization cache can answer from a previous evaluation.
  const Eigen::VectorXd x_a = context->get_continuous_state();
  Eigen::VectorXd x_b = x_a;
  for (Eigen::Index i = 0; i < x_b.size(); ++i) x_b(i) += 1e-7 * (1 + i % 3);
  Eigen::VectorXd xdot;
  bool flip = false;
  for (auto _ : bench) {
    context->get_mutable_continuous_state() = (flip = !flip) ? x_b : x_a;
    plant->CalcTimeDerivatives(*context, &xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
  bench.counters["quads"] = n;
  bench.counters["states"] = static_cast<double>(plant->num_continuous_states());
}

void BM_SimbodyRhs(benchmark::State& bench) { RunRhs(bench, "simbody"); }
void BM_KaneRhs(benchmark::State& bench) { RunRhs(bench, "kane"); }
void BM_SimbodyTreeRhs(benchmark::State& bench) { RunRhs(bench, "simbody-tree"); }

BENCHMARK(BM_SimbodyRhs)->Arg(3)->Arg(6)->Arg(12)->Arg(24)->Arg(48)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KaneRhs)->Arg(3)->Arg(6)->Arg(12)->Arg(24)->Arg(48)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimbodyTreeRhs)->Arg(3)->Arg(6)->Arg(12)->Arg(24)->Arg(48)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
