#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "diagram_builder.h"
#include "leaf_system.h"
#include "mass_spring_damper.h"
#include "primitives/band_limited_white_noise.h"
#include "primitives/constant_vector_source.h"
#include "primitives/gain.h"
#include "primitives/sine.h"
#include "primitives/vector_log_sink.h"
#include "primitives/zero_order_hold.h"
#include "simulator.h"

namespace slung {
namespace {

constexpr const char* kSchemes[] = {"cvode_bdf", "cvode_adams", "arkode_erk"};

// ḣ = v, v̇ = −g (height h up, m). At h = 0 going down, v ← −e v; the impact
// times are recorded in discrete group 0 (count in group 1), so the System stays const.
class BouncingBall final : public LeafSystem {
 public:
  BouncingBall(double h0_m, double restitution, int max_impacts)
      : LeafSystem("ball"), e_(restitution) {
    DeclareContinuousState(Eigen::Vector2d(h0_m, 0.0));
    DeclareDiscreteState(Eigen::VectorXd::Constant(max_impacts, NAN));
    DeclareDiscreteState(Eigen::VectorXd::Zero(1));
    DeclareWitnessFunction(WitnessFunction{
        "ground contact", WitnessDirection::kPositiveThenNonPositive,
        [](const Context& context) { return context.get_continuous_state()[0]; },
        [this](Context* context) {
          Eigen::VectorXd& x = context->get_mutable_continuous_state();
          x[1] = -e_ * x[1];
          Eigen::VectorXd& count = context->get_mutable_discrete_state(1);
          Eigen::VectorXd& times = context->get_mutable_discrete_state(0);
          if (count[0] < times.size()) times[static_cast<int>(count[0])] = context->get_time();
          count[0] += 1;
        }});
  }
  static constexpr double kGravity_mps2 = 9.81;

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    (*xdot)[0] = context.get_continuous_state()[1];
    (*xdot)[1] = -kGravity_mps2;
  }
  double e_;
};

// ẋ = (u − x)/τ, a low-pass filter with continuous state (so the integrator runs).
class LowPass final : public LeafSystem {
 public:
  LowPass(int size, double tau_s) : LeafSystem("lowpass"), tau_s_(tau_s) {
    DeclareInputPort("u", VectorSignal(size));
    DeclareContinuousState(Eigen::VectorXd::Zero(size));
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    *xdot = (EvalInput(context, 0) - context.get_continuous_state()) / tau_s_;
  }
  double tau_s_;
};

// A continuous mass–spring–damper under a discrete PD law through a 100 Hz ZOH
// matches the exact discretization x_{k+1} = (Φ + Γ K) x_k at every sample.
TEST(SimulatorTest, SampledDataMatchesExactDiscretization) {
  const double period_s = 0.01;
  const int num_steps = 500;
  for (const char* scheme : kSchemes) {
    const test_systems::SampledPdLoop loop = test_systems::BuildSampledPdLoop(period_s, period_s);
    const Diagram* diagram = loop.diagram.get();
    const auto& plant = *loop.plant;
    const auto& sink = *loop.sink;
    const Eigen::MatrixXd& K = loop.K;
    SimulatorConfig config;
    config.integration_scheme = scheme;
    config.accuracy = 1e-10;
    Simulator simulator(*diagram, config);
    const SimulatorStatus status = simulator.AdvanceTo(num_steps * period_s);
    ASSERT_TRUE(status.succeeded()) << scheme << ": " << status.ToString();

    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    M.topLeftCorner<2, 2>() = plant.A();
    M.topRightCorner<2, 1>() = plant.B();
    const Eigen::Matrix3d E = (M * period_s).exp();
    const Eigen::Matrix2d closed_loop = E.topLeftCorner<2, 2>() + E.topRightCorner<2, 1>() * K;

    const VectorLog& log = sink.GetLog(diagram->GetSubsystemContext(sink, simulator.get_context()));
    ASSERT_EQ(log.num_samples(), num_steps + 1) << scheme;
    Eigen::Vector2d x(1.0, 0.0);
    double max_error = 0.0, max_state = 0.0;
    for (int k = 0; k <= num_steps; ++k) {
      max_error = std::max(max_error, (log.data().col(k) - x).cwiseAbs().maxCoeff());
      max_state = std::max(max_state, x.cwiseAbs().maxCoeff());
      x = closed_loop * x;
    }
    // Relative to the peak state (1.76 m/s): BDF restarts at order 1 after
    // every sample, so its global error is tens of times the tolerance.
    EXPECT_LT(max_error / max_state, 1e-8) << scheme << ": max error " << max_error;
    // The closed loop decays, so agreement is not just both staying near x0.
    EXPECT_LT(x.norm(), 0.5) << scheme;
  }
}

// Two sinks at 50 Hz and 500 Hz record 501 and 5001 samples over [0, 10] s at
// exactly k·period, while a continuous state is integrated between them.
TEST(SimulatorTest, PeriodicEventsAtExactTimes) {
  DiagramBuilder builder;
  auto& sine = builder.AddSystem<Sine>("sine", 1.0, 3.0, 0.0, 1);
  auto& filter = builder.AddSystem<LowPass>(1, 0.1);
  auto& slow = builder.AddSystem<VectorLogSink>("slow", 1, 0.02);
  auto& fast = builder.AddSystem<VectorLogSink>("fast", 1, 0.002);
  builder.Connect(sine.GetOutputPort("y"), filter.GetInputPort("u"));
  builder.Connect(sine.GetOutputPort("y"), slow.GetInputPort("u"));
  builder.Connect(sine.GetOutputPort("y"), fast.GetInputPort("u"));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  ASSERT_TRUE(simulator.AdvanceTo(10.0).succeeded());
  const std::pair<const VectorLogSink*, int> cases[] = {{&slow, 501}, {&fast, 5001}};
  for (const auto& [sink, count] : cases) {
    const VectorLog& log =
        sink->GetLog(diagram->GetSubsystemContext(*sink, simulator.get_context()));
    ASSERT_EQ(log.num_samples(), count) << sink->name();
    for (int k = 0; k < count; ++k) {
      const double t = k * sink->period_s();
      ASSERT_NEAR(log.times_s()[k], t, 1e-12) << sink->name() << " k = " << k;
      ASSERT_NEAR(log.data()(0, k), std::sin(3.0 * t), 1e-12) << sink->name() << " k = " << k;
    }
  }
  EXPECT_EQ(simulator.statistics().publishes, 501 + 5001);
}

// A bouncing ball's first 5 impact times match the analytic ones,
// t_1 = sqrt(2 h0 / g), t_{n+1} = t_n + 2 eⁿ g t_1 / g, for every scheme.
TEST(SimulatorTest, BouncingBallImpactTimes) {
  const double h0_m = 1.0, e = 0.9, g = BouncingBall::kGravity_mps2;
  const double t1 = std::sqrt(2.0 * h0_m / g);
  double expected[5];
  expected[0] = t1;
  for (int n = 1; n < 5; ++n) expected[n] = expected[n - 1] + 2.0 * std::pow(e, n) * t1;
  for (const char* scheme : kSchemes) {
    BouncingBall ball(h0_m, e, 5);
    SimulatorConfig config;
    config.integration_scheme = scheme;
    config.accuracy = 1e-10;
    Simulator simulator(ball, config);
    // The 6th impact would be at t_5 + 2 e⁵ t_1 ≈ 3.68 s.
    const SimulatorStatus status = simulator.AdvanceTo(expected[4] + 0.3);
    ASSERT_TRUE(status.succeeded()) << scheme << ": " << status.ToString();
    const Context& context = simulator.get_context();
    ASSERT_EQ(context.get_discrete_state(1)[0], 5.0) << scheme;
    for (int n = 0; n < 5; ++n) {
      EXPECT_NEAR(context.get_discrete_state(0)[n], expected[n], 1e-8)
          << scheme << " impact " << n + 1;
    }
  }
}

// Runs noise → (low-pass, sink at the noise rate) and returns the noise log.
VectorLog RunNoise(std::uint64_t seed, const std::string& scheme, double t_final_s) {
  DiagramBuilder builder;
  auto& noise = builder.AddSystem<BandLimitedWhiteNoise>("noise", 2, 0.01, 0.1, seed);
  auto& filter = builder.AddSystem<LowPass>(2, 0.05);
  auto& sink = builder.AddSystem<VectorLogSink>("sink", 2, 0.01);
  builder.Connect(noise.GetOutputPort("y"), filter.GetInputPort("u"));
  builder.Connect(noise.GetOutputPort("y"), sink.GetInputPort("u"));
  auto diagram = builder.Build();
  SimulatorConfig config;
  config.integration_scheme = scheme;
  config.max_step_size = 3e-3;
  Simulator simulator(*diagram, config);
  const SimulatorStatus status = simulator.AdvanceTo(t_final_s);
  if (!status.succeeded()) throw std::runtime_error(status.ToString());
  return sink.GetLog(diagram->GetSubsystemContext(sink, simulator.get_context()));
}

// The same seed gives bit-identical samples (even with another integrator),
// each equal to BandLimitedWhiteNoise::Sample(k); another seed differs everywhere.
TEST(SimulatorTest, WhiteNoiseDeterminism) {
  const VectorLog a = RunNoise(42, "cvode_bdf", 20.0);
  const VectorLog b = RunNoise(42, "arkode_erk", 20.0);
  const VectorLog c = RunNoise(43, "cvode_bdf", 20.0);
  ASSERT_EQ(a.num_samples(), 2001);
  ASSERT_EQ(b.num_samples(), 2001);
  ASSERT_EQ(c.num_samples(), 2001);
  EXPECT_TRUE(a.data() == b.data());
  BandLimitedWhiteNoise reference("reference", 2, 0.01, 0.1, 42);
  for (int k : {0, 1, 2, 999, 2000}) {
    EXPECT_TRUE(a.data().col(k) == reference.Sample(k)) << "k = " << k;
  }
  int equal = 0;
  for (int k = 0; k < a.num_samples(); ++k) {
    for (int ch = 0; ch < 2; ++ch) equal += a.data()(ch, k) == c.data()(ch, k);
  }
  EXPECT_EQ(equal, 0);
}

// 20000 simulated samples per channel have mean 0 and std σ = 0.1 within 3 standard errors.
TEST(SimulatorTest, WhiteNoiseStatistics) {
  const double sigma = 0.1;
  const VectorLog log = RunNoise(2026, "cvode_bdf", 199.995);
  const int n = log.num_samples();
  ASSERT_EQ(n, 20000);
  for (int ch = 0; ch < 2; ++ch) {
    const Eigen::ArrayXd x = log.data().row(ch).transpose().array();
    const double mean = x.mean();
    const double std_dev = std::sqrt((x - mean).square().sum() / (n - 1));
    EXPECT_LT(std::abs(mean), 3.0 * sigma / std::sqrt(n)) << "channel " << ch;
    EXPECT_LT(std::abs(std_dev - sigma), 3.0 * sigma / std::sqrt(2.0 * n)) << "channel " << ch;
  }
}

// Returns the message of the std::logic_error thrown by `wire`, or "" if none.
template <typename F>
std::string WiringError(F wire) {
  try {
    DiagramBuilder builder;
    wire(&builder);
    builder.Build();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

// Connecting ports of different sizes names both systems and both ports.
TEST(DiagramBuilderTest, SizeMismatch) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& source = builder->AddSystem<ConstantVectorSource>("source", Eigen::Vector2d(1, 2));
    auto& gain = builder->AddSystem<Gain>("gain", 2.0, 3);
    builder->Connect(source.GetOutputPort("y"), gain.GetInputPort("u"));
  });
  EXPECT_NE(message.find("output port 'y' of system 'source'"), std::string::npos) << message;
  EXPECT_NE(message.find("input port 'u' of system 'gain'"), std::string::npos) << message;
}

