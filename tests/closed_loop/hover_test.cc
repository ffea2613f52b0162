// Closed loop on both plants holding a point under Table 4's constant
// disturbances: path and attitude errors vanish, and the
// UDE estimates converge to the true effective disturbances.

#include <gtest/gtest.h>

#include "scenario_runner.h"

namespace slung::experiments::testing {
namespace {

toml::table HoverConfig(const std::string& plant) {
  return Config("sec5",
                {"plant=" + plant, "t_final_s=150.0",
                 "path.segment=[{type=\"point\", point_m=[0.0, 0.0, -10.0], direction=[0.0, 0.0, 0.0], "
                 "radius_m=0.0, speed_mps=0.0, payload_yaw_deg=0.0}]",
                 "payload.initial_position_m=[0.0, 0.0, -10.0]", "payload.initial_euler_deg=[0.0, 0.0, 0.0]",
                 "noise.mode=off", "disturbance.payload_force_amplitude_N=0.0",
                 "disturbance.payload_torque_amplitude_Nm=0.0", "disturbance.quad_force_amplitude_N=0.0",
                 "disturbance.gust_force_N=[0.0, 0.0, 0.0]"});
}

void CheckHover(const std::string& plant) {
  const ClosedLoopRun run = RunClosedLoop(HoverConfig(plant), 0.05);
  ASSERT_TRUE(run.status.succeeded()) << run.status.ToString();
  double max_e_p = 0.0, max_e_r = 0.0, max_dT = 0.0, max_dR = 0.0;
  for (size_t k = 0; k < run.t_s.size(); ++k) {
    if (run.t_s[k] < 140.0) continue;
    max_e_p = std::max(max_e_p, run.e_p_m[k].norm());
    max_e_r = std::max(max_e_r, run.e_r[k].norm());
    max_dT = std::max(max_dT, run.delta_T_error_N[k].norm());
    max_dR = std::max(max_dR, run.delta_R_error_Nm[k].norm());
  }
  ::testing::Test::RecordProperty("max_path_error_m", std::to_string(max_e_p));
  ::testing::Test::RecordProperty("max_attitude_error", std::to_string(max_e_r));
  EXPECT_LT(max_e_p, 1e-3);
  EXPECT_LT(max_e_r, 1e-3);
  // Constant disturbances: the estimates settle on the truth (|Δ_T| ≈ 0.73 N).
  EXPECT_LT(max_dT, 1e-2);
  EXPECT_LT(max_dR, 1e-2);
}

// Hover under constant disturbances, Kane reduced model.
TEST(HoverTest, KaneSettlesOnTheTarget) { CheckHover("kane"); }

// Hover under constant disturbances, Simbody plant.
TEST(HoverTest, SimbodySettlesOnTheTarget) { CheckHover("simbody"); }

}  // namespace
}  // namespace slung::experiments::testing
