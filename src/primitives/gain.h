#pragma once

#include <string>

#include <Eigen/Core>

#include "leaf_system.h"

namespace slung {

/// A static linear map with direct feedthrough:
///
///   y = K u,   K ∈ R^{m×n} (or K = k·I_n for a scalar gain).
///
/// Ports: input "u" (n), output "y" (m). No state.
class Gain final : public LeafSystem {
 public:
  /// y = k u with u, y of size `size`.
  Gain(std::string name, double k, int size);
  /// y = K u with u of size K.cols() and y of size K.rows().
  Gain(std::string name, const Eigen::MatrixXd& K);

  const Eigen::MatrixXd& K() const { return K_; }

 private:
  Eigen::MatrixXd K_;
};

}  // namespace slung