// Ports of equal size but different units are refused, naming both units.
TEST(DiagramBuilderTest, UnitsMismatch) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& source = builder->AddSystem<ConstantVectorSource>("source", Eigen::Vector3d(1, 2, 3),
                                                            VectorSignal(3, "m/s", "F_I (NED)"));
    auto& zoh = builder->AddSystem<ZeroOrderHold>("zoh", VectorSignal(3, "m", "F_I (NED)"), 0.1);
    builder->Connect(source.GetOutputPort("y"), zoh.GetInputPort("u"));
  });
  EXPECT_NE(message.find("units differ ('m/s' vs 'm')"), std::string::npos) << message;
}

// Same units in different frames are refused.
TEST(DiagramBuilderTest, FrameMismatch) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& source = builder->AddSystem<ConstantVectorSource>("source", Eigen::Vector3d(1, 2, 3),
                                                            VectorSignal(3, "N", "F_P"));
    auto& zoh = builder->AddSystem<ZeroOrderHold>("zoh", VectorSignal(3, "N", "F_I (NED)"), 0.1);
    builder->Connect(source.GetOutputPort("y"), zoh.GetInputPort("u"));
  });
  EXPECT_NE(message.find("frames differ ('F_P' vs 'F_I (NED)')"), std::string::npos) << message;
}

