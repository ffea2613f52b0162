// The Sec. VI flight tests with the lab models on (motion capture, IMU,
// rotor actuators, PX4-like inner loop) at their defaults: they still settle;
// the UDE still finds an unmodelled 200 g; the Kane model refuses d_j != 0;
// the HDF5 file holds the models' outputs, saturation flags included.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hdf5_reader.h"
#include "scenario_runner.h"

namespace slung::experiments::testing {
namespace {

constexpr double kStep_s = 10.0;
constexpr double kDeg = M_PI / 180.0;

const std::vector<std::string> kAllModels = {"mocap.enabled=true", "imu.enabled=true",
                                             "actuators.enabled=true", "px4.enabled=true"};

std::vector<std::string> With(std::vector<std::string> sets, const std::vector<std::string>& more) {
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

// The true payload state at t_final (from the plant, not from the sensors).
struct Truth {
  Eigen::Vector3d position_m;
  double yaw_rad;
  Eigen::Vector3d delta_T_hat_N;
};

Truth RunToEnd(const toml::table& config) {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  const ClosedLoopConfig closed_loop = ParseClosedLoop(config, scenario, &problems);
  for (const auto& p : problems) ADD_FAILURE() << p;
  ClosedLoopDiagram loop = BuildClosedLoopDiagram(scenario, closed_loop, nullptr);
  Simulator simulator(*loop.diagram, scenario.simulator);
  SetInitialState(scenario, *loop.diagram, *loop.plant, &simulator.get_mutable_context());
  const SimulatorStatus status = simulator.AdvanceTo(scenario.t_final_s);
  EXPECT_TRUE(status.succeeded()) << status.ToString();
  const Context& root = simulator.get_context();
  const Context& pc = loop.diagram->GetSubsystemContext(*loop.plant, root);
  const Context& ec = loop.diagram->GetSubsystemContext(*loop.estimator, root);
  const Eigen::VectorXd R = loop.plant->GetOutputPort("payload_rotation").Eval(pc);
  return {loop.plant->GetOutputPort("payload_position").Eval(pc), std::atan2(R(3), R(0)),
          loop.estimator->GetOutputPort("delta_T_hat").Eval(ec)};
}

// The flight-test gains settle slowly: 15 s after the step the ideal loop
// itself is still 26 mm (A) and 4.6 deg (B) away (Kane model), so the
// criteria are checked where the ideal loop meets them with margin: A 20 s
// after the step (ideal 8 mm), B 30 s after it (ideal 0.5 deg).

// A: 20 s after the 0.9 m step the true payload is within 2 cm of x_t.
TEST(Sec6LabTest, PositionStepSettlesWithAllModelsOnSimbody) {
  const Truth end = RunToEnd(Config("sec6-position", With(kAllModels, {"t_final_s=30"})));
  const double error_m = (end.position_m - Eigen::Vector3d(0.6, 0.0, -1.0)).norm();
  ::testing::Test::RecordProperty("position_error_m", std::to_string(error_m));
  EXPECT_LT(error_m, 0.02);
  EXPECT_LT(std::abs(end.yaw_rad), 1.0 * kDeg);
}

// B: 30 s after the -20 -> +20 deg step the true payload yaw is within 1 deg
// of the command and the payload within 2 cm of x_t.
TEST(Sec6LabTest, AttitudeStepSettlesWithAllModelsOnSimbody) {
  const Truth end = RunToEnd(Config("sec6-attitude", With(kAllModels, {"t_final_s=40"})));
  ::testing::Test::RecordProperty("yaw_error_deg", std::to_string(end.yaw_rad / kDeg - 20.0));
  EXPECT_LT(std::abs(end.yaw_rad - 20.0 * kDeg), 1.0 * kDeg);
  EXPECT_LT((end.position_m - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 0.02);
}

// C: with the thrust loss off, Delta_T_hat,z reaches 0.2 g to within 5%
// (lambda_T = 0.1 1/s: 35 s is 3.5 time constants, 97% of the step).
TEST(Sec6LabTest, UdeFindsTheUnmodelledMassWithAllModelsOn) {
  const Truth end = RunToEnd(Config("sec6-uncertain-position",
                                    With(kAllModels, {"plant=\"kane\"", "t_final_s=35",
                                                      "actuators.thrust_loss_per_s=0"})));
  const double weight_N = 0.2 * 9.81;
  ::testing::Test::RecordProperty("delta_T_hat_z_N", std::to_string(end.delta_T_hat_N.z()));
  EXPECT_NEAR(end.delta_T_hat_N.z(), weight_N, 0.05 * weight_N);
}

std::vector<std::string> Problems(const std::vector<std::string>& sets) {
  const Experiment* e = ExperimentRegistry::Global().Find("sec6-position");
  ConfigBuilder builder(e->DefaultConfig(), e->OptionalConfig());
  for (const auto& s : sets) builder.Set(s);
  std::vector<std::string> problems = builder.Errors();
  for (const std::string& p : e->Validate(builder.config())) problems.push_back(p);
  return problems;
}

TEST(Sec6LabTest, KaneRefusesCableAttachmentBelowTheCm) {
  const std::vector<std::string> problems = Problems({"plant=\"kane\"", "attachment.below_cm_m=0.05"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("attachment.below_cm_m"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("= 0.05 m needs plant = \"simbody\": the reduced (Kane) model ties each "
                             "cable to the quad CM and cannot represent d_j != 0; remove the key or set it to 0"),
            std::string::npos)
      << problems[0];
}

// Set to 0 the cable is at the quad CM, which every plant represents.
TEST(Sec6LabTest, EveryPlantTakesTheAttachmentAtTheCm) {
  for (const char* plant : {"plant=\"kane\"", "plant=\"simbody-tree\"", "plant=\"simbody\""}) {
    EXPECT_EQ(Problems({plant, "attachment.below_cm_m=0"}), std::vector<std::string>{}) << plant;
  }
}

TEST(Sec6LabTest, TreeFormulationRefusesCableAttachmentBelowTheCm) {
  const std::vector<std::string> problems = Problems({"plant=\"simbody-tree\"", "attachment.below_cm_m=0.05"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("= 0.05 m needs plant = \"simbody\": the tree formulation ties each "
                             "cable to the quad CM and cannot represent d_j != 0; remove the key or set it to 0"),
            std::string::npos)
      << problems[0];
}

TEST(Sec6LabTest, LabKeysAreValidatedNamingKeyValueAndFix) {
  EXPECT_EQ(Problems({"mocap.latency_samples=-2"}),
            std::vector<std::string>{
                "mocap.latency_samples: = -2 must be in [0, 1000] (whole samples of period_s)"});
  EXPECT_EQ(Problems({"px4.enabled=true", "px4.period_s=0.003"}),
            std::vector<std::string>{"px4.period_s: = 0.003 s must divide controller.period_s = "
                                     "0.02 s (e.g. 0.004 for 0.02)"});
  EXPECT_EQ(Problems({"actuators.enabled=true", "actuators.max_thrust_N=15"}),
            std::vector<std::string>{
                "actuators.max_thrust_N: = 15 N with min_thrust_N = 0 N excludes quadrotor 1's "
                "hover share 20.2413 N; give min_thrust_N < hover share < max_thrust_N"});
  // Off: the limits are not checked against the plant.
  EXPECT_TRUE(Problems({"actuators.max_thrust_N=15"}).empty());
}

// The models' outputs land in the HDF5 file; a thrust limit just above the
// hover share saturates after the position step, and the flags say so.
TEST(Sec6LabTest, LabModelsAndSaturationAreLogged) {
  const auto dir = std::filesystem::temp_directory_path() / ("slung_lab_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "lab.h5").string();
  std::string command = std::string(SLUNG_EXECUTABLE) +
                        " run sec6-position --force --t-final 10.5 --out " + out +
                        " --set plant=\"kane\" --set actuators.max_thrust_N=20.5";
  for (const auto& s : kAllModels) command += " --set " + s;
  ASSERT_EQ(std::system((command + " 2>/dev/null").c_str()), 0) << command;
  const Hdf5Reader file(out);
  const std::vector<double> saturated = file.ReadDoubles("/actuators/thrust_saturated");
  const std::vector<double> thrust = file.ReadDoubles("/actuators/thrust");
  double flags = 0.0, max_thrust = 0.0;
  for (double s : saturated) flags += s;
  for (double f : thrust) max_thrust = std::max(max_thrust, f);
  EXPECT_GT(flags, 0.0);
  EXPECT_LE(max_thrust, 20.5 + 1e-9);
  for (const char* path : {"/mocap/payload_position", "/mocap/dropped", "/imu/gyro_bias",
                           "/imu/quad_angular_velocity", "/actuators/torque_saturated",
                           "/px4_attitude/rate_setpoint", "/px4_attitude/torque"}) {
    EXPECT_FALSE(file.ReadDoubles(path).empty()) << path;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slung::experiments::testing
