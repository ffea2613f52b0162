#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "leaf_system.h"
#include "signal_info.h"

namespace slung {

/// A constant signal: y(t) = value.
///
/// The value is the system's numeric parameter vector, so one Context may
/// override it (get_mutable_numeric_parameters) without rebuilding the diagram.
///
/// Ports: output "y" (n = value.size(); units and frame from `info`, default a
/// flat vector with no units or frame, which connects to any input of size n).
/// No inputs, no state.
class ConstantVectorSource final : public LeafSystem {
 public:
  ConstantVectorSource(std::string name, const Eigen::VectorXd& value,
                       std::optional<SignalInfo> info = std::nullopt);
};

}  // namespace slung