// A typed {2, 3} signal may not feed a typed {3, 2} port of the same size.
TEST(DiagramBuilderTest, ShapeMismatch) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& source = builder->AddSystem<ConstantVectorSource>(
        "source", Eigen::VectorXd::Zero(6), SignalInfo{{2, 3}, "N", "F_I (NED)", ""});
    auto& zoh =
        builder->AddSystem<ZeroOrderHold>("zoh", SignalInfo{{3, 2}, "N", "F_I (NED)", ""}, 0.1);
    builder->Connect(source.GetOutputPort("y"), zoh.GetInputPort("u"));
  });
  EXPECT_NE(message.find("shapes differ ({2, 3} vs {3, 2})"), std::string::npos) << message;
}

// A generic port (no units, no frame) connects to a typed one of the same size.
TEST(DiagramBuilderTest, GenericPortConnectsToTypedPort) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& source = builder->AddSystem<ConstantVectorSource>("source", Eigen::VectorXd::Zero(6));
    auto& zoh =
        builder->AddSystem<ZeroOrderHold>("zoh", SignalInfo{{2, 3}, "N", "F_I (NED)", ""}, 0.1);
    auto& gain = builder->AddSystem<Gain>("gain", 2.0, 6);
    builder->Connect(source.GetOutputPort("y"), zoh.GetInputPort("u"));
    builder->Connect(zoh.GetOutputPort("y"), gain.GetInputPort("u"));
  });
  EXPECT_EQ(message, "");
}

