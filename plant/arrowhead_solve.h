#pragma once

#include <vector>

#include <Eigen/Core>

namespace slung::plant {

/// The symmetric positive definite "arrowhead" matrix of the reduced model's
/// generalized speeds u = [v_p; ω_p; v_1; …; v_N]:
///
///   M = [ A     C_1  …  C_N ]     A   (6×6)  payload block (with every quad's share),
///       [ C_1ᵀ  D_1         ]     C_j (6×2)  payload–cable-tip coupling of quad j,
///       [ ⋮          ⋱      ]     D_j (2×2)  cable-tip block of quad j (SPD).
///       [ C_Nᵀ          D_N ]
///
/// The cable-tip blocks couple only through the payload, so M x = b is solved
/// in O(N) by the Schur complement on the payload block:
///   S = A − Σ_j C_j D_j⁻¹ C_jᵀ (SPD, the payload's articulated inertia),
///   S x_0 = b_0 − Σ_j C_j D_j⁻¹ b_j,   x_j = D_j⁻¹ (b_j − C_jᵀ x_0).
/// Units are those of M and b (here kg, kg·m, kg·m² and N, N·m).
struct ArrowheadMatrix {
  using Matrix62d = Eigen::Matrix<double, 6, 2>;
  explicit ArrowheadMatrix(int num_quads) : C(num_quads), D(num_quads) {}
  int num_quads() const { return static_cast<int>(D.size()); }
  /// The dense (6 + 2N)² matrix, for checks.
  Eigen::MatrixXd ToDense() const;

  Eigen::Matrix<double, 6, 6> A;
  std::vector<Matrix62d> C;
  std::vector<Eigen::Matrix2d> D;
};

/// Overwrites x (size 6 + 2N, holding b on entry) with M⁻¹ b. No allocation.
void SolveArrowhead(const ArrowheadMatrix& M, Eigen::Ref<Eigen::VectorXd> x);

}  // namespace slung::plant
