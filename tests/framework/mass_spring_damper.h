#pragma once

#include <memory>

#include <Eigen/Core>

#include "diagram.h"
#include "diagram_builder.h"
#include "leaf_system.h"
#include "primitives/gain.h"
#include "primitives/vector_log_sink.h"
#include "primitives/zero_order_hold.h"

namespace slung::test_systems {

// m ẍ = f − k x − c v. State [x_m, v_mps]; input "f" (1, N); output "state" (2).
class MassSpringDamper final : public LeafSystem {
 public:
  MassSpringDamper(double mass_kg, double stiffness_Npm, double damping_Nspm)
      : LeafSystem("msd"), m_(mass_kg), k_(stiffness_Npm), c_(damping_Nspm) {
    DeclareInputPort("f", VectorSignal(1, "N"));
    DeclareContinuousState(Eigen::Vector2d(1.0, 0.0));
    DeclareOutputPort(
        "state", VectorSignal(2, "m, m/s"),
        [](const Context& context, Eigen::VectorXd* y) { *y = context.get_continuous_state(); },
        Feedthrough::kStateOnly);
  }
  Eigen::Matrix2d A() const {
    Eigen::Matrix2d a;
    a << 0, 1, -k_ / m_, -c_ / m_;
    return a;
  }
  Eigen::Vector2d B() const { return Eigen::Vector2d(0, 1 / m_); }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    const Eigen::VectorXd& x = context.get_continuous_state();
    *xdot = A() * x + B() * EvalInput(context, 0)[0];
  }
  double m_, k_, c_;
};

/// The mass-spring-damper (1.3 kg, 4 N/m, 0.2 N·s/m) under a PD law
/// f = K x (K = [−6, −2.4]) held by a ZOH every `hold_period_s`, its state
/// logged every `log_period_s`.
struct SampledPdLoop {
  std::unique_ptr<Diagram> diagram;
  const MassSpringDamper* plant = nullptr;
  const VectorLogSink* sink = nullptr;
  Eigen::MatrixXd K;
};

inline SampledPdLoop BuildSampledPdLoop(double hold_period_s, double log_period_s) {
  DiagramBuilder builder;
  SampledPdLoop loop;
  loop.K.resize(1, 2);
  loop.K << -6.0, -2.4;
  auto& plant = builder.AddSystem<MassSpringDamper>(1.3, 4.0, 0.2);
  auto& pd = builder.AddSystem<Gain>("pd", loop.K);
  auto& zoh = builder.AddSystem<ZeroOrderHold>("zoh", VectorSignal(1, "N"), hold_period_s);
  auto& sink = builder.AddSystem<VectorLogSink>("sink", 2, log_period_s);
  builder.Connect(plant.GetOutputPort("state"), pd.GetInputPort("u"));
  builder.Connect(pd.GetOutputPort("y"), zoh.GetInputPort("u"));
  builder.Connect(zoh.GetOutputPort("y"), plant.GetInputPort("f"));
  builder.Connect(plant.GetOutputPort("state"), sink.GetInputPort("u"));
  loop.plant = &plant;
  loop.sink = &sink;
  loop.diagram = builder.Build();
  return loop;
}

}  // namespace slung::test_systems