// An unconnected input is reported with its system and port name.
TEST(DiagramBuilderTest, UnconnectedInput) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& source = builder->AddSystem<ConstantVectorSource>("source", Eigen::Vector2d(1, 2));
    auto& sink = builder->AddSystem<VectorLogSink>("sink", 2, 0.1);
    builder->AddSystem<Gain>("lonely_gain", 2.0, 3);
    builder->Connect(source.GetOutputPort("y"), sink.GetInputPort("u"));
  });
  EXPECT_NE(message.find("input port 'u' of system 'lonely_gain'"), std::string::npos) << message;
  EXPECT_NE(message.find("not connected"), std::string::npos) << message;
}

// An input fed by two outputs names the input and both sources.
TEST(DiagramBuilderTest, InputConnectedTwice) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& a = builder->AddSystem<ConstantVectorSource>("source_a", Eigen::Vector2d(1, 2));
    auto& b = builder->AddSystem<ConstantVectorSource>("source_b", Eigen::Vector2d(3, 4));
    auto& gain = builder->AddSystem<Gain>("gain", 2.0, 2);
    builder->Connect(a.GetOutputPort("y"), gain.GetInputPort("u"));
    builder->Connect(b.GetOutputPort("y"), gain.GetInputPort("u"));
  });
  EXPECT_NE(message.find("input port 'u' of system 'gain'"), std::string::npos) << message;
  EXPECT_NE(message.find("output port 'y' of system 'source_a'"), std::string::npos) << message;
  EXPECT_NE(message.find("output port 'y' of system 'source_b'"), std::string::npos) << message;
}

// Two feedthrough gains in a cycle are an algebraic loop naming both systems' ports.
TEST(DiagramBuilderTest, AlgebraicLoop) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& a = builder->AddSystem<Gain>("gain_a", 2.0, 1);
    auto& b = builder->AddSystem<Gain>("gain_b", 0.5, 1);
    builder->Connect(a.GetOutputPort("y"), b.GetInputPort("u"));
    builder->Connect(b.GetOutputPort("y"), a.GetInputPort("u"));
  });
  EXPECT_NE(message.find("algebraic loop"), std::string::npos) << message;
  EXPECT_NE(message.find("output port 'y' of system 'gain_a'"), std::string::npos) << message;
  EXPECT_NE(message.find("output port 'y' of system 'gain_b'"), std::string::npos) << message;
}

// The same cycle broken by a ZeroOrderHold builds.
TEST(DiagramBuilderTest, LoopBrokenByZeroOrderHold) {
  const std::string message = WiringError([](DiagramBuilder* builder) {
    auto& a = builder->AddSystem<Gain>("gain_a", 2.0, 1);
    auto& zoh = builder->AddSystem<ZeroOrderHold>("zoh", VectorSignal(1), 0.01);
    builder->Connect(a.GetOutputPort("y"), zoh.GetInputPort("u"));
    builder->Connect(zoh.GetOutputPort("y"), a.GetInputPort("u"));
  });
  EXPECT_EQ(message, "");
}

// The constructor checks SimulatorConfig through its field list.
TEST(SimulatorTest, RefusesAnOptionThatFailsItsFieldCheck) {
  BouncingBall ball(1.0, 0.9, 5);
  SimulatorConfig config;
  config.accuracy = std::nan("");
  try {
    Simulator simulator(ball, config);
    FAIL() << "accuracy = nan was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "simulator.accuracy = nan (relative); it must be finite and > 0");
  }
}

}  // namespace
}  // namespace slung
