#pragma once

#include <Eigen/Core>

#include "leaf_system.h"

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

}  // namespace slung::test_systems
