#pragma once

#include <Eigen/Core>

/// Kinematics of one taut cable of the reduced model (docs/equations.md §2,
/// Eq. (1), errata 1 and 5). A cable of length l from its payload anchor
/// to its quadrotor is described by its tip r = (L_x, L_y) (m, F_I) and the
/// tip rate v = ṙ (m/s, F_I); it points up in NED:
///   L = [r; −s], s = sqrt(l² − rᵀr) > 0, L̇ = B v, B = [1₂; rᵀ/s].
/// Defined only while the cable is above the horizontal (‖r‖ < l).
namespace slung::math {

/// The cable vector of a tip r: s² = l² − rᵀr, s and L = [r; −s].
struct TautCable {
  double s_squared_m2 = 0.0;                      ///< s², m².
  double s_m = 0.0;                               ///< s = −L_z, m.
  Eigen::Vector3d L_I_m = Eigen::Vector3d::Zero();  ///< L, anchor to quad, m, F_I.
};

/// L and s of the cable with tip r_I_m and length length_m. Throws
/// std::domain_error when ‖r‖ ≥ l, naming the cable ("cable 2: ...") when
/// cable_number > 0.
TautCable CalcTautCable(const Eigen::Vector2d& r_I_m, double length_m, int cable_number = 0);

/// L̇ = [v; rᵀv/s] (m/s, F_I), the cable vector rate of tip rate v_I_mps, for
/// s from CalcTautCable.
Eigen::Vector3d CableVectorRate(const Eigen::Vector2d& r_I_m, const Eigen::Vector2d& v_I_mps,
                                double s_m);

/// Every cable term the controller and the estimator use:
///   L, s (CalcTautCable), B = [1₂; rᵀ/s] (3×2), L̇ = B v (the matrix product),
///   Ḃ μ = e3 (vᵀμ/s + (rᵀv)(rᵀμ)/s³) for any μ ∈ R²,
///   P⊥ = 1 − L Lᵀ/l² (= B(BᵀB)⁻¹Bᵀ), Ṗ⊥ = −(L̇Lᵀ + L L̇ᵀ)/l².
/// Throws std::domain_error when ‖r‖ ≥ l (cable at or below the horizontal).
class CableKinematics {
 public:
  CableKinematics(const Eigen::Vector2d& r_I_m, const Eigen::Vector2d& v_I_mps, double length_m);

  const Eigen::Vector3d& L() const { return L_; }
  const Eigen::Vector3d& Ldot() const { return Ldot_; }
  double s() const { return s_; }
  const Eigen::Matrix<double, 3, 2>& B() const { return B_; }
  const Eigen::Matrix3d& P_perp() const { return P_perp_; }
  const Eigen::Matrix3d& P_perp_dot() const { return P_perp_dot_; }
  /// Ḃ μ (3, F_I).
  Eigen::Vector3d BdotTimes(const Eigen::Vector2d& mu) const;

 private:
  Eigen::Vector2d r_, v_;
  double s_;
  Eigen::Vector3d L_, Ldot_;
  Eigen::Matrix<double, 3, 2> B_;
  Eigen::Matrix3d P_perp_, P_perp_dot_;
};

}  // namespace slung::math
