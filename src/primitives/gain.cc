#include "gain.h"

#include <stdexcept>

namespace slung {

namespace {
Eigen::MatrixXd ScalarGain(const std::string& name, double k, int size) {
  if (size <= 0) {
    throw std::invalid_argument("Gain '" + name + "': size must be > 0, got " +
                                std::to_string(size));
  }
  return k * Eigen::MatrixXd::Identity(size, size);
}
}  // namespace

Gain::Gain(std::string name, double k, int size) : Gain(name, ScalarGain(name, k, size)) {}

Gain::Gain(std::string name, const Eigen::MatrixXd& K) : LeafSystem(std::move(name)), K_(K) {
  if (K.rows() == 0 || K.cols() == 0) {
    throw std::invalid_argument("Gain '" + this->name() + "': K is " + std::to_string(K.rows()) +
                                "x" + std::to_string(K.cols()) + "; give a non-empty matrix");
  }
  DeclareInputPort("u", VectorSignal(static_cast<int>(K.cols())));
  DeclareOutputPort("y", VectorSignal(static_cast<int>(K.rows())),
                    [this](const Context& context, Eigen::VectorXd* y) {
                      *y = K_ * EvalInput(context, 0);
                    });
}

}  // namespace slung
