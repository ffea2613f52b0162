// Simulator::AdvanceToBeforeEvents: a stepping caller stops at an event time
// before its events, and the run equals one AdvanceTo over the whole span.
#include <cmath>
#include <memory>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "diagram_builder.h"
#include "leaf_system.h"
#include "primitives/sine.h"
#include "primitives/vector_log_sink.h"
#include "primitives/zero_order_hold.h"
#include "simulator.h"

namespace slung {
namespace {

// ẋ = (u − x)/τ.
class LowPass final : public LeafSystem {
 public:
  explicit LowPass(double tau_s) : LeafSystem("lowpass"), tau_s_(tau_s) {
    DeclareInputPort("u", VectorSignal(1));
    DeclareContinuousState(Eigen::VectorXd::Zero(1));
    DeclareOutputPort("x", VectorSignal(1), [](const Context& c, Eigen::VectorXd* y) { *y = c.get_continuous_state(); },
                      Feedthrough::kStateOnly);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    *xdot = (EvalInput(context, 0) - context.get_continuous_state()) / tau_s_;
  }
  double tau_s_;
};

// sine → 100 Hz hold → low-pass, logged at 100 Hz.
struct Loop {
  std::unique_ptr<Diagram> diagram;
  const ZeroOrderHold* hold = nullptr;
  const VectorLogSink* sink = nullptr;
};

Loop Build() {
  DiagramBuilder builder;
  auto& sine = builder.AddSystem<Sine>("sine", 1.0, 7.0, 0.3, 1);
  auto& hold = builder.AddSystem<ZeroOrderHold>("hold", VectorSignal(1), 0.01);
  auto& lowpass = builder.AddSystem<LowPass>(0.05);
  auto& sink = builder.AddSystem<VectorLogSink>("sink", 1, 0.01);
  builder.Connect(sine.get_output_port(0), hold.GetInputPort("u"));
  builder.Connect(hold.GetOutputPort("y"), lowpass.GetInputPort("u"));
  builder.Connect(lowpass.GetOutputPort("x"), sink.GetInputPort("u"));
  Loop loop;
  loop.hold = &hold;
  loop.sink = &sink;
  loop.diagram = builder.Build();
  return loop;
}

TEST(SimulatorPauseTest, StopsBeforeTheEventsAtTheBoundaryAndResumesWithThem) {
  Loop loop = Build();
  Simulator simulator(*loop.diagram);
  ASSERT_TRUE(simulator.AdvanceToBeforeEvents(0.0).succeeded());
  const auto held = [&] {
    const Context& c = loop.diagram->GetSubsystemContext(*loop.hold, simulator.get_context());
    return loop.hold->GetOutputPort("y").Eval(c)(0);
  };
  const auto samples = [&] {
    return loop.sink->GetLog(loop.diagram->GetSubsystemContext(*loop.sink, simulator.get_context())).num_samples();
  };
  // Before the first events: the hold has not sampled sin(0.3) and nothing is logged.
  EXPECT_EQ(held(), 0.0);
  EXPECT_EQ(samples(), 0);
  ASSERT_TRUE(simulator.AdvanceToBeforeEvents(0.02).succeeded());
  EXPECT_EQ(simulator.get_context().get_time(), 0.02);
  EXPECT_EQ(samples(), 2);                          // t = 0 and 0.01, not 0.02
  EXPECT_DOUBLE_EQ(held(), std::sin(7.0 * 0.01 + 0.3));  // the sample of t = 0.01
  ASSERT_TRUE(simulator.AdvanceTo(0.02).succeeded());  // the events at 0.02 only
  EXPECT_EQ(samples(), 3);
  EXPECT_DOUBLE_EQ(held(), std::sin(7.0 * 0.02 + 0.3));
}

TEST(SimulatorPauseTest, PeriodByPeriodEqualsOneAdvanceBitForBit) {
  Loop whole = Build(), stepped = Build();
  Simulator a(*whole.diagram), b(*stepped.diagram);
  ASSERT_TRUE(a.AdvanceTo(1.0).succeeded());
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(b.AdvanceToBeforeEvents(0.01 * k).succeeded());
  ASSERT_TRUE(b.AdvanceTo(1.0).succeeded());
  const VectorLog& la = whole.sink->GetLog(whole.diagram->GetSubsystemContext(*whole.sink, a.get_context()));
  const VectorLog& lb = stepped.sink->GetLog(stepped.diagram->GetSubsystemContext(*stepped.sink, b.get_context()));
  ASSERT_EQ(la.num_samples(), 101);
  ASSERT_EQ(lb.num_samples(), 101);
  EXPECT_EQ(la.times_s(), lb.times_s());
  for (int k = 0; k < 101; ++k) EXPECT_EQ(la.data()(0, k), lb.data()(0, k)) << "k = " << k;
}

}  // namespace
}  // namespace slung
