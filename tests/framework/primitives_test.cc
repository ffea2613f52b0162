#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include <Eigen/Core>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagram_builder.h"
#include "leaf_system.h"
#include "primitives/adder.h"
#include "primitives/band_limited_white_noise.h"
#include "primitives/constant_vector_source.h"
#include "primitives/gain.h"
#include "primitives/pulse.h"
#include "primitives/sine.h"
#include "primitives/vector_log_sink.h"
#include "primitives/zero_order_hold.h"
#include "simulator.h"

namespace slung {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Runs every periodic discrete update of `system` at the context's time, the
// way the Simulator does (each update sees the pre-update context).
void ApplyDiscreteUpdates(const LeafSystem& system, Context* context) {
  DiscreteValues next = context->CopyDiscreteValues();
  for (const auto& e : system.periodic_events()) {
    if (e.kind == PeriodicEvent::Kind::kDiscreteUpdate) e.update(*context, &next);
  }
  context->SetDiscreteValues(std::move(next));
}

void RunPublishes(const LeafSystem& system, const Context& context) {
  for (const auto& e : system.periodic_events()) {
    if (e.kind == PeriodicEvent::Kind::kPublish) e.publish(context);
  }
}

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// ẋ = u: integrates its input (used to check what the Simulator feeds it).
class Integrator final : public LeafSystem {
 public:
  Integrator(std::string name, int size) : LeafSystem(std::move(name)) {
    DeclareInputPort("u", VectorSignal(size));
    DeclareContinuousState(Eigen::VectorXd::Zero(size));
    DeclareOutputPort(
        "x", VectorSignal(size),
        [](const Context& context, Eigen::VectorXd* x) { *x = context.get_continuous_state(); },
        Feedthrough::kStateOnly);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    *xdot = EvalInput(context, 0);
  }
};

// ---------------------------------------------------------------- ZeroOrderHold

// The held value is zero by default and SetInitialHeldValue replaces it.
TEST(ZeroOrderHoldTest, InitialHeldValue) {
  ZeroOrderHold zoh("zoh", VectorSignal(3, "N"), 0.01);
  auto context = zoh.CreateDefaultContext();
  zoh.GetInputPort("u").FixValue(context.get(), Vec({7, 8, 9}));
  EXPECT_EQ(zoh.EvalOutput(*context, 0), Eigen::VectorXd::Zero(3));
  zoh.SetInitialHeldValue(context.get(), Vec({1, 2, 3}));
  EXPECT_EQ(zoh.EvalOutput(*context, 0), Vec({1, 2, 3}));
}

// An initial held value of the wrong size is rejected, naming both sizes.
TEST(ZeroOrderHoldTest, RejectsWrongSizeInitialHeldValue) {
  ZeroOrderHold zoh("zoh", VectorSignal(3, "N"), 0.01);
  auto context = zoh.CreateDefaultContext();
  EXPECT_THAT([&] { zoh.SetInitialHeldValue(context.get(), Vec({1, 2})); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "ZeroOrderHold 'zoh': initial held value has size 2, expected 3 (the size of "
                  "port 'u')")));
}

// A sample copies u into y; y then ignores u until the next sample.
TEST(ZeroOrderHoldTest, SampleAndHold) {
  ZeroOrderHold zoh("zoh", VectorSignal(2), 0.05, 0.01);
  ASSERT_EQ(zoh.periodic_events().size(), 1u);
  EXPECT_EQ(zoh.periodic_events()[0].period_s, 0.05);
  EXPECT_EQ(zoh.periodic_events()[0].offset_s, 0.01);
  EXPECT_FALSE(zoh.GetOutputPort("y").direct_feedthrough());
  auto context = zoh.CreateDefaultContext();
  zoh.GetInputPort("u").FixValue(context.get(), Vec({1.5, -2.5}));
  context->SetTime(0.01);
  ApplyDiscreteUpdates(zoh, context.get());
  EXPECT_EQ(zoh.EvalOutput(*context, 0), Vec({1.5, -2.5}));
  zoh.GetInputPort("u").FixValue(context.get(), Vec({4.0, 5.0}));
  context->SetTime(0.03);
  EXPECT_EQ(zoh.EvalOutput(*context, 0), Vec({1.5, -2.5}));
  ApplyDiscreteUpdates(zoh, context.get());
  EXPECT_EQ(zoh.EvalOutput(*context, 0), Vec({4.0, 5.0}));
}

