#pragma once

#include <limits>

#include <Eigen/Core>

#include "name_value.h"

namespace slung::control::stability {

/// The analysis-only constants of Theorem 1 that the paper's tables do not
/// give (docs/equations.md §10), and their `[stability]` keys:
///
/// | key | default | check | meaning |
/// |---|---|---|---|
/// | k_F1, k_F2 | 2, 2 | > 0 | V_2,j weights (Eq. 25); λ/k_r minimises Eq. (26) for Table 2 |
/// | c_T, c_R, c_j | 1000 | > 0 | V_4 weights (Eq. 28), one c_j for all j |
/// | delta_r | 1.2 | > 1 | cable-tip range, ‖r_j‖/l ≤ sqrt(1 − 1/δ_r²) (Remark 1) |
/// | delta_v_per_s | 1 | > 0 | ‖v_j‖/l ≤ δ_v, 1/s |
/// | delta_omega_radps | 0.5 | > 0 | ‖ω_p‖ ≤ δ_ω, rad/s |
/// | theta_d_deg | 5 | 0 < θ_d < 90 | equilibrium cable angle bound, deg |
/// | epsilon | 0.5 | 0 < ε < 1 | ‖b̂_j‖ ≤ ε m_p g (Eq. 58) |
/// | epsilon_phi | 0.01 | > 0 | ‖ρ_j(0)‖ ≤ ε_φ ‖Φ_j(0)‖ (Sec. IV.C) |
/// | delta_T_N, delta_R_Nm | [0,0,0] | finite | the centre Δ_T,0 (F_I, N), Δ_R,0 (F_P, N·m) of the disturbance set |
/// | delta_T_bound_N, delta_R_bound_Nm | 0 | ≥ 0 | radii of the balls about the centre |
struct AnalysisConstants {
  double k_F1 = 2.0, k_F2 = 2.0;
  double c_T = 1e3, c_R = 1e3, c_j = 1e3;
  double delta_r = 1.2;            ///< δ_r > 1, 1.
  double delta_v_per_s = 1.0;      ///< δ_v: ‖v_j‖/l ≤ δ_v, 1/s.
  double delta_omega_radps = 0.5;  ///< δ_ω: ‖ω_p‖ ≤ δ_ω, rad/s.
  double theta_d_deg = 5.0;        ///< θ_d: equilibrium cable angle bound, deg.
  double epsilon = 0.5;            ///< ε: ‖b̂_j‖ ≤ ε m_p g, 1.
  double epsilon_phi = 0.01;       ///< ε_φ: ‖ρ_j(0)‖ ≤ ε_φ ‖Φ_j(0)‖, 1.
  Eigen::Vector3d delta_T_N = Eigen::Vector3d::Zero();   ///< Δ_T,0, F_I, N.
  Eigen::Vector3d delta_R_Nm = Eigen::Vector3d::Zero();  ///< Δ_R,0, F_P, N·m.
  double delta_T_bound_N = 0.0;    ///< ρ_T ≥ 0, N.
  double delta_R_bound_Nm = 0.0;   ///< ρ_R ≥ 0, N·m.

  /// θ_d, rad.
  double theta_d_rad() const { return theta_d_deg * M_PI / 180.0; }

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::Positive;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    a->Visit(Field("k_F1", &k_F1, "(dimensionless)", Positive()));
    a->Visit(Field("k_F2", &k_F2, "(dimensionless)", Positive()));
    a->Visit(Field("c_T", &c_T, "(dimensionless)", Positive()));
    a->Visit(Field("c_R", &c_R, "(dimensionless)", Positive()));
    a->Visit(Field("c_j", &c_j, "(dimensionless)", Positive()));
    a->Visit(Field("delta_r", &delta_r, "",
                   schema::Between(1.0, kInf, "it must be > 1 (Remark 1: theta_max = arccos(1/delta_r)); e.g. 1.2")));
    a->Visit(Field("delta_v_per_s", &delta_v_per_s, "1/s", Positive()));
    a->Visit(Field("delta_omega_radps", &delta_omega_radps, "rad/s", Positive()));
    a->Visit(Field("theta_d_deg", &theta_d_deg, "deg",
                   schema::Between(0.0, 90.0, "the equilibrium cable angle bound must be in (0, 90) deg")));
    a->Visit(Field("epsilon", &epsilon, "",
                   schema::Between(0.0, 1.0, "it must be in (0, 1) (Eq. 58: |b_hat_j| <= epsilon m_p g, "
                                             "below the payload weight)")));
    a->Visit(Field("epsilon_phi", &epsilon_phi, "(dimensionless)", Positive()));
    a->Visit(Field("delta_T_N", &delta_T_N, "N"));
    a->Visit(Field("delta_R_Nm", &delta_R_Nm, "N*m"));
    a->Visit(Field("delta_T_bound_N", &delta_T_bound_N, "N", schema::NonNegative()));
    a->Visit(Field("delta_R_bound_Nm", &delta_R_bound_Nm, "N*m", schema::NonNegative()));
  }
};

}  // namespace slung::control::stability
