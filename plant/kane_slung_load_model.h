#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slung_load_plant_base.h"

namespace slung::plant {

/// The paper's reduced model (docs/equations.md §2, Eq. (1)–(6) with errata 1–4):
/// a rigid payload and N point-mass quadrotors on inextensible, always-taut
/// massless cables attached at the quad CM, written in Kane's minimal
/// coordinates. Every cable is L_j = [r_j; −s_j], s_j = sqrt(l_j² − |r_j|²),
/// pointing up (NED) from the payload anchor t_j to the quad CM.
///
/// Equations. Generalized speeds u = [v_p (3, F_I); ω_p (3, F_P); v_1; …; v_N
/// (2 each, F_I x,y)], size 6 + 2N. With B_j = [1₂; r_jᵀ/s_j] (L̇_j = B_j v_j)
/// and W_j = [1₃, −R_IP t_j^×, 0…B_j (slot j)…0] (v_qj = W_j u):
///   M u̇ + h(u) = Q,
///   M = m_p W_pᵀW_p + blkdiag(0, J_p, 0) + Σ_j m_j W_jᵀW_j (symmetric positive definite),
///   a_c,j = R_IP ω_p×(ω_p×t_j) + Ḃ_j v_j, h = Σ_j m_j W_jᵀ a_c,j + [0; ω_p×J_pω_p; 0],
///   Q = [m_p g_I + Δ_t; Δ_r; 0] + Σ_j W_jᵀ F_j, F_j = m_j g_I + f_L,j + Δ_j, f_L,j = −f_j R_Ij e3.
/// M is an arrowhead matrix (payload block plus one 2×2 block per cable tip,
/// coupled only through the payload) and is solved in O(N) by its Schur
/// complement (SolveArrowhead). Quad CM accelerations: v̇_qj = W_j u̇ + a_c,j.
/// Cable force from the quad's Newton equation m_j v̇_qj = F_j − λ_j L_j:
///   λ_j = L_jᵀ(F_j − m_j v̇_qj)/l_j², tension_j = λ_j l_j.
/// Quad attitude (decoupled because the cable acts at the CM):
///   J_j ω̇_j + ω_j×J_jω_j = τ_j, q̇_Ij = ½ q_Ij ⊗ [0, ω_j]; likewise q̇_IP = ½ q_IP ⊗ [0, ω_p].
///
/// Continuous state (size 13 + 11N), quaternions stored (w, x, y, z):
///   [0, 3)              x_p, payload CM position, m, F_I
///   [3, 7)              q_IP (F_P → F_I)
///   [7, 7+2N)           r_j, m, F_I x,y (quad j at [7+2j, 9+2j))
///   [7+2N, 10+2N)       v_p, m/s, F_I
///   [10+2N, 13+2N)      ω_p, rad/s, F_P
///   [13+2N, 13+4N)      v_j = ṙ_j, m/s, F_I x,y
///   [13+4N, 13+8N)      q_Ij (F_j → F_I)
///   [13+8N, 13+11N)     ω_j, rad/s, F_j
/// The generalized speeds u are the contiguous block [7+2N, 13+4N).
/// Rotation matrices are built from the normalized quaternions, so the
/// dynamics are defined for any nonzero quaternion; ProjectState renormalizes
/// them (and removes from the error estimate its component along each
/// quaternion, the radial direction the projection discards).
///
/// Validity limits, by construction of the coordinates:
/// - The cables are inextensible and always taut, whatever the description's
///   cable_model: the model cannot go slack. The `cable_tension` output is the
///   computed tension clamped at 0; the extra feedthrough output
///   `cable_tension_signed` (N, N) is the computed value, negative when the
///   real cable would go slack (the model is then invalid). `cable_taut` is
///   state-only and reports the model's assumption (always 1), because taut vs.
///   slack here depends on the inputs.
/// - |r_j| < l_j (cable above the horizontal): SetState throws
///   std::invalid_argument otherwise, and CalcTimeDerivatives throws
///   std::domain_error.
/// - Cables attach at the quad CM (d_j = 0). A description with a nonzero
///   attachment_B_m is refused unless `ignore_attachment_offsets`, in which
///   case the offsets are set to 0 in this plant's description() (so all base
///   outputs, e.g. quad_position and energy, are those of the modelled system).
///
/// Ports: those of SlungLoadPlantBase, plus the output `cable_tension_signed`.
class KaneSlungLoadModel : public SlungLoadPlantBase {
 public:
  KaneSlungLoadModel(std::string name, SlungLoadDescription description,
                     bool ignore_attachment_offsets = false);
  ~KaneSlungLoadModel() override;