// A non-positive period is rejected with the field name and value.
TEST(ZeroOrderHoldTest, RejectsZeroPeriod) {
  EXPECT_THAT([] { ZeroOrderHold("zoh", VectorSignal(1), 0.0); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("system 'zoh': event period_s must be finite and >= 1e-9 s, got 0")));
}

// A negative offset is rejected with the field name and value.
TEST(ZeroOrderHoldTest, RejectsNegativeOffset) {
  EXPECT_THAT([] { ZeroOrderHold("zoh", VectorSignal(1), 0.01, -1.0); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("system 'zoh': event offset_s must be finite and >= 0, got -1")));
}

// ---------------------------------------------------------- ConstantVectorSource

// y is the value, and a context can override it through its parameters.
TEST(ConstantVectorSourceTest, OutputsValueAndParameterOverride) {
  ConstantVectorSource source("c", Vec({0.2, -0.1, 0.3}), VectorSignal(3, "N", "F_I (NED)"));
  auto context = source.CreateDefaultContext();
  EXPECT_EQ(source.EvalOutput(*context, 0), Vec({0.2, -0.1, 0.3}));
  EXPECT_EQ(source.GetOutputPort("y").info().units, "N");
  context->get_mutable_numeric_parameters() = Vec({1, 2, 3});
  EXPECT_EQ(source.EvalOutput(*context, 0), Vec({1, 2, 3}));
}

// A SignalInfo whose size differs from the value is rejected.
TEST(ConstantVectorSourceTest, RejectsInfoSizeMismatch) {
  EXPECT_THAT([] { ConstantVectorSource("c", Vec({1, 2}), VectorSignal(3)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "ConstantVectorSource 'c': value has size 2 but info.shape describes 3 scalars; "
                  "make the shape match the value")));
}

// -------------------------------------------------------------------------- Sine

// y_i = A_i sin(ω_i t + φ_i) per component, with scalars broadcast.
TEST(SineTest, MatchesFormula) {
  Sine sine("s", Vec({0.2, 0.1, 2.0}), Vec({0.4, 0.2, 3.0}), Vec({0.0, 1.0, -0.5}), 3);
  auto context = sine.CreateDefaultContext();
  for (double t : {0.0, 0.3, 38.0, 47.9}) {
    context->SetTime(t);
    const Eigen::VectorXd& y = sine.EvalOutput(*context, 0);
    EXPECT_NEAR(y[0], 0.2 * std::sin(0.4 * t), 1e-15);
    EXPECT_NEAR(y[1], 0.1 * std::sin(0.2 * t + 1.0), 1e-15);
    EXPECT_NEAR(y[2], 2.0 * std::sin(3.0 * t - 0.5), 1e-14);
  }
  Sine scalar("s2", 0.5, 2.0, 0.25, 2);
  auto c2 = scalar.CreateDefaultContext();
  c2->SetTime(1.1);
  EXPECT_NEAR(scalar.EvalOutput(*c2, 0)[1], 0.5 * std::sin(2.2 + 0.25), 1e-15);
}

// A parameter vector of the wrong size is rejected.
TEST(SineTest, RejectsSizeMismatch) {
  EXPECT_THAT([] { Sine("s", Vec({1, 2}), Vec({1}), Vec({0}), 3); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "Sine 's': amplitude has size 2; give a scalar or a vector of size 3")));
}

// ------------------------------------------------------------------------- Pulse

// y = value on [t_on, t_off), 0 elsewhere (both edges checked at the exact time,
// with the on/off state set for that time as the witness handlers would).
TEST(PulseTest, TimeWindow) {
  Pulse pulse("gust", Vec({0, 5, 0}), 68.0, 73.0);
  auto context = pulse.CreateDefaultContext();
  const double before_on = std::nextafter(68.0, 0.0);
  const double before_off = std::nextafter(73.0, 0.0);
  const std::pair<double, double> expected[] = {
      {0.0, 0.0}, {before_on, 0.0}, {68.0, 5.0}, {70.0, 5.0}, {before_off, 5.0}, {73.0, 0.0}};
  for (const auto& [t, y1] : expected) {
    context->SetTime(t);
    pulse.SetStateForTime(context.get());
    EXPECT_EQ(pulse.EvalOutput(*context, 0), Vec({0, y1, 0})) << "t = " << t;
  }
}

