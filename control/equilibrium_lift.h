#pragma once

#include <vector>

#include <Eigen/Core>

#include "control_configuration.h"
#include "slung_load_description.h"

namespace slung::control {

/// Result of Eq. (18), per quadrotor, F_I.
struct EquilibriumLift {
  std::vector<Eigen::Vector3d> f_d_I_N;  ///< f̂_d,j: cable force the payload needs from cable j.
  std::vector<Eigen::Vector3d> f_t_I_N;  ///< f̂_t,j: trimming lift of quad j.
  std::vector<Eigen::Vector2d> r_d_I_m;  ///< r̂_j,d: equilibrium cable tip (x, y).
};

/// Equilibrium lift, Eq. (18) (docs/equations.md §8, correct as printed):
///   f̂_d,j = −a_j (m_p g_I + Δ̂_T + R_IP E_j Δ̂_R),
///   f̂_t,j = −m_j g_I + f̂_d,j − Δ̂_⊥j,
///   r̂_j,d = l_j (f̂_d,j)_xy / ‖f̂_d,j‖   (0 when ‖f̂_d,j‖ = 0).
/// Then Σ f̂_d,j = −(m_p g_I + Δ̂_T) and Σ t_j^× R_PI f̂_d,j = −Δ̂_R (Eq. 12–13).
/// Masses, lengths and g come from the controller's model `model`.
EquilibriumLift CalcEquilibriumLift(const ControlConfiguration& configuration,
                                    const plant::SlungLoadDescription& model,
                                    const Eigen::Matrix3d& R_IP,
                                    const Eigen::Vector3d& delta_T_I_N,
                                    const Eigen::Vector3d& delta_R_P_Nm,
                                    const std::vector<Eigen::Vector3d>& delta_perp_I_N);

/// The zero-disturbance hover trim of the virtual force, what the outer loops
/// output before their first update (N×3 stacked, N, F_I):
///   f_v,j = −(m_j + a_j m_p) g_I.
Eigen::VectorXd HoverVirtualForce(const ControlConfiguration& configuration,
                                  const plant::SlungLoadDescription& model);

}  // namespace slung::control
