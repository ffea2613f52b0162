#include "pulse.h"

#include <cmath>
#include <stdexcept>

namespace slung {

Pulse::Pulse(std::string name, const Eigen::VectorXd& value, double t_on_s, double t_off_s)
    : LeafSystem(std::move(name)), value_(value), t_on_s_(t_on_s), t_off_s_(t_off_s) {
  if (value.size() == 0) {
    throw std::invalid_argument("Pulse '" + this->name() +
                                "': value is empty; give at least one component");
  }
  if (!std::isfinite(t_on_s)) {
    throw std::invalid_argument("Pulse '" + this->name() + "': t_on_s must be finite, got " +
                                std::to_string(t_on_s));
  }
  if (!(t_off_s > t_on_s)) {
    throw std::invalid_argument("Pulse '" + this->name() + "': t_off_s = " +
                                std::to_string(t_off_s) + " must be > t_on_s = " +
                                std::to_string(t_on_s) + " (use +inf for a step)");
  }
  DeclareOutputPort(
      "y", VectorSignal(static_cast<int>(value.size()), "", "", "rectangular pulse"),
      [this](const Context& context, Eigen::VectorXd* y) {
        const double t = context.get_time();
        if (t >= t_on_s_ && t < t_off_s_) {
          *y = value_;
        } else {
          y->setZero();
        }
      },
      Feedthrough::kStateOnly);

  // The handlers do nothing: stopping and restarting the integrator at the
  // jump is the whole point.
  DeclareWitnessFunction(WitnessFunction{
      "pulse on at t_on_s", WitnessDirection::kNegativeThenNonNegative,
      [t_on_s](const Context& context) { return context.get_time() - t_on_s; },
      [](Context*) {}});
  if (std::isfinite(t_off_s)) {
    DeclareWitnessFunction(WitnessFunction{
        "pulse off at t_off_s", WitnessDirection::kNegativeThenNonNegative,
        [t_off_s](const Context& context) { return context.get_time() - t_off_s; },
        [](Context*) {}});
  }
}

std::unique_ptr<Pulse> Pulse::Step(std::string name, const Eigen::VectorXd& value,
                                   double t_step_s) {
  return std::make_unique<Pulse>(std::move(name), value, t_step_s,
                                 std::numeric_limits<double>::infinity());
}

}  // namespace slung