// Witness guards are t − t_on and t − t_off; a step has only the first.
TEST(PulseTest, WitnessGuards) {
  Pulse pulse("p", Vec({1}), 2.0, 3.5);
  ASSERT_EQ(pulse.witness_functions().size(), 2u);
  auto context = pulse.CreateDefaultContext();
  context->SetTime(1.25);
  EXPECT_EQ(pulse.witness_functions()[0].guard(*context), 1.25 - 2.0);
  EXPECT_EQ(pulse.witness_functions()[1].guard(*context), 1.25 - 3.5);
  for (const auto& w : pulse.witness_functions()) {
    EXPECT_EQ(w.direction, WitnessDirection::kNegativeThenNonNegative);
  }
  auto step = Pulse::Step("step", Vec({2}), 1.0);
  EXPECT_EQ(step->witness_functions().size(), 1u);
  auto c2 = step->CreateDefaultContext();
  c2->SetTime(1e6);
  EXPECT_EQ(step->EvalOutput(*c2, 0), Vec({0}));  // the state switches only in the handler
  step->witness_functions()[0].handler(c2.get());
  EXPECT_EQ(step->EvalOutput(*c2, 0), Vec({2}));
}

// t_off must come after t_on.
TEST(PulseTest, RejectsEmptyWindow) {
  EXPECT_THAT([] { Pulse("p", Vec({1}), 2.0, 2.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "Pulse 'p': t_off_s = 2 must be > t_on_s = 2 (use +inf for a step)")));
}

// Integrating a pulse gives value·(t_off − t_on) exactly (the witnesses stop the
// integrator at both edges), for each integration scheme.
TEST(PulseTest, IntegratedBySimulator) {
  for (const char* scheme : {"cvode_bdf", "cvode_adams", "arkode_erk"}) {
    DiagramBuilder builder;
    auto& pulse = builder.AddSystem<Pulse>("pulse", Vec({3.0, -1.0}), 0.3137, 0.7071);
    auto& integrator = builder.AddSystem<Integrator>("integrator", 2);
    builder.Connect(pulse.GetOutputPort("y"), integrator.GetInputPort("u"));
    auto diagram = builder.Build();
    SimulatorConfig config;
    config.integration_scheme = scheme;
    config.accuracy = 1e-10;
    config.max_step_size = 0.1;
    Simulator simulator(*diagram, config);
    const SimulatorStatus status = simulator.AdvanceTo(1.0);
    ASSERT_TRUE(status.succeeded()) << scheme << ": " << status.ToString();
    const Eigen::VectorXd& x =
        diagram->GetSubsystemContext(integrator, simulator.get_context()).get_continuous_state();
    const double width = 0.7071 - 0.3137;
    EXPECT_NEAR(x[0], 3.0 * width, 1e-9) << scheme;
    EXPECT_NEAR(x[1], -1.0 * width, 1e-9) << scheme;
    // Each edge stops the integrator once.
    EXPECT_EQ(simulator.statistics().witness_triggers, 2) << scheme;
  }
}

// -------------------------------------------------------------------------- Gain

// y = k u for a scalar gain and y = K u for a matrix gain, with direct feedthrough.
TEST(GainTest, ScalarAndMatrix) {
  Gain scalar("k", 2.5, 3);
  auto c1 = scalar.CreateDefaultContext();
  scalar.GetInputPort("u").FixValue(c1.get(), Vec({1, -2, 4}));
  EXPECT_EQ(scalar.EvalOutput(*c1, 0), Vec({2.5, -5, 10}));
  EXPECT_TRUE(scalar.GetOutputPort("y").direct_feedthrough());

  Eigen::MatrixXd K(2, 3);
  K << 1, 2, 3, -4, 5, -6;
  Gain matrix("K", K);
  EXPECT_EQ(matrix.GetInputPort("u").size(), 3);
  EXPECT_EQ(matrix.GetOutputPort("y").size(), 2);
  auto c2 = matrix.CreateDefaultContext();
  matrix.GetInputPort("u").FixValue(c2.get(), Vec({1, 1, 2}));
  EXPECT_EQ(matrix.EvalOutput(*c2, 0), Vec({9, -11}));
}

// ------------------------------------------------------------------------- Adder

