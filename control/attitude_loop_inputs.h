#pragma once

#include <optional>

#include "leaf_system.h"

namespace slung::control {

/// The input ports every inner loop reads (AttitudeTracker,
/// ContinuousAttitudeTracker, Px4AttitudeController), declared in this order:
/// - `virtual_force` (N×3, N, F_I) f_v,j, `quad_yaw_command` (N, rad) ψ_j,
///   `reference_sample_time` (1, s) and `reference_sampled` (1, 0 before the
///   first outer-loop update), from the outer loop's OuterLoop ports
///   (`virtual_force`, `quad_yaw_command`, `sample_time`, `sampled`);
/// - `quad_quaternion` (N×4, w x y z of R_Ij) and `quad_angular_velocity`
///   (N×3, rad/s, F_j), from the plant.
struct AttitudeLoopInputs {
  /// No ports (the members are null until assigned from a declaring instance).
  AttitudeLoopInputs() = default;
  /// Declares the ports through `declare` (the block's
  /// LeafSystem::input_port_declarer(), in its constructor).
  AttitudeLoopInputs(int num_quads, const InputPortDeclarer& declare);

  const InputPort* virtual_force = nullptr;
  const InputPort* quad_yaw_command = nullptr;
  const InputPort* reference_sample_time = nullptr;
  const InputPort* reference_sampled = nullptr;
  const InputPort* quad_quaternion = nullptr;
  const InputPort* quad_angular_velocity = nullptr;

  /// The inputs' values in a context of the block (references into it).
  struct Values {
    const Eigen::VectorXd& f_v;  ///< f_v,j (N×3, N, F_I).
    const Eigen::VectorXd& yaw;  ///< ψ_j (N, rad).
    std::optional<double> sample_time;  ///< reference sample time (s); none before the first.
    const Eigen::VectorXd& q;    ///< R_Ij as w x y z (N×4).
    const Eigen::VectorXd& w;    ///< ω_j (N×3, rad/s, F_j).
  };
  Values Eval(const Context& context) const;
};

}  // namespace slung::control
