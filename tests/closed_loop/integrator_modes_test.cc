// The fixed-step mode and the continuous inner loop against the adaptive
// reference, on the Sec. V closed loop (Kane plant).

#include <cstdio>

#include <gtest/gtest.h>

#include "scenario_runner.h"

namespace slung::experiments::testing {
namespace {

constexpr double kFinal_s = 5.0;  // through the first segment's acceleration

ClosedLoopRun Sec5(std::vector<std::string> sets) {
  sets.push_back("plant=kane");
  sets.push_back("t_final_s=" + std::to_string(kFinal_s));
  const ClosedLoopRun run = RunClosedLoop(Config("sec5", sets), 0.01);
  EXPECT_TRUE(run.status.succeeded()) << run.status.ToString();
  return run;
}

// max_k |e_p(t_k) − e_p,ref(t_k)|: the controller samples the payload
// position every 10 ms, so this is the payload deviation at those instants.
double Deviation_m(const ClosedLoopRun& a, const ClosedLoopRun& b) {
  EXPECT_EQ(a.t_s.size(), b.t_s.size());
  double d = 0.0;
  for (size_t k = 0; k < std::min(a.e_p_m.size(), b.e_p_m.size()); ++k) {
    d = std::max(d, (a.e_p_m[k] - b.e_p_m[k]).norm());
  }
  return d;
}

// One RK4-class ERK step per 2 ms inner-loop period (simulator.use_error_control
// = false) stays within 1e-7 m of the adaptive run at accuracy 1e-12, and
// halving the step cuts the error by at least 2^3 (the method is 4th order).
TEST(IntegratorModes, FixedStepConvergesToTheAdaptiveReference) {
  const ClosedLoopRun reference = Sec5({"simulator.accuracy=1e-12"});
  const ClosedLoopRun h2 = Sec5({"simulator.use_error_control=false"});
  const ClosedLoopRun h1 =
      Sec5({"simulator.use_error_control=false", "simulator.max_step_size=0.001"});
  const double e2 = Deviation_m(h2, reference), e1 = Deviation_m(h1, reference);
  std::printf("fixed step 2 ms: %.3e m, 1 ms: %.3e m, ratio %.1f\n", e2, e1, e2 / e1);
  EXPECT_LT(e2, 1e-7);
  EXPECT_GT(e2, 1e-13);  // above the reference's own error: the ratio measures truncation
  EXPECT_GT(e2 / e1, 8.0);
}

// The continuous inner loop is a different model (no 2 ms hold): over the
// first 5 s it stays within 1 cm of the 500 Hz discrete loop, and its own
// integration error at the default accuracy is far below that difference.
TEST(IntegratorModes, ContinuousInnerLoopStaysCloseToTheDiscreteLoop) {
  const ClosedLoopRun discrete = Sec5({});
  const ClosedLoopRun continuous = Sec5({"attitude.continuous=true"});
  const ClosedLoopRun reference = Sec5({"attitude.continuous=true", "simulator.accuracy=1e-12"});
  const double model = Deviation_m(continuous, discrete);
  const double integration = Deviation_m(continuous, reference);
  std::printf("continuous vs discrete: %.3e m; continuous vs its reference: %.3e m\n", model,
              integration);
  EXPECT_LT(model, 0.01);
  EXPECT_GT(model, 1e-6);  // the hold matters: they are different models
  EXPECT_LT(integration, 1e-3 * model);
}

}  // namespace
}  // namespace slung::experiments::testing
