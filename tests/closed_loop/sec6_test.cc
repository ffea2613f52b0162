// The paper's Sec. VI flight tests, simulated (docs/equations.md §12): point
// stabilization after a position or payload-yaw step, with and without an
// unmodelled 200 g object on the payload.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "scenario_runner.h"

namespace slung::experiments::testing {
namespace {

constexpr double kStep_s = 10.0;
constexpr double kGravity_mps2 = 9.81;
constexpr double kLambdaT_per_s = 0.1;  // Table 2's lambda_T.

// A: the payload holds x_t until the step, then reaches the new x_t = [0.6,
// 0, -1] m without overshoot while its attitude stays level (the geometry is
// symmetric about the x-z plane, so the x step excites no rotation).
TEST(Sec6Test, PositionStepSettlesOnKane) {
  const ClosedLoopRun run = RunClosedLoop(Config("sec6-position", {"plant=\"kane\""}));
  ASSERT_TRUE(run.status.succeeded()) << run.status.ToString();
  auto e_p = [&](size_t k) { return run.e_p_m[k].norm(); };
  auto e_r = [&](size_t k) { return run.e_r[k].norm(); };
  EXPECT_LT(MaxOver(run, 0.0, kStep_s, e_p), 1e-6);
  // 0.1 s after the 0.9 m step the error is still the step.
  EXPECT_NEAR(run.e_p_m[SampleAt(run, kStep_s + 0.1)].x(), -0.9, 0.01);
  EXPECT_LT(MaxOver(run, kStep_s, 40.0, [&](size_t k) { return run.e_p_m[k].x(); }), 0.01);
  EXPECT_LT(MeanOver(run, 35.0, 40.0, e_p), 0.005);
  EXPECT_LT(MaxOver(run, 0.0, 40.0, e_r), 1e-3);
  for (double tension : run.min_tension_N) EXPECT_GT(tension, 0.0);
}

// B: the payload yaw follows the -20 -> +20 deg command step; the position stays at x_t.
TEST(Sec6Test, AttitudeStepSettlesOnKane) {
  const ClosedLoopRun run = RunClosedLoop(Config("sec6-attitude", {"plant=\"kane\""}));
  ASSERT_TRUE(run.status.succeeded()) << run.status.ToString();
  auto e_p = [&](size_t k) { return run.e_p_m[k].norm(); };
  auto e_r = [&](size_t k) { return run.e_r[k].norm(); };
  EXPECT_LT(MaxOver(run, 0.0, kStep_s, e_r), 1e-6);
  // e_r (Eq. 10) has norm sin(angle): sin(40 deg) right after the step.
  EXPECT_NEAR(MaxOver(run, kStep_s, 40.0, e_r), std::sin(40.0 * M_PI / 180.0), 0.005);
  // k_r,z = 0.15 gives a time constant of about 7 s: 30 s after the step
  // less than 1.2 deg remain.
  EXPECT_LT(MeanOver(run, 35.0, 40.0, e_r), 0.02);
  EXPECT_LT(MaxOver(run, 0.0, 40.0, e_p), 0.01);
}

// C: with 200 g the controller does not model, Delta_T_hat,z follows the
// UDE's first-order response to the object's weight (NED: +z),
// dm g (1 - exp(-lambda_T t)) since t = 0; the errors return to zero.
void CheckUncertain(const std::string& experiment, const std::string& plant) {
  const ClosedLoopRun run = RunClosedLoop(Config(experiment, {"plant=\"" + plant + "\""}));
  ASSERT_TRUE(run.status.succeeded()) << run.status.ToString();
  const double weight_N = 0.2 * kGravity_mps2;
  const double expected_z_N = MeanOver(run, 35.0, 40.0, [&](size_t k) {
    return weight_N * (1.0 - std::exp(-kLambdaT_per_s * run.t_s[k]));
  });
  const double dz = MeanOver(run, 35.0, 40.0, [&](size_t k) { return run.delta_T_hat_N[k].z(); });
  ::testing::Test::RecordProperty("delta_T_hat_z_N", std::to_string(dz));
  EXPECT_NEAR(dz, expected_z_N, 0.01 * weight_N);
  EXPECT_LT(MeanOver(run, 35.0, 40.0, [&](size_t k) { return run.delta_T_hat_N[k].head<2>().norm(); }),
            0.01);
  // Centred object: no torque to estimate.
  EXPECT_LT(MeanOver(run, 35.0, 40.0, [&](size_t k) { return run.delta_R_hat_Nm[k].norm(); }), 0.01);
  EXPECT_LT(MeanOver(run, 35.0, 40.0, [&](size_t k) { return run.e_p_m[k].norm(); }), 0.01);
  EXPECT_LT(MeanOver(run, 35.0, 40.0, [&](size_t k) { return run.e_r[k].norm(); }), 0.02);
}

// C-I on the Kane model.
TEST(Sec6Test, UncertainPositionOnKane) { CheckUncertain("sec6-uncertain-position", "kane"); }

// C-II on the Kane model.
TEST(Sec6Test, UncertainAttitudeOnKane) { CheckUncertain("sec6-uncertain-attitude", "kane"); }

// C-I on the Simbody plant.
TEST(Sec6Test, UncertainPositionOnSimbody) { CheckUncertain("sec6-uncertain-position", "simbody"); }

}  // namespace
}  // namespace slung::experiments::testing