  // Offsets of the state blocks described in the class comment.
  int payload_position_index() const { return 0; }
  int payload_quaternion_index() const { return 3; }
  int cable_tip_index(int j) const { return 7 + 2 * j; }
  int payload_velocity_index() const { return 7 + 2 * num_quads(); }
  int payload_angular_velocity_index() const { return 10 + 2 * num_quads(); }
  int cable_tip_velocity_index(int j) const { return 13 + 2 * num_quads() + 2 * j; }
  int quad_quaternion_index(int j) const { return 13 + 4 * num_quads() + 4 * j; }
  int quad_angular_velocity_index(int j) const { return 13 + 8 * num_quads() + 3 * j; }
  int num_generalized_speeds() const { return 6 + 2 * num_quads(); }

  /// Quaternions are returned normalized.
  SlungLoadState GetState(const Context& context) const override;
  /// Stores normalized quaternions. Throws std::invalid_argument for wrong
  /// vector sizes, non-finite values, a zero quaternion, or |r_j| >= l_j
  /// ("cable 2: |r_j| = 1 m >= l_j = 0.98 m; ...").
  void SetState(Context* context, const SlungLoadState& state) const override;
  SlungLoadAcceleration CalcAcceleration(const Context& context,
                                         const SlungLoadInput& input) const override;
  /// Always true (see the class comment).
  std::vector<bool> CableTaut(const Context& context) const override;

  /// λ_j l_j without clamping; negative when the real cable would be slack.
  std::vector<double> CalcSignedTension(const Context& context, const SlungLoadInput& input) const;

  /// u = [v_p; ω_p; v_1; …; v_N] of a state.
  Eigen::VectorXd CalcGeneralizedSpeeds(const SlungLoadState& state) const;
  /// M(q), (6+2N)×(6+2N), in the order of u.
  Eigen::MatrixXd CalcMassMatrix(const SlungLoadState& state) const;
  /// h(q, u), the velocity-product terms.
  Eigen::VectorXd CalcVelocityProducts(const SlungLoadState& state) const;
  /// Q = G + F + Δ, the generalized active forces.
  Eigen::VectorXd CalcGeneralizedForces(const SlungLoadState& state,
                                        const SlungLoadInput& input) const;

  /// The continuous-state vector of a state; throws std::invalid_argument like SetState.
  Eigen::VectorXd StateToVector(const SlungLoadState& state) const;

  bool has_state_projection() const override { return true; }
  /// Normalizes both kinds of quaternion; fails only on a zero or non-finite one.
  bool ProjectState(Context* context, double tolerance,
                    Eigen::VectorXd* error_estimate) const override;

 protected:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;

 private:
  struct Workspace;
  struct PackedInput;

  // Fills ws's kinematic terms from the state vector x; throws
  // std::domain_error when |r_j| >= l_j.
  void CalcKinematics(const Eigen::VectorXd& x, Workspace* ws) const;
  void AssembleMassMatrix(Workspace* ws) const;
  void AssembleVelocityProducts(Workspace* ws) const;
  void AssembleGeneralizedForces(const Eigen::VectorXd& x, const PackedInput& in,
                                 Workspace* ws) const;
  // Everything: u̇, quad accelerations, λ_j, ω̇_j (into ws).
  void CalcDynamics(const Eigen::VectorXd& x, const PackedInput& in, Workspace* ws) const;
  Workspace& GetWorkspace(const Context& context) const;
  void Pack(const SlungLoadInput& input, PackedInput* packed) const;
  void FillAcceleration(const Workspace& ws, SlungLoadAcceleration* acc) const;

  std::vector<Eigen::Matrix3d> quad_inertia_inverse_;
  CacheEntry<std::shared_ptr<Workspace>> workspace_;
};

}  // namespace slung::plant
