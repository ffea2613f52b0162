#include "simbody_pendulum.h"

#include <cmath>
#include <stdexcept>

#include <Simbody.h>
#include "text_format.h"

namespace slung::experiments {

struct SimbodyPendulum::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Pin pin;
  SimTK::Force::MobilityDiscreteForce torque;
  SimTK::State default_state;
  CacheEntry<SimTK::State> scratch;  // per-context copy of default_state

  // The scratch SimTK::State of `context` at its time and continuous state,
  // with torque tau applied.
  SimTK::State& StateFor(const Context& context, double tau) const {
    SimTK::State& state = scratch.GetMutableScratch(context);
    const Eigen::VectorXd& x = context.get_continuous_state();
    state.setTime(context.get_time());
    state.updQ()[0] = x[0];
    state.updU()[0] = x[1];
    torque.setMobilityForce(state, tau);
    return state;
  }
};

SimbodyPendulum::SimbodyPendulum(std::string name, Parameters parameters)
    : LeafSystem(std::move(name)), parameters_(parameters), impl_(std::make_unique<Impl>()) {
  auto check = [](double value, const char* field) {
    if (!std::isfinite(value) || value <= 0.0) {
      throw std::invalid_argument(std::string("SimbodyPendulum: ") + field + " = " +
                                  FormatNumber(value) + " is invalid; use a finite value > 0");
    }
  };
  check(parameters_.length_m, "length_m");
  check(parameters_.mass_kg, "mass_kg");
  check(parameters_.gravity_m_per_s2, "gravity_m_per_s2");

  Impl& s = *impl_;
  // Point mass at the body origin; the pin's outboard frame sits L above it
  // (+y_B), so at θ = 0 the mass hangs at (0, −L, 0) in F_W.
  const SimTK::Body::Rigid bob(
      SimTK::MassProperties(parameters_.mass_kg, SimTK::Vec3(0), SimTK::UnitInertia(0)));
  s.pin = SimTK::MobilizedBody::Pin(s.matter.Ground(), SimTK::Transform(), bob,
                                    SimTK::Transform(SimTK::Vec3(0, parameters_.length_m, 0)));
  SimTK::Force::Gravity(s.forces, s.matter, -SimTK::YAxis, parameters_.gravity_m_per_s2);
  s.torque = SimTK::Force::MobilityDiscreteForce(s.forces, s.pin, SimTK::MobilizerUIndex(0), 0.0);
  s.default_state = s.system.realizeTopology();
  s.system.realizeModel(s.default_state);
  s.scratch = DeclareScratchEntry<SimTK::State>("Simbody state", [&s] { return s.default_state; });

  DeclareInputPort("torque", SignalInfo{{1}, "N*m", "about +z_W (pin axis)",
                                        "torque applied at the pin"});
  DeclareOutputPort(
      "angle", SignalInfo{{1}, "rad", "about +z_W from the downward vertical", "pendulum angle"},
      [](const Context& context, Eigen::VectorXd* y) { (*y)[0] = context.get_continuous_state()[0]; },
      Feedthrough::kStateOnly);
  DeclareOutputPort(
      "rate", SignalInfo{{1}, "rad/s", "about +z_W", "pendulum angular rate"},
      [](const Context& context, Eigen::VectorXd* y) { (*y)[0] = context.get_continuous_state()[1]; },
      Feedthrough::kStateOnly);
  DeclareContinuousState(Eigen::Vector2d::Zero());
}

SimbodyPendulum::~SimbodyPendulum() = default;

void SimbodyPendulum::SetAngleAndRate(Context* context, double angle_rad,
                                      double rate_rad_per_s) const {
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  x[0] = angle_rad;
  x[1] = rate_rad_per_s;
}

double SimbodyPendulum::CalcTotalEnergy(const Context& context) const {
  SimTK::State& state = impl_->StateFor(context, 0.0);
  impl_->system.realize(state, SimTK::Stage::Dynamics);
  return impl_->system.calcEnergy(state);
}

void SimbodyPendulum::DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  const double tau = EvalInput(context, 0)[0];
  SimTK::State& state = impl_->StateFor(context, tau);
  impl_->system.realize(state, SimTK::Stage::Acceleration);
  (*xdot)[0] = state.getQDot()[0];
  (*xdot)[1] = state.getUDot()[0];
}

}  // namespace slung::experiments
