#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "constant_vector_source.h"
#include "config_builder.h"
#include "demo_experiment.h"
#include "diagram_builder.h"
#include "hdf5_file.h"
#include "hdf5_reader.h"
#include "hdf5_test_util.h"
#include "run_context.h"
#include "simbody_pendulum.h"
#include "simulator.h"

namespace slung::experiments {
namespace {

using slung::testing::TempDir;

// Simbody's θ̈ equals the Newton–Euler result −(g/L) sin θ + τ/(m L²) at random states.
TEST(SimbodyPendulumTest, DerivativesMatchNewtonEuler) {
  const SimbodyPendulum::Parameters p{1.7, 2.3, 9.81};
  SimbodyPendulum pendulum("pendulum", p);
  auto context = pendulum.CreateDefaultContext();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-5.0, 5.0), torque(-10.0, 10.0);
  Eigen::VectorXd xdot(2);
  for (int i = 0; i < 20; ++i) {
    const double theta = angle(rng), omega = rate(rng), tau = torque(rng);
    pendulum.SetAngleAndRate(context.get(), theta, omega);
    pendulum.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, tau));
    pendulum.CalcTimeDerivatives(*context, &xdot);
    const double expected =
        -p.gravity_m_per_s2 / p.length_m * std::sin(theta) + tau / (p.mass_kg * p.length_m * p.length_m);
    EXPECT_NEAR(xdot[0], omega, 1e-14);
    EXPECT_NEAR(xdot[1], expected, 1e-12 * (1.0 + std::abs(expected)));
  }
}

// Simbody's energy is ½ m L² θ̇² − m g L cos θ (potential zero at the pivot).
TEST(SimbodyPendulumTest, EnergyMatchesClosedForm) {
  const SimbodyPendulum::Parameters p{0.8, 1.5, 9.81};
  SimbodyPendulum pendulum("pendulum", p);
  auto context = pendulum.CreateDefaultContext();
  pendulum.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Zero(1));
  pendulum.SetAngleAndRate(context.get(), 0.9, -1.3);
  const double expected = 0.5 * p.mass_kg * p.length_m * p.length_m * 1.3 * 1.3 -
                          p.mass_kg * p.gravity_m_per_s2 * p.length_m * std::cos(0.9);
  EXPECT_NEAR(pendulum.CalcTotalEnergy(*context), expected, 1e-12);
}

// Unforced, the simulated pendulum conserves energy over 20 s (100 periods of drift check).
TEST(SimbodyPendulumTest, UnforcedMotionConservesEnergy) {
  DiagramBuilder builder;
  auto& pendulum =
      builder.AddSystem<SimbodyPendulum>("pendulum", SimbodyPendulum::Parameters{1.0, 1.0, 9.81});
  auto& zero = builder.AddSystem<ConstantVectorSource>(
      "zero", Eigen::VectorXd::Zero(1), SignalInfo{{1}, "N*m", "", "no torque"});
  builder.Connect(zero.GetOutputPort("y"), pendulum.GetInputPort("torque"));
  auto diagram = builder.Build();
  SimulatorConfig config;
  config.accuracy = 1e-10;
  Simulator simulator(*diagram, config);
  Context& pendulum_context =
      diagram->GetMutableSubsystemContext(pendulum, &simulator.get_mutable_context());
  pendulum.SetAngleAndRate(&pendulum_context, 2.5, 0.0);  // large swing: nonlinear regime.
  const double e0 = pendulum.CalcTotalEnergy(pendulum_context);
  ASSERT_TRUE(simulator.AdvanceTo(20.0).succeeded());
  const Context& final_context = diagram->GetSubsystemContext(pendulum, simulator.get_context());
  EXPECT_NEAR(pendulum.CalcTotalEnergy(final_context), e0, 1e-6 * std::abs(e0));
}

// The demo's PD loop settles where k_p (θ* − θ) = m g L sin θ (the static equilibrium).
TEST(SimbodyPendulumTest, DemoSettlesAtStaticEquilibrium) {
  TempDir dir("demo_equilibrium");
  const std::string path = dir.File("demo.h5");
  const DemoExperiment demo;
  ConfigBuilder builder(demo.DefaultConfig());
  builder.Set("t_final_s=15");
  ASSERT_TRUE(builder.Errors().empty());
  const toml::table& config = builder.config();
  {
    auto file = std::make_shared<Hdf5File>(path);
    RunContext::Options options;
    options.progress = nullptr;
    RunContext context(file, options);
    ASSERT_EQ(demo.Run(config, context), 0);
    file->Close(context.status());
  }
  const double kp = *config.at_path("controller.kp").value<double>();
  const double target = *config.at_path("controller.target_angle_rad").value<double>();
  const double mgl = 1.0 * 9.81 * 1.0;
  // Newton on f(θ) = kp (θ* − θ) − m g L sin θ.
  double theta = target;
  for (int i = 0; i < 50; ++i) {
    theta -= (kp * (target - theta) - mgl * std::sin(theta)) / (-kp - mgl * std::cos(theta));
  }
  Hdf5Reader reader(path);
  const std::vector<double> angle = reader.ReadDoubles("/pendulum/angle");
  const std::vector<double> torque = reader.ReadDoubles("/controller/torque_Nm");
  ASSERT_EQ(angle.size(), 1501u);
  ASSERT_EQ(torque.size(), 1501u);
  EXPECT_NEAR(angle.back(), theta, 1e-8);
  EXPECT_NEAR(torque.back(), mgl * std::sin(theta), 1e-6);
  EXPECT_EQ(reader.Attribute("/", "status").value(), "ok");
}

}  // namespace
}  // namespace slung::experiments
