#include "pulse.h"

#include <cmath>
#include <stdexcept>
#include "text_format.h"

namespace slung {

Pulse::Pulse(std::string name, const Eigen::VectorXd& value, double t_on_s, double t_off_s)
    : LeafSystem(std::move(name)), value_(value), t_on_s_(t_on_s), t_off_s_(t_off_s) {
  if (value.size() == 0) {
    throw std::invalid_argument("Pulse '" + this->name() +
                                "': value is empty; give at least one component");
  }
  if (!std::isfinite(t_on_s)) {
    throw std::invalid_argument("Pulse '" + this->name() + "': t_on_s must be finite, got " +
                                FormatNumber(t_on_s));
  }
  if (!(t_off_s > t_on_s)) {
    throw std::invalid_argument("Pulse '" + this->name() + "': t_off_s = " +
                                FormatNumber(t_off_s) + " must be > t_on_s = " +
                                FormatNumber(t_on_s) + " (use +inf for a step)");
  }
  // Discrete state [on]: the output switches in the witness handlers, so the
  // jump happens at one instant the Simulator knows (other guards that depend
  // on this output are compared just before and after it). The default state
  // is the value at t = 0.
  DeclareDiscreteState(Eigen::VectorXd::Constant(1, (0.0 >= t_on_s && 0.0 < t_off_s) ? 1.0 : 0.0));
  DeclareOutputPort(
      "y", VectorSignal(static_cast<int>(value.size()), "", "", "rectangular pulse"),
      [this](const Context& context, Eigen::VectorXd* y) {
        if (context.get_discrete_state(0)(0) > 0.5) {
          *y = value_;
        } else {
          y->setZero();
        }
      },
      Feedthrough::kStateOnly);

  DeclareWitnessFunction(WitnessFunction{
      "pulse on at t_on_s", WitnessDirection::kNegativeThenNonNegative,
      [t_on_s](const Context& context) { return context.get_time() - t_on_s; },
      [](Context* context) { context->get_mutable_discrete_state(0)(0) = 1.0; }});
  if (std::isfinite(t_off_s)) {
    DeclareWitnessFunction(WitnessFunction{
        "pulse off at t_off_s", WitnessDirection::kNegativeThenNonNegative,
        [t_off_s](const Context& context) { return context.get_time() - t_off_s; },
        [](Context* context) { context->get_mutable_discrete_state(0)(0) = 0.0; }});
  }
}

void Pulse::SetStateForTime(Context* context) const {
  const double t = context->get_time();
  context->get_mutable_discrete_state(0)(0) = (t >= t_on_s_ && t < t_off_s_) ? 1.0 : 0.0;
}

std::unique_ptr<Pulse> Pulse::Step(std::string name, const Eigen::VectorXd& value,
                                   double t_step_s) {
  return std::make_unique<Pulse>(std::move(name), value, t_step_s,
                                 std::numeric_limits<double>::infinity());
}

}  // namespace slung
