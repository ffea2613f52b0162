#include "adder.h"

#include <stdexcept>

namespace slung {

Adder::Adder(std::string name, int num_inputs, int size) : LeafSystem(std::move(name)) {
  if (num_inputs <= 0) {
    throw std::invalid_argument("Adder '" + this->name() + "': num_inputs must be > 0, got " +
                                std::to_string(num_inputs));
  }
  if (size <= 0) {
    throw std::invalid_argument("Adder '" + this->name() + "': size must be > 0, got " +
                                std::to_string(size));
  }
  for (int i = 0; i < num_inputs; ++i) DeclareInputPort("u" + std::to_string(i), VectorSignal(size));
  DeclareOutputPort("y", VectorSignal(size), [this](const Context& context, Eigen::VectorXd* y) {
    y->setZero();
    for (int i = 0; i < num_input_ports(); ++i) *y += EvalInput(context, i);
  });
}

}  // namespace slung
