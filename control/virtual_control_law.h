#pragma once

#include <vector>

#include <Eigen/Core>

#include "control_configuration.h"
#include "equilibrium_lift.h"
#include "path_following_gains.h"
#include "path_segment.h"
#include "slung_load_description.h"
#include "slung_load_measurement.h"

namespace slung::control {

/// Everything Eq. (14)–(15) produce at one sample.
struct VirtualControlResult {
  std::vector<Eigen::Vector3d> f_v_I_N;  ///< f_v,j, virtual control force, F_I.
  EquilibriumLift lift;                  ///< f̂_d,j, f̂_t,j, r̂_j,d (Eq. 18).
  Eigen::Vector3d e_r = Eigen::Vector3d::Zero();      ///< attitude error, F_P.
  Eigen::Vector3d e_r_dot = Eigen::Vector3d::Zero();  ///< ė_r, 1/s, F_P.
  Eigen::Vector3d F1_dot = Eigen::Vector3d::Zero();   ///< F̂̇_1, m/s², F_I.
  Eigen::Vector3d F2_dot = Eigen::Vector3d::Zero();   ///< F̂̇_2, 1/s², F_P.
};

/// The virtual control force of Eq. (14)–(15) (docs/equations.md §7), evaluated from the
/// measured state, the path reference, the filter states F̂_1, F̂_2 and the
/// estimates Δ̂_T, Δ̂_R, Δ̂_⊥j. Gains K_0, k_v (F_I) and k_r (F_P) are diagonal.
///   e_r = ½ vee(R_dᵀR − RᵀR_d), ė_r = ½(tr(RᵀR_d) 1 − RᵀR_d) ω_p (R_d held),
///   s_p = e_v + k_v e_p, s_r = ω_p + k_r e_r, μ̂_j = k_L (r_j − r̂_j,d),
///   R̂_1 = Σ a_j B_j(v_j + μ̂_j), R̂_2 = Σ a_j E_jᵀ R_PI B_j(v_j + μ̂_j),
///   F̂̇_1 = −λ_1 F̂_1 + k_r1 R̂_1, F̂̇_2 = −λ_2 F̂_2 + k_r2 R̂_2 (the filters of Eq. (22),
///     with k_r1 where the paper prints k, erratum 12),
///   ζ̂ = k_v e_p + F̂_1 − v_d, ζ̂̇ = k_v ė_p + F̂̇_1 − v̇_d (erratum 15),
///   η̂ = k_r e_r + F̂_2, η̂̇ = k_r ė_r + F̂̇_2,
///   f̂_0,j = −m_j[ζ̂̇ + k_L B_j v_j + Ḃ_j μ̂_j − R_IP(ω_p^× t_j^× η̂ + t_j^× η̂̇)],
///   f_a,j = −K_0 (v_qj + ζ̂ − R_IP t_j^× η̂ + B_j μ̂_j), v_qj = v_p − R_IP t_j^× ω_p + B_j v_j,
///   f_b,j = −a_j m_p (ζ̂̇ + k_p s_p), f_c,j = −a_j R_IP E_j (J_p η̂̇ + k_Ω s_r),
///   f_v,j = f̂_0,j + f_a,j + f_b,j + f_c,j + f̂_t,j.
/// r̂_j,d is treated as constant (not differentiated), as the paper does.
class VirtualControlLaw {
 public:
  /// `model` supplies m_p, J_p, m_j, l_j, g (the controller's model of the
  /// plant); its anchors must be those of `configuration`. Throws
  /// std::invalid_argument for invalid gains or mismatched sizes.
  VirtualControlLaw(plant::SlungLoadDescription model, ControlConfiguration configuration,
                    PathFollowingGains gains);

  const plant::SlungLoadDescription& model() const { return model_; }
  const ControlConfiguration& configuration() const { return configuration_; }
  const PathFollowingGains& gains() const { return gains_; }

  VirtualControlResult Calc(const math::SlungLoadMeasurement& measurement,
                            const PathReference& reference, const Eigen::Matrix3d& R_IP_d,
                            const Eigen::Vector3d& F1, const Eigen::Vector3d& F2,
                            const Eigen::Vector3d& delta_T_I_N,
                            const Eigen::Vector3d& delta_R_P_Nm,
                            const std::vector<Eigen::Vector3d>& delta_perp_I_N) const;

  /// e_r = ½ vee(R_dᵀR − RᵀR_d), Eq. (10).
  static Eigen::Vector3d AttitudeError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);
  /// ė_r for constant R_d (docs/equations.md §4).
  static Eigen::Vector3d AttitudeErrorRate(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d,
                                           const Eigen::Vector3d& w_P_radps);

 private:
  plant::SlungLoadDescription model_;
  ControlConfiguration configuration_;
  PathFollowingGains gains_;
};

}  // namespace slung::control
