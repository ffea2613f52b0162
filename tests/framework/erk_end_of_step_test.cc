// ARKODE ERK without its end-of-step evaluation of f where a restart follows
// (sundials::Problem::restarts_after_step): the same bits, fewer evaluations.

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagram_builder.h"
#include "leaf_system.h"
#include "mass_spring_damper.h"
#include "ode_integrator.h"
#include "primitives/gain.h"
#include "primitives/vector_log_sink.h"
#include "primitives/zero_order_hold.h"
#include "simulator.h"

namespace slung {
namespace {

using sundials::OdeIntegrator;
using sundials::Problem;
using sundials::StepOutcome;

// ẋ = v, v̇ = −x + u, with u held piecewise constant by the caller.
Problem ForcedOscillator(const double* u, int* rhs_calls) {
  Problem problem;
  problem.num_states = 2;
  problem.rhs = [u, rhs_calls](double, const double* x, double* xdot) {
    ++*rhs_calls;
    xdot[0] = x[1];
    xdot[1] = -x[0] + *u;
    return 0;
  };
  return problem;
}

std::unique_ptr<OdeIntegrator> Erk(double max_step_s) {
  sundials::Options options;
  options.method = sundials::Method::kArkodeErk;
  options.relative_tolerance = 1e-8;
  options.absolute_tolerance = 1e-10;
  options.max_step_size_s = max_step_s;
  return OdeIntegrator::Create(options);
}

struct LoopRun {
  std::vector<double> states;  // x, v at every period's end
  std::vector<double> root_times_s;
  sundials::Statistics statistics;
  int rhs_calls = 0;
};

// A sampled loop: u = −0.5 x at every 2 ms sample, restart, one or more
// one-step advances to the next sample. With `promise` the caller declares
// the restarts; `root_level` adds the root function x − level.
LoopRun SampledLoop(bool promise, double root_level, int periods) {
  LoopRun run;
  double u = 0.0;
  Problem problem = ForcedOscillator(&u, &run.rhs_calls);
  if (promise) problem.restarts_after_step = [](double) { return true; };
  if (!std::isnan(root_level)) {
    problem.num_roots = 1;
    problem.roots = [root_level](double, const double* x, double* g) {
      g[0] = x[0] - root_level;
      return 0;
    };
  }
  auto integrator = Erk(0.002);
  std::array<double, 2> x{1.0, 0.0};
  double t = 0.0;
  integrator->Reset(problem, t, x.data());
  for (int k = 1; k <= periods; ++k) {
    const double t_stop = 0.002 * k;
    while (t < t_stop) {
      const StepOutcome outcome = integrator->Advance(t_stop, true, &t, x.data());
      EXPECT_NE(outcome, StepOutcome::kFailure) << integrator->last_error().message;
      if (outcome == StepOutcome::kRootFound) run.root_times_s.push_back(t);
      integrator->Reinitialize(t, x.data());
    }
    u = -0.5 * x[0];
    integrator->Reinitialize(t, x.data());
    run.states.insert(run.states.end(), x.begin(), x.end());
  }
  run.statistics = integrator->statistics();
  return run;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Every step is followed by a restart, so every end-of-step evaluation is
// skipped; the states are bitwise those of the run that evaluates them, and
// the closed loop ẍ = −1.5 x (sampled) still oscillates at ω ≈ √1.5.
TEST(ErkEndOfStepRhsTest, SkippedBeforeEveryRestartWithTheSameBits) {
  const int periods = 1000;  // 2 s
  const LoopRun with = SampledLoop(true, NAN, periods);
  const LoopRun without = SampledLoop(false, NAN, periods);
  EXPECT_TRUE(SameBits(with.states, without.states));
  EXPECT_EQ(with.statistics.steps, without.statistics.steps);
  EXPECT_EQ(with.statistics.rhs_evaluations_skipped, with.statistics.steps);
  EXPECT_EQ(without.statistics.rhs_evaluations_skipped, 0);
  EXPECT_EQ(with.statistics.rhs_evaluations + with.statistics.steps,
            without.statistics.rhs_evaluations);
  // The reported count is the number of calls made.
  EXPECT_EQ(with.statistics.rhs_evaluations, with.rhs_calls);
  EXPECT_EQ(without.statistics.rhs_evaluations, without.rhs_calls);
  // Physics: the sampled loop is close to x = cos(√1.5 t) (hold delay: 1e-3).
  const double t_end = 0.002 * periods;
  EXPECT_NEAR(with.states[2 * periods - 2], std::cos(std::sqrt(1.5) * t_end), 2e-3);
}

// A root inside a step is searched with the interpolant's end-of-step
// derivative: that step evaluates it, and the root time is bitwise that of
// the run that always evaluates (x = cos t crosses 0.5 near π/3 ≈ 1.047 s
// before the loop's feedback is felt much; checked to the loop's solution).
TEST(ErkEndOfStepRhsTest, StepWithARootSignChangeKeepsItsEvaluation) {
  const int periods = 600;  // 1.2 s
  const LoopRun with = SampledLoop(true, 0.5, periods);
  const LoopRun without = SampledLoop(false, 0.5, periods);
  ASSERT_EQ(with.root_times_s.size(), 1u);
  ASSERT_EQ(without.root_times_s.size(), 1u);
  EXPECT_TRUE(SameBits(with.root_times_s, without.root_times_s));
  EXPECT_TRUE(SameBits(with.states, without.states));
  // x(t) = cos(√1.5 t) crosses 0.5 at t = (π/3)/√1.5 = 0.855 s (hold delay ~1e-3 s).
  EXPECT_NEAR(with.root_times_s[0], (M_PI / 3.0) / std::sqrt(1.5), 2e-3);
  // Only the step holding the root evaluates f at its end (g at the located
  // root is not exactly 0, so the step after the restart there skips again).
  EXPECT_EQ(with.statistics.rhs_evaluations_skipped, with.statistics.steps - 1);
}

// The promise is checked: advancing again without the restart would start
// the next step from a stale f.
TEST(ErkEndOfStepRhsTest, AdvancingWithoutThePromisedRestartThrows) {
  double u = 0.0;
  int calls = 0;
  Problem problem = ForcedOscillator(&u, &calls);
  problem.restarts_after_step = [](double t) { return t >= 0.002; };
  auto integrator = Erk(0.002);
  std::array<double, 2> x{1.0, 0.0};
  double t = 0.0;
  integrator->Reset(problem, t, x.data());
  // The first steps are short (ERK's initial step estimate) and not followed
  // by a restart; the one that reaches t = 2 ms is.
  while (integrator->Advance(0.002, true, &t, x.data()) == StepOutcome::kStepTaken) {
  }
  ASSERT_EQ(t, 0.002);
  EXPECT_EQ(integrator->statistics().rhs_evaluations_skipped, 1);
  EXPECT_THAT([&] { integrator->Advance(0.004, true, &t, x.data()); },
              ::testing::ThrowsMessage<std::logic_error>(
                  ::testing::HasSubstr("call Reset or Reinitialize first")));
  integrator->Reinitialize(t, x.data());
  EXPECT_EQ(integrator->Advance(0.004, true, &t, x.data()), StepOutcome::kReachedStopTime);
}

// The Simulator promises a restart at a discrete update and at the boundary,
// not at a publish: a 10 ms PD loop through a ZOH, logged every 3 ms, with
// 2.5 ms steps. Only the steps that end on an update skip the evaluation, and
// the loop decays as its exact discretization says (|x| < 0.5 after 5 s).
TEST(ErkEndOfStepRhsTest, SimulatorSkipsOnlyBeforeARestart) {
  const test_systems::SampledPdLoop loop = test_systems::BuildSampledPdLoop(0.01, 0.003);
  const Diagram* diagram = loop.diagram.get();
  const auto& plant = *loop.plant;
  SimulatorConfig config;
  config.integration_scheme = "arkode_erk";
  config.accuracy = 1e-10;
  config.max_step_size = 0.0025;
  Simulator simulator(*diagram, config);
  ASSERT_TRUE(simulator.AdvanceTo(5.0).succeeded());
  const SimulatorStatistics& s = simulator.statistics();
  EXPECT_EQ(s.discrete_updates, 501);  // t = 0, 0.01, ..., 5
  EXPECT_EQ(s.rhs_evaluations_skipped, 500);  // the steps ending at 0.01, ..., 5
  EXPECT_GT(s.steps, 1500);  // steps ending at publishes and inside periods evaluate
  const Eigen::VectorXd& x = diagram->GetSubsystemContext(plant, simulator.get_context())
                                 .get_continuous_state();
  EXPECT_LT(x.norm(), 0.5);
}

}  // namespace
}  // namespace slung
