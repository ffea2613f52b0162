#include "sine.h"

#include <stdexcept>

namespace slung {

namespace {
// Broadcasts a scalar (size 1) to `size` components; otherwise requires size `size`.
Eigen::VectorXd Broadcast(const std::string& system, const std::string& field,
                          const Eigen::VectorXd& v, int size) {
  if (v.size() == 1) return Eigen::VectorXd::Constant(size, v[0]);
  if (v.size() != size) {
    throw std::invalid_argument("Sine '" + system + "': " + field + " has size " +
                                std::to_string(v.size()) + "; give a scalar or a vector of size " +
                                std::to_string(size));
  }
  return v;
}

Eigen::VectorXd Scalar(double x) { return Eigen::VectorXd::Constant(1, x); }
}  // namespace

Sine::Sine(std::string name, const Eigen::VectorXd& amplitude,
           const Eigen::VectorXd& frequency_radps, const Eigen::VectorXd& phase_rad, int size)
    : LeafSystem(std::move(name)) {
  if (size <= 0) {
    throw std::invalid_argument("Sine '" + this->name() + "': size must be > 0, got " +
                                std::to_string(size));
  }
  amplitude_ = Broadcast(this->name(), "amplitude", amplitude, size);
  frequency_radps_ = Broadcast(this->name(), "frequency_radps", frequency_radps, size);
  phase_rad_ = Broadcast(this->name(), "phase_rad", phase_rad, size);
  DeclareOutputPort(
      "y", VectorSignal(size, "", "", "A sin(w t + phi)"),
      [this](const Context& context, Eigen::VectorXd* y) {
        const double t = context.get_time();
        *y = amplitude_.array() * (frequency_radps_.array() * t + phase_rad_.array()).sin();
      },
      Feedthrough::kStateOnly);
}

Sine::Sine(std::string name, double amplitude, double frequency_radps, double phase_rad, int size)
    : Sine(std::move(name), Scalar(amplitude), Scalar(frequency_radps), Scalar(phase_rad), size) {}

}  // namespace slung
