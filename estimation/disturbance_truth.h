#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "leaf_system.h"
#include "slung_load_description.h"

namespace slung::estimation {

/// The effective disturbances of Eq. (7) at one instant.
struct EffectiveDisturbances {
  Eigen::Vector3d delta_T_I_N = Eigen::Vector3d::Zero();   ///< Δ_T, F_I.
  Eigen::Vector3d delta_R_P_Nm = Eigen::Vector3d::Zero();  ///< Δ_R, F_P.
  std::vector<Eigen::Vector3d> delta_perp_I_N;             ///< Δ_⊥j, F_I.
};

/// True effective disturbances, Eq. (7) (docs/equations.md §3), for logging beside the
/// estimates:
///   P⊥j = 1 − L_jL_jᵀ/l_j², Δ_∥j = L_jL_jᵀΔ_j/l_j², Δ_⊥j = P⊥jΔ_j,
///   Δ_T = Δ_t + Σ Δ_∥j (F_I),  Δ_R = Δ_r + Σ t_j^× R_PI Δ_∥j (F_P),
/// with L_j = [r_j; −sqrt(l_j² − |r_j|²)].
///
/// Input ports: `disturbance_payload_force` Δ_t (3, N, F_I),
/// `disturbance_payload_torque` Δ_r (3, N·m, F_P), `disturbance_quad_force`
/// Δ_j (N×3, N, F_I), `payload_rotation` (9, row-major R_IP), `cable_tip`
/// (N×2, m, F_I x,y).
/// Output ports (direct feedthrough): `delta_T_true` (3, N, F_I),
/// `delta_R_true` (3, N·m, F_P), `delta_perp_true` (N×3, N, F_I).
class DisturbanceTruth : public LeafSystem {
 public:
  /// `description` is the true plant's (anchors, cable lengths).
  DisturbanceTruth(std::string name, plant::SlungLoadDescription description);

  static EffectiveDisturbances Calc(const plant::SlungLoadDescription& description,
                                    const Eigen::Matrix3d& R_IP,
                                    const std::vector<Eigen::Vector2d>& cable_tip_I_m,
                                    const Eigen::Vector3d& delta_t_I_N,
                                    const Eigen::Vector3d& delta_r_P_Nm,
                                    const std::vector<Eigen::Vector3d>& delta_quad_I_N);

 private:
  struct Inputs {
    const InputPort* disturbance_payload_force;
    const InputPort* disturbance_payload_torque;
    const InputPort* disturbance_quad_force;
    const InputPort* payload_rotation;
    const InputPort* cable_tip;
  };

  EffectiveDisturbances CalcFromInputs(const Context& context) const;

  plant::SlungLoadDescription description_;
  Inputs in_{};
  CacheEntry<EffectiveDisturbances> disturbances_;  // CalcFromInputs, once per change
};

}  // namespace slung::estimation
