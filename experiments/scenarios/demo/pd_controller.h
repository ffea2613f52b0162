#pragma once

#include <string>

#include "leaf_system.h"

namespace slung::experiments {

/// Proportional-derivative angle controller (stateless; made discrete by a
/// ZeroOrderHold on its output):
///
///   τ = k_p (θ* − θ) − k_d θ̇
///
/// Ports:
///   input  "angle"  (1, rad): θ.
///   input  "rate"   (1, rad/s): θ̇.
///   output "torque" (1, N·m): τ (direct feedthrough).
class PdController final : public LeafSystem {
 public:
  /// Throws std::invalid_argument for negative or non-finite gains or a
  /// non-finite target.
  PdController(std::string name, double kp_Nm_per_rad, double kd_Nms_per_rad,
               double target_angle_rad);

 private:
  double kp_;
  double kd_;
  double target_rad_;
};

}  // namespace slung::experiments