// y is the sum of inputs "u0".."u{n-1}".
TEST(AdderTest, Sums) {
  Adder adder("sum", 3, 2);
  ASSERT_EQ(adder.num_input_ports(), 3);
  auto context = adder.CreateDefaultContext();
  adder.GetInputPort("u0").FixValue(context.get(), Vec({1, 2}));
  adder.GetInputPort("u1").FixValue(context.get(), Vec({10, 20}));
  adder.GetInputPort("u2").FixValue(context.get(), Vec({-0.5, 0.25}));
  EXPECT_EQ(adder.EvalOutput(*context, 0), Vec({10.5, 22.25}));
}

// An adder without inputs is rejected.
TEST(AdderTest, RejectsZeroInputs) {
  EXPECT_THAT([] { Adder("bad", 0, 2); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Adder 'bad': num_inputs must be > 0, got 0")));
}

// --------------------------------------------------------- BandLimitedWhiteNoise

// Simulink's noise power P and sample time Ts give σ = sqrt(P/Ts) (docs/equations.md §11: 0.01).
TEST(BandLimitedWhiteNoiseTest, SimulinkConversion) {
  EXPECT_NEAR(BandLimitedWhiteNoise::StdDevFromSimulinkNoisePower(1e-6, 0.01), 0.01, 1e-15);
  EXPECT_NEAR(BandLimitedWhiteNoise::StdDevFromSimulinkNoisePower(1e-4, 0.01), 0.1, 1e-15);
}

// The conversion needs a positive sample time.
TEST(BandLimitedWhiteNoiseTest, SimulinkConversionRejectsZeroSampleTime) {
  EXPECT_THAT([] { BandLimitedWhiteNoise::StdDevFromSimulinkNoisePower(1e-6, 0.0); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("sample_period_s must be finite and > 0, got 0")));
}

// Sample k of channel c is σ_c·BoxMuller(draws 2k, 2k+1 of mt19937_64(seed + c)),
// checked against a direct evaluation of that definition.
TEST(BandLimitedWhiteNoiseTest, DefinitionOfSamples) {
  const std::uint64_t seed = 20260101;
  BandLimitedWhiteNoise noise("w", 3, 0.01, Vec({0.1, 2.0, 0.0}), seed);
  for (int c = 0; c < 3; ++c) {
    std::mt19937_64 generator(seed + c);
    for (int k = 0; k < 50; ++k) {
      const std::uint64_t a = generator();
      const std::uint64_t b = generator();
      const double u1 = 1.0 - static_cast<double>(a >> 11) / 9007199254740992.0;
      const double u2 = static_cast<double>(b >> 11) / 9007199254740992.0;
      const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
      const double sigma = c == 0 ? 0.1 : (c == 1 ? 2.0 : 0.0);
      EXPECT_NEAR(noise.Sample(k)[c], sigma * z, 1e-15 * std::max(1.0, std::abs(sigma * z)))
          << "c = " << c << ", k = " << k;
    }
  }
}

// The discrete update at t = kT holds sample k; sequential and out-of-order
// sampling agree, and the default state is sample 0.
TEST(BandLimitedWhiteNoiseTest, UpdateHoldsSampleK) {
  BandLimitedWhiteNoise noise("w", 2, 0.01, 0.5, 7);
  EXPECT_FALSE(noise.GetOutputPort("y").direct_feedthrough());
  auto context = noise.CreateDefaultContext();
  EXPECT_EQ(noise.EvalOutput(*context, 0), noise.Sample(0));
  for (int k : {0, 1, 2, 3, 10, 11, 5, 6, 400}) {
    context->SetTime(k * 0.01);
    ApplyDiscreteUpdates(noise, context.get());
    EXPECT_EQ(noise.EvalOutput(*context, 0), noise.Sample(k)) << "k = " << k;
  }
  EXPECT_NE(noise.Sample(3)[0], noise.Sample(3)[1]);
}

// 20000 samples have mean 0 and std σ within 3 standard errors and lag-1
// autocorrelation within 3/sqrt(N) of 0.
TEST(BandLimitedWhiteNoiseTest, Statistics) {
  const double sigma = 0.1;
  const int n = 20000;
  BandLimitedWhiteNoise noise("w", 1, 0.01, sigma, 12345);
  auto context = noise.CreateDefaultContext();
  Eigen::VectorXd samples(n);
  for (int k = 0; k < n; ++k) {
    context->SetTime(k * 0.01);
    ApplyDiscreteUpdates(noise, context.get());
    samples[k] = noise.EvalOutput(*context, 0)[0];
  }
  const double mean = samples.mean();
  const double std_dev = std::sqrt((samples.array() - mean).square().sum() / (n - 1));
  const Eigen::ArrayXd centered = samples.array() - mean;
  const double lag1 = (centered.head(n - 1) * centered.tail(n - 1)).sum() / centered.square().sum();
  EXPECT_LT(std::abs(mean), 3.0 * sigma / std::sqrt(n));
  EXPECT_LT(std::abs(std_dev - sigma), 3.0 * sigma / std::sqrt(2.0 * n));
  EXPECT_LT(std::abs(lag1), 3.0 / std::sqrt(n));
}

// A std_dev vector of the wrong size is rejected.
TEST(BandLimitedWhiteNoiseTest, RejectsWrongSizeStdDev) {
  EXPECT_THAT([] { BandLimitedWhiteNoise("w", 3, 0.01, Vec({1, 2}), 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "BandLimitedWhiteNoise 'w': std_dev has size 2; give a scalar or a vector of "
                  "size 3")));
}

// A negative std_dev is rejected.
TEST(BandLimitedWhiteNoiseTest, RejectsNegativeStdDev) {
  EXPECT_THAT([] { BandLimitedWhiteNoise("w", 3, 0.01, -1.0, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "BandLimitedWhiteNoise 'w': std_dev must be finite and >= 0 in every channel")));
}

// ----------------------------------------------------------------- VectorLogSink

// Each publish appends (t, u); the log belongs to the context, not the system.
TEST(VectorLogSinkTest, RecordsIntoContext) {
  VectorLogSink sink("log", 2, 0.1);
  ASSERT_EQ(sink.periodic_events().size(), 1u);
  EXPECT_EQ(sink.periodic_events()[0].kind, PeriodicEvent::Kind::kPublish);
  auto context = sink.CreateDefaultContext();
  auto other = sink.CreateDefaultContext();
  for (int k = 0; k < 4; ++k) {
    context->SetTime(0.1 * k);
    sink.GetInputPort("u").FixValue(context.get(), Vec({1.0 * k, -2.0 * k}));
    RunPublishes(sink, *context);
  }
  const VectorLog& log = sink.GetLog(*context);
  ASSERT_EQ(log.num_samples(), 4);
  EXPECT_EQ(log.data().rows(), 2);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(log.times_s()[k], 0.1 * k);
    EXPECT_EQ(log.data()(0, k), 1.0 * k);
    EXPECT_EQ(log.data()(1, k), -2.0 * k);
  }
  EXPECT_EQ(sink.GetLog(*other).num_samples(), 0);
  sink.ClearLog(*context);
  EXPECT_EQ(sink.GetLog(*context).num_samples(), 0);
}

// Appending a sample of the wrong size is rejected.
TEST(VectorLogTest, RejectsWrongSize) {
  VectorLog log(3);
  EXPECT_THAT([&] { log.Append(0.0, Vec({1, 2})); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "VectorLog::Append: value has size 2, the log holds samples of size 3")));
}

