#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "toml_config.h"

namespace slung::experiments {

/// The `[stability]` table: the analysis-only constants of Theorem 1 that the
/// paper's tables do not give (docs/equations.md §10). Only `slung check-gains` reads
/// them; the simulation ignores this table (it is validated with the rest).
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
/// | disturbance | "scenario" | "scenario" or "given" | centre of the disturbance set |
/// | delta_T_N, delta_R_Nm | [0,0,0] | finite | the centre Δ_T,0 (F_I, N), Δ_R,0 (F_P, N·m) when "given" |
/// | delta_T_bound_N, delta_R_bound_Nm | 0 | ≥ 0 | radii of the balls about the centre |
///
/// "scenario": the centre is the constant part of `[disturbance]`, as the
/// effective disturbances of Eq. (7) with vertical cables and a level payload:
/// Δ_T,0 = Δ_t + Σ (e3ᵀΔ_j) e3 and Δ_R,0 = Δ_r + Σ t_j × (e3ᵀΔ_j) e3. The
/// sinusoids, the gust and the noise are not in the centre: cover them with
/// the radii.
struct StabilityConfig {
  double k_F1 = 2.0, k_F2 = 2.0;
  double c_T = 1e3, c_R = 1e3, c_j = 1e3;
  double delta_r = 1.2;
  double delta_v_per_s = 1.0;
  double delta_omega_radps = 0.5;
  double theta_d_deg = 5.0;
  double epsilon = 0.5;
  double epsilon_phi = 0.01;
  bool disturbance_from_scenario = true;
  Eigen::Vector3d delta_T_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_R_Nm = Eigen::Vector3d::Zero();
  double delta_T_bound_N = 0.0;
  double delta_R_bound_Nm = 0.0;
};

/// The `[stability]` defaults.
toml::table DefaultStabilityTable();

/// Parses `table`'s `[stability]`, appending every problem (key, value, fix).
StabilityConfig ParseStability(const toml::table& table, std::vector<std::string>* problems);

}  // namespace slung::experiments
