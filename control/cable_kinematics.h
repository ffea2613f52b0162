#pragma once

#include <Eigen/Core>

namespace slung::control {

/// Kinematics of one taut cable of the reduced model (docs/equations.md §2, errata #1, #5):
///   L = [r; −s], s = sqrt(l² − rᵀr) (cable points up in NED, F_I),
///   B = [1₂; rᵀ/s] (3×2), L̇ = B v,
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

}  // namespace slung::control