// In a diagram, a ZOH fed by a sine and logged at its own rate shows u(t_k).
TEST(ZeroOrderHoldTest, SimulatedHoldOfSine) {
  DiagramBuilder builder;
  auto& sine = builder.AddSystem<Sine>("sine", 1.0, 2.0, 0.3, 1);
  auto& zoh = builder.AddSystem<ZeroOrderHold>("zoh", VectorSignal(1), 0.05, 0.01);
  auto& sink = builder.AddSystem<VectorLogSink>("sink", 1, 0.01);
  builder.Connect(sine.GetOutputPort("y"), zoh.GetInputPort("u"));
  builder.Connect(zoh.GetOutputPort("y"), sink.GetInputPort("u"));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  ASSERT_TRUE(simulator.AdvanceTo(1.0).succeeded());
  const VectorLog& log = sink.GetLog(diagram->GetSubsystemContext(sink, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 101);
  for (int i = 0; i < log.num_samples(); ++i) {
    // Sample i at t = 0.01 i holds u at the last ZOH time 0.01 + 0.05 j ≤ t.
    const double expected =
        i < 1 ? 0.0 : std::sin(2.0 * (0.01 + 0.05 * ((i - 1) / 5)) + 0.3);
    EXPECT_NEAR(log.data()(0, i), expected, 1e-15) << "i = " << i;
  }
}

}  // namespace
}  // namespace slung
