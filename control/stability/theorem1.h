#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "stability/analysis_constants.h"
#include "path_following_gains.h"
#include "ude_estimator_law.h"

namespace slung::control::stability {

/// Theorem 1 of the paper (Sec. IV) as numbers: the sufficient conditions for
/// asymptotic stability of the path-following controller, evaluated for given
/// plant parameters, controller gains and analysis-only constants.
///
/// In words:
///  - Eq. (11): at least three cables, positive weights a_j summing to one,
///    weighted anchor centroid at the payload CM, and D = Σ a_j t_j^× t_j^×
///    of full rank (anchors not collinear through the CM).
///  - Remark 1 / Eq. (21): δ_r > 1 bounds the cable tip, ‖r_j‖/l ≤ sin θ_max
///    with θ_max = arccos(1/δ_r); θ_d bounds the equilibrium cable angle;
///    C_r = tan((θ_max + θ_d)/2), γ_j = sqrt(1 + C_r²), σ_j = ‖E_j J_p^½‖,
///    Ξ_1 = λ_1 + k_r1 k_F1, Ξ_2 = λ_2 + k_r2 k_F2,
///    G_r,j = ‖f_d,j‖ (cos θ_d − C_r sin θ_d)/(l a_j), and
///    δ_R = sup_j ‖a_j E_j Δ_R‖/‖f_d,j‖ (erratum 11).
///  - Eq. (22)–(25), (27)–(28) are the proof's auxiliary filters F_1, F_2, the desired
///    lifts f_d,j (with Δ_T for the printed D_T, erratum 13) and the Lyapunov functions
///    V_1 … V_4; the tool evaluates the conditions they lead to, not the functions.
///  - Eq. (26): V_2,j is positive definite when
///    ‖f_d,j‖/(2 a_j l) > max{Ξ_1² m_p/k_F1, Ξ_2² σ_j²/k_F2}. Each right-hand
///    term is minimised by k_F1 = λ_1/k_r1 and k_F2 = λ_2/k_r2, where it is
///    4 λ_1 k_r1 m_p and 4 λ_2 k_r2 σ_j².
///  - Eq. (51)-(56): the 10×10 matrix H_K,j on u = [‖e_v‖ ‖e_p‖ ‖R_1‖ ‖F_1‖
///    ‖ω_p‖ ‖e_r‖ ‖R_2‖ ‖F_2‖ ‖r̃_j‖ ‖Φ_j‖] must be positive definite
///    (Theorem 1, item 3; the paper's "Eq. (57)" means H_K,j, erratum 9).
///  - Eq. (57): the 13×13 block [H_K,j H_K,Δ; H_K,Δᵀ H_Δ,j], which adds the
///    estimation errors ‖Δ̃_T‖, ‖Δ̃_R‖, ‖Δ̃_⊥j‖ weighted by c_T, c_R, c_j,
///    must be positive definite for V̇ < 0. h_δ,j of Eq. (A18) enters it.
///  - Eq. (58): the set D: ‖ω_p‖ ≤ δ_ω, ‖r_j‖/l ≤ sqrt(1 − 1/δ_r²),
///    ‖v_j‖/l ≤ δ_v, e3ᵀ f_v,j < 0, ‖b̂_j‖ ≤ ε m_p g; and
///    0 < ε_φ < (K_0 − min K_0)/2, where min K_0 is the smallest K_0 for which
///    H_K,j is positive definite.
///
/// Interpretations (docs/check-gains.md):
///  - The disturbances are a set: Δ_T in a ball of radius `delta_T_bound_N`
///    about `delta_T_N`, Δ_R in a ball of radius `delta_R_bound_Nm` about
///    `delta_R_Nm`, at the level, zero-yaw payload attitude (R_IP = 1). So
///    b_j = Δ_T + E_j Δ_R lies in a ball of radius ρ_j = ρ_T + ‖E_j‖ ρ_R about
///    b_j,0, and every quantity is its worst case over that ball:
///    min ‖f_d,j‖ = a_j (‖w_j‖ − ρ_j) with w_j = m_p g e3 + b_j,0, the largest
///    equilibrium cable angle is ∠(w_j, e3) + asin(ρ_j/‖w_j‖), and
///    δ_R ≤ max_j (‖E_j Δ_R,0‖ + ‖E_j‖ ρ_R)/(‖w_j‖ − ρ_j).
///  - β_j of Eq. (A15), which needs the estimate b̂_j, is bounded over the set
///    D: ‖m_p g_I + b̂_j‖ ≥ (1 − ε) m_p g, so
///    β_j ≤ (1 + sin θ_eq,j)/((1 − ε) m_p g).
///  - One cable length l_j and one quad mass m_j per j; one c_j for all j.
///  - H_P(2,2) = m_p k_p k_v² and H_A(2,2) = k_r k_Ω² are taken as printed.
///  - Gains are scalars, as in the theorem (the caller handles per-axis gains).
/// Norms of matrices are spectral norms.

/// Plant parameters, gains and analysis constants, SI units, frames as in the
/// paper (t_j in F_P, Δ_T in F_I, Δ_R in F_P). The gains default to Table 2
/// (PathFollowingGains, one axis of its per-axis gains).
struct Theorem1Inputs : AnalysisConstants {
  // Plant (the controller's model of it).
  double payload_mass_kg = 1.30;                                  ///< m_p.
  Eigen::Matrix3d payload_inertia_kgm2 = 0.5 * Eigen::Matrix3d::Identity();  ///< J_p, F_P.
  double gravity_mps2 = 9.81;                                     ///< g.
  std::vector<Eigen::Vector3d> anchors_P_m;                       ///< t_j, F_P.
  std::vector<double> weights;                                    ///< a_j (explicit, one per j).
  std::vector<double> quad_mass_kg;                               ///< m_j.
  std::vector<double> cable_length_m;                             ///< l_j.
  // Gains, Table 2 names.
  double K0 = 0, k_L = 0, k_v = 0, k_p = 0, k_r1 = 0, k_Omega = 0, k_r = 0, k_r2 = 0, lambda_1 = 0, lambda_2 = 0;
  // The UDE gains, estimation::UdeGains' defaults (Table 2).
  double lambda_T = estimation::UdeGains{}.lambda_T_per_s;  ///< λ_T, 1/s.
  double lambda_R = estimation::UdeGains{}.lambda_R_per_s;  ///< λ_R, 1/s.
  double kappa = estimation::UdeGains{}.kappa_per_s;        ///< κ, 1/s.

