#pragma once

#include <string>

#include <Eigen/Core>

#include "leaf_system.h"

namespace slung {

/// A sinusoid per component:
///
///   y_i(t) = A_i sin(ω_i t + φ_i),   i = 0 .. n−1,
///
/// with t the absolute simulation time in s. Each of A, ω (rad/s) and φ (rad)
/// is either a scalar (used for every component) or a vector of size n.
///
/// Ports: output "y" (n; units those of A). No inputs, no state.
class Sine final : public LeafSystem {
 public:
  Sine(std::string name, const Eigen::VectorXd& amplitude, const Eigen::VectorXd& frequency_radps,
       const Eigen::VectorXd& phase_rad, int size);
  Sine(std::string name, double amplitude, double frequency_radps, double phase_rad, int size);

  const Eigen::VectorXd& amplitude() const { return amplitude_; }
  const Eigen::VectorXd& frequency_radps() const { return frequency_radps_; }
  const Eigen::VectorXd& phase_rad() const { return phase_rad_; }

 private:
  Eigen::VectorXd amplitude_;
  Eigen::VectorXd frequency_radps_;
  Eigen::VectorXd phase_rad_;
};

}  // namespace slung
