#include "constant_vector_source.h"

#include <stdexcept>

namespace slung {

ConstantVectorSource::ConstantVectorSource(std::string name, const Eigen::VectorXd& value,
                                           std::optional<SignalInfo> info)
    : LeafSystem(std::move(name)) {
  const int n = static_cast<int>(value.size());
  SignalInfo port_info = info ? *info : VectorSignal(n);
  if (port_info.size() != n) {
    throw std::invalid_argument("ConstantVectorSource '" + this->name() + "': value has size " +
                                std::to_string(n) + " but info.shape describes " +
                                std::to_string(port_info.size()) +
                                " scalars; make the shape match the value");
  }
  if (n == 0) {
    throw std::invalid_argument("ConstantVectorSource '" + this->name() +
                                "': value is empty; give at least one component");
  }
  DeclareNumericParameters(value);
  DeclareOutputPort(
      "y", port_info,
      [](const Context& context, Eigen::VectorXd* y) { *y = context.get_numeric_parameters(); },
      Feedthrough::kStateOnly);
}

}  // namespace slung