  Theorem1Inputs() { SetGains(PathFollowingGains::Table2(), 0); }
  /// The outer-loop gains, axis `axis` (0, 1, 2) of the per-axis ones.
  void SetGains(const PathFollowingGains& g, int axis);
};

/// One row of the checker's output: `value` compared with `required`.
struct Condition {
  enum class Relation { kGreater, kGreaterEqual, kLessEqual, kLess, kEqual };
  std::string name;
  double value = 0.0;      ///< NaN when it cannot be evaluated (e.g. D singular).
  Relation relation = Relation::kGreater;
  double required = 0.0;
  bool holds = false;
  double tolerance = 0.0;  ///< kEqual only: |value − required| ≤ tolerance holds.
  /// value − required, signed so that > 0 is better (for ">", "≥", "=" on
  /// a tolerance) and −∞ when not evaluated.
  double Margin() const;
};

/// A derived quantity, shown for information.
struct Quantity {
  std::string name;
  double value = 0.0;
  std::string unit;
};

struct Theorem1Report {
  std::vector<Condition> conditions;
  std::vector<Quantity> quantities;
  bool AllHold() const;
};

/// Builds a condition and sets `holds` from the relation (kEqual: |value −
/// required| ≤ tolerance). NaN never holds.
Condition MakeCondition(std::string name, double value, Condition::Relation relation,
                        double required, double tolerance = 0.0);

/// ">", ">=", "<=", "<", "=".
std::string RelationText(Condition::Relation relation);

// ---- Eq. (11) and (13) ----------------------------------------------------

/// Eq. (11): N ≥ 3, Σ a_j = 1, a_j > 0, Σ a_j t_j = 0, rank(D) = 3 (tolerance
/// 1e-9, as ControlConfiguration). Never throws.
std::vector<Condition> Eq11Conditions(const std::vector<Eigen::Vector3d>& t_P_m,
                                      const std::vector<double>& a);
/// Eq. (11): D = Σ a_j t_j^× t_j^×, m², F_P.
Eigen::Matrix3d CalcD(const std::vector<Eigen::Vector3d>& t_P_m, const std::vector<double>& a);
/// Eq. (13): E_j = t_j^× D⁻¹, 1/m.
Eigen::Matrix3d CalcE(const Eigen::Vector3d& t_P_m, const Eigen::Matrix3d& D);

// ---- Eq. (21) and Remark 1 ------------------------------------------------

/// Remark 1: θ_max = arccos(1/δ_r), rad (δ_r > 1).
double ThetaMax(double delta_r);
/// Eq. (21): C_r = tan((θ_max + θ_d)/2).
double CalcCr(double theta_max_rad, double theta_d_rad);
/// Eq. (21): γ_j = sqrt(1 + C_r²).
double CalcGamma(double C_r);
/// Eq. (21): σ_j = ‖E_j J_p^½‖.
double CalcSigma(const Eigen::Matrix3d& E_j, const Eigen::Matrix3d& J_p);
/// Eq. (21): G_r,j = ‖f_d,j‖ (cos θ_d − C_r sin θ_d)/(l a_j), N/m.
double CalcGr(double f_d_norm_N, double theta_d_rad, double C_r, double l_m, double a_j);
/// Spectral norm ‖M‖ of a square matrix.
double SpectralNorm(const Eigen::MatrixXd& M);
/// Smallest eigenvalue of a symmetric matrix.
double MinEigenvalue(const Eigen::MatrixXd& S);

// ---- Eq. (26) --------------------------------------------------------------

struct Eq26Sides {
  double lhs = 0.0;          ///< ‖f_d,j‖/(2 a_j l), N/m.
  double rhs = 0.0;          ///< max{Ξ_1² m_p/k_F1, Ξ_2² σ_j²/k_F2} for the given k_F.
  double rhs_min = 0.0;      ///< its minimum over k_F1, k_F2: max{rhs_min_1, rhs_min_2}.
  double rhs_min_1 = 0.0;    ///< min over k_F1 of Ξ_1² m_p/k_F1 = 4 λ_1 k_r1 m_p.
  double rhs_min_2 = 0.0;    ///< min over k_F2 of Ξ_2² σ_j²/k_F2 = 4 λ_2 k_r2 σ_j².
  double k_F1_star = 0.0;    ///< argmin over k_F1: λ_1/k_r1.
  double k_F2_star = 0.0;    ///< argmin over k_F2: λ_2/k_r2.
};
Eq26Sides CalcEq26(double f_d_norm_N, double a_j, double l_m, double m_p_kg, double sigma_j,
                   double lambda_1, double k_r1, double k_F1, double lambda_2, double k_r2,
                   double k_F2);

// ---- Eq. (51)-(57), (A15)-(A18) ---------------------------------------------

/// The per-j numbers that H_K,j needs besides the gains.
struct PerQuad {
  double a = 0.0;              ///< a_j.
  double m_kg = 0.0;           ///< m_j.
  double l_m = 0.0;            ///< l_j.
  double sigma = 0.0;          ///< σ_j.
  double gamma = 0.0;          ///< γ_j.
  double G_r = 0.0;            ///< G_r,j, N/m.
  double E_delta_R_max = 0.0;  ///< max ‖E_j Δ_R‖, N·m/m.
  double delta_R = 0.0;        ///< δ_R (common to all j), 1.
  double h_delta = 0.0;        ///< h_δ,j of Eq. (A18) (only in the Eq. (57) block).
};
/// Constants of J_p used by H_A: ‖J_p‖, ‖J_p^½‖, ‖J_p^−½‖.
struct InertiaNorms {
  double J = 0.0, J_half = 0.0, J_minus_half = 0.0;
};
InertiaNorms CalcInertiaNorms(const Eigen::Matrix3d& J_p);

/// Eq. (52) H_P (4×4).
Eigen::Matrix4d CalcHP(const Theorem1Inputs& in);
/// Eq. (53) H_A (4×4).
Eigen::Matrix4d CalcHA(const Theorem1Inputs& in, const InertiaNorms& J, const PerQuad& q);
/// Eq. (54) H_rP, H_rA (4×1) and H_PA (4×4), H_ΦA (4×1).
Eigen::Vector4d CalcHrP(const Theorem1Inputs& in, const PerQuad& q);
Eigen::Vector4d CalcHrA(const Theorem1Inputs& in, const PerQuad& q);
Eigen::Matrix4d CalcHPA(const Theorem1Inputs& in, const PerQuad& q);
Eigen::Vector4d CalcHPhiA(const Theorem1Inputs& in, const PerQuad& q);
/// Eq. (51) H_K,j (10×10, symmetric).
Eigen::MatrixXd CalcHK(const Theorem1Inputs& in, const InertiaNorms& J, const PerQuad& q);
/// The smallest K_0 for which H_K,j ≻ 0 with everything else fixed (K_0 is
/// only in the (10,10) entry K_0/a_j): a_j bᵀA⁻¹b with A the leading 9×9
/// block and b the first 9 entries of column 10; +∞ when A is not ≻ 0.
double CalcK0Min(const Eigen::MatrixXd& H_K, double a_j);
/// Eq. (A15) bound over D: β_j ≤ (1 + sin θ_eq,j)/((1 − ε) m_p g), 1/N.
double CalcBetaBound(double sin_theta_eq, double epsilon, double m_p_kg, double g_mps2);
/// Eq. (A18) h_δ,j, given β_j, α_1 = Σ a_iβ_i, α_2 = Σ a_iβ_i‖E_iᵀ‖ and E_j, t_j.
double CalcHDelta(const Theorem1Inputs& in, const PerQuad& q, double beta_j, double alpha_1,
                  double alpha_2, const Eigen::Matrix3d& E_j, const Eigen::Vector3d& t_j);
/// Eq. (55) H_δ,j (1×3), Eq. (56) H_Δ,j (3×3) and the Eq. (57) block (13×13).
Eigen::RowVector3d CalcHdelta(double h_delta, double a_j, double E_0);
Eigen::Matrix3d CalcHDeltaBlock(const Theorem1Inputs& in);
Eigen::MatrixXd CalcEq57Block(const Eigen::MatrixXd& H_K, const Eigen::RowVector3d& H_delta,
                              const Eigen::Matrix3d& H_Delta);

// ---- Disturbance set -------------------------------------------------------

/// Worst cases over the disturbance set (see the class comment), per j.
struct DisturbanceBounds {
  double f_d_min_N = 0.0;        ///< min ‖f_d,j‖ (0 when the set reaches m_p g).
  double f_d_nominal_N = 0.0;    ///< ‖f_d,j‖ at the set's centre.
  double E_delta_R_max = 0.0;    ///< max ‖E_j Δ_R‖.
  double theta_eq_max_rad = 0.0; ///< largest equilibrium cable angle from vertical.
  double b_max_N = 0.0;          ///< max ‖b_j‖ = max ‖Δ_T + E_j Δ_R‖.
  double delta_R_j = 0.0;        ///< max ‖E_j Δ_R‖/‖m_p g e3 + b_j‖ (∞ when it can vanish).
};
DisturbanceBounds CalcDisturbanceBounds(const Theorem1Inputs& in, const Eigen::Matrix3d& E_j,
                                        double a_j);

/// Every condition of Theorem 1 (items 1, 3, 4 and the bounds of item 2) and
/// the derived quantities. Never throws: when Eq. (11) fails so that D is
/// singular, the conditions that need D⁻¹ are reported with value NaN (not
/// held). Names follow the equations: "Eq. (11) rank(D) = 3",
/// "Eq. (26) j = 1", "H_K,j > 0 (Eq. 57) j = 2", ….
Theorem1Report EvaluateTheorem1(const Theorem1Inputs& in);

}  // namespace slung::control::stability
