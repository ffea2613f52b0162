// Rotor actuators alone: saturation clamps and flags, the first-order lag's
// time constant, and the linear thrust loss.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "constant_vector_source.h"
#include "diagram_builder.h"
#include "rotor_actuators.h"
#include "simulator.h"
#include "slung_load_signals.h"

namespace slung::plant::actuators {
namespace {

constexpr int kQuads = 3;

RotorActuatorsConfig NoLag() {
  RotorActuatorsConfig c;
  c.time_constant_s = 0.0;
  return c;
}

TEST(RotorActuatorsTest, SaturationClampsAndFlagsEachQuad) {
  RotorActuators a("actuators", kQuads, NoLag(), {20.0, 20.0, 20.0});
  auto context = a.CreateDefaultContext();
  Eigen::VectorXd f(kQuads), tau(3 * kQuads);
  f << 55.0, 20.0, -3.0;
  tau << 0.1, -0.2, 0.05,  //
      0.1, 0.1, -0.9,      // yaw beyond 0.5
      -2.5, 0.0, 0.0;      // roll beyond 2
  a.GetInputPort("thrust_command").FixValue(context.get(), f);
  a.GetInputPort("torque_command").FixValue(context.get(), tau);
  const Eigen::VectorXd thrust = a.GetOutputPort("thrust").Eval(*context);
  const Eigen::VectorXd torque = a.GetOutputPort("torque").Eval(*context);
  EXPECT_EQ(thrust, Eigen::Vector3d(40.0, 20.0, 0.0));
  EXPECT_EQ(torque(5), -0.5);
  EXPECT_EQ(torque(6), -2.0);
  EXPECT_EQ(torque.head<3>(), tau.head<3>());
  EXPECT_EQ(a.GetOutputPort("thrust_saturated").Eval(*context), Eigen::Vector3d(1, 0, 1));
  EXPECT_EQ(a.GetOutputPort("torque_saturated").Eval(*context), Eigen::Vector3d(0, 1, 1));
}

TEST(RotorActuatorsTest, ThrustLossIsLinearInTime) {
  RotorActuatorsConfig c = NoLag();
  c.thrust_loss_per_s = 0.01;
  RotorActuators a("actuators", kQuads, c, {20.0, 20.0, 20.0});
  auto context = a.CreateDefaultContext();
  a.GetInputPort("thrust_command").FixValue(context.get(), Eigen::Vector3d::Constant(20.0));
  a.GetInputPort("torque_command").FixValue(context.get(), Eigen::VectorXd::Zero(3 * kQuads));
  context->SetTime(10.0);
  EXPECT_NEAR(a.GetOutputPort("thrust").Eval(*context)(1), 18.0, 1e-12);
  EXPECT_NEAR(a.GetOutputPort("thrust_loss_factor").Eval(*context)(0), 0.9, 1e-12);
  context->SetTime(200.0);  // never negative
  EXPECT_EQ(a.GetOutputPort("thrust").Eval(*context)(1), 0.0);
}

// A step of the command from the initial 20 N to 30 N: f(t) = 30 - 10 e^(-t/tau_m).
TEST(RotorActuatorsTest, FirstOrderLagHasItsTimeConstant) {
  RotorActuatorsConfig c;
  c.time_constant_s = 0.05;
  DiagramBuilder builder;
  auto& a = builder.AddSystem<RotorActuators>("actuators", kQuads, c, std::vector<double>{20, 20, 20});
  auto& f = builder.AddSystem<ConstantVectorSource>("f", Eigen::VectorXd::Constant(kQuads, 30.0),
                                                    signals::Thrust(kQuads));
  auto& tau = builder.AddSystem<ConstantVectorSource>("tau", Eigen::VectorXd::Constant(3 * kQuads, 1.0),
                                                      signals::Torque(kQuads));
  builder.Connect(f.get_output_port(0), a.GetInputPort("thrust_command"));
  builder.Connect(tau.get_output_port(0), a.GetInputPort("torque_command"));
  auto diagram = builder.Build("rig");
  SimulatorConfig config;
  config.accuracy = 1e-10;
  Simulator simulator(*diagram, config);
  for (double t : {0.05, 0.15}) {
    ASSERT_TRUE(simulator.AdvanceTo(t).succeeded());
    const Context& ac = diagram->GetSubsystemContext(a, simulator.get_context());
    EXPECT_NEAR(a.GetOutputPort("thrust").Eval(ac)(2), 30.0 - 10.0 * std::exp(-t / 0.05), 1e-6) << t;
    EXPECT_NEAR(a.GetOutputPort("torque").Eval(ac)(0), 1.0 - std::exp(-t / 0.05), 1e-6) << t;
  }
}

// With the lag, ẋ = (η f_s − f, τ_s − τ)/τ_m and the flags are the law's,
// bit for bit; a new command is seen by every port (the targets are cached
// per context change, never stale).
TEST(RotorActuatorsTest, DerivativesAndFlagsFollowTheLaw) {
  RotorActuatorsConfig c;
  c.time_constant_s = 0.03;
  c.thrust_loss_per_s = 0.02;
  RotorActuators a("actuators", kQuads, c, {20.0, 21.0, 22.0});
  auto context = a.CreateDefaultContext();
  context->SetTime(3.0);
  Eigen::VectorXd x = context->get_continuous_state();
  for (int command = 0; command < 2; ++command) {
    Eigen::VectorXd f(kQuads), tau(3 * kQuads);
    f << 55.0 - 30.0 * command, 20.0, -3.0;
    tau << 0.1, -0.2, 0.05, 0.1, 0.1, -0.9 + command, -2.5, 0.0, 0.0;
    a.GetInputPort("thrust_command").FixValue(context.get(), f);
    a.GetInputPort("torque_command").FixValue(context.get(), tau);
    Eigen::VectorXd f_s, tau_s, f_flag, tau_flag;
    a.law().Saturate(f, tau, &f_s, &tau_s, &f_flag, &tau_flag);
    Eigen::VectorXd xdot;
    a.CalcTimeDerivatives(*context, &xdot);
    EXPECT_EQ(xdot.head(kQuads), (f_s * a.law().LossFactor(3.0) - x.head(kQuads)) / 0.03) << command;
    EXPECT_EQ(xdot.tail(3 * kQuads), (tau_s - x.tail(3 * kQuads)) / 0.03) << command;
    EXPECT_EQ(a.GetOutputPort("thrust_saturated").Eval(*context), f_flag) << command;
    EXPECT_EQ(a.GetOutputPort("torque_saturated").Eval(*context), tau_flag) << command;
    EXPECT_EQ(a.GetOutputPort("thrust").Eval(*context), x.head(kQuads)) << command;
  }
}

TEST(RotorActuatorsTest, RefusesBadLimitsNamingTheField) {
  RotorActuatorsConfig c;
  c.max_thrust_N = -1.0;
  try {
    RotorActuators("a", kQuads, c, {20, 20, 20});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "RotorActuators: max_thrust_N = -1; it must be finite and > min_thrust_N = 0");
  }
}

}  // namespace
}  // namespace slung::plant::actuators
