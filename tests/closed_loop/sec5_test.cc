// The paper's Sec. V experiment on both plants: the run finishes and the path
// error meets the figures the paper reports qualitatively.

#include <cmath>

#include <gtest/gtest.h>

#include "scenario_runner.h"

namespace slung::experiments::testing {
namespace {

void CheckSec5(const std::string& plant) {
  // 110 s: the payload yaw step at P3 (≈ 58.7 s) converges with k_r = 0.055
  // (time constant ≈ 18 s); docs/sec5.md reports the 100 s figure too.
  const ClosedLoopRun run = RunClosedLoop(Config("sec5", {"plant=" + plant, "t_final_s=110.0"}));
  ASSERT_TRUE(run.status.succeeded()) << run.status.ToString();
  const double t_arc = SwitchTime(run, 1);
  const double t_p3 = SwitchTime(run, 3);
  // Switching times follow from 3 m/s along the Sec. V path (docs/equations.md §11).
  EXPECT_NEAR(t_arc, 28.2, 0.5);
  EXPECT_NEAR(t_p3, 58.7, 0.5);
  auto norm = [&](size_t k) { return run.e_p_m[k].norm(); };
  const double l1 = MeanOver(run, t_arc - 5.0, t_arc, norm);
  const double l2 = MeanOver(run, t_p3 - 5.0, t_p3, norm);
  const double end = MeanOver(run, 105.0, 110.0, norm);
  ::testing::Test::RecordProperty("mean_path_error_L1_m", std::to_string(l1));
  ::testing::Test::RecordProperty("mean_path_error_L2_m", std::to_string(l2));
  ::testing::Test::RecordProperty("mean_path_error_end_m", std::to_string(end));
  EXPECT_LT(l1, 0.1);
  EXPECT_LT(l2, 0.05);
  EXPECT_LT(end, 0.05);
  for (double tension : run.min_tension_N) EXPECT_GE(tension, 0.0);
  // The monitors see a healthy run: quaternions unit, ropes at their length.
  EXPECT_EQ(run.diagnostics.at("quaternion_drift"), 0);
  EXPECT_EQ(run.diagnostics.at("constraint_violation"), 0);
  // The P3 switch swings the cables close to horizontal (|r_j| > 0.95 l), and
  // the reduced model's cables would briefly go slack there.
  EXPECT_GE(run.diagnostics.at("cable_near_horizontal"), 1);
  if (plant == "kane") EXPECT_GE(run.diagnostics.at("negative_tension"), 1);
}

// Sec. V on the Kane reduced model.
TEST(Sec5Test, KaneFollowsThePath) { CheckSec5("kane"); }

// Sec. V on the Simbody plant.
TEST(Sec5Test, SimbodyFollowsThePath) { CheckSec5("simbody"); }

}  // namespace
}  // namespace slung::experiments::testing
