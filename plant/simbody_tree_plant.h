#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "simbody_plant_base.h"

namespace slung::plant {

/// The full multibody plant on Simbody in tree (joint-space) form: the same
/// physics as SimbodySlungLoadPlant with inextensible cables, but every cable
/// is a chain of mobilizers instead of a constraint, so there is no constraint
/// force, no constraint projection (only quaternion normalization) and the cost
/// of a realize is O(N). Gravity, thrust, torques, disturbances, the cable
/// modes and their witnesses are those of SimbodyPlantBase.
///
/// Tree, per quadrotor j (payload on a Free mobilizer from Ground):
///   payload --Universal at t_j--> link_j (massless) --Slider--> tip_j (mass m_j,
///           a point at the quad CM), and Ground --Ball at the origin--> rotor_j
///           (mass 0, inertia J_j): quad j's attitude R_Ij and ω_j.
/// - Universal: F = F_P axes at the anchor t_j; q = (a_j, b_j), u = q̇; the cable
///   direction in F_P is c_j = Rx(a_j) Ry(b_j) (0, 0, −1) (up when level).
///   Singular when c_j ∥ x_P (b_j = ±90°): SetState refuses cables within 1° of it.
/// - Slider: along c_j; q = ρ_j = ‖L_j‖ (m), u = ρ̇_j (m/s). While cable j is taut
///   the slider is locked (MobilizedBody::lockAt, velocity level, u = 0), so
///   ρ_j = l_j exactly; while slack it is free. A mode change locks or unlocks
///   a slider, an Instance-stage change, so the next realize is a full one.
/// - Rotor: the quad's rotation split from its translation. The cable ends at
///   the CM, so the cable force has no moment about it and the rigid quad's
///   Newton and Euler equations couple only through the thrust direction: the
///   thrust (along −R_Ij e3) and Δ_j act on the tip, τ_j on the rotor. Its
///   quaternion is R_Ij itself, integrated in ground coordinates as the
///   constraint plant's Free quads are (docs/plants.md, tree formulation).
/// The cable ends at the quad CM: a description with attachment_B_m ≠ 0 or
/// with elastic cables is refused (std::invalid_argument naming the key).
///
/// Tension: T_j = the slider lock's multiplier on ρ_j (SimbodyMatterSubsystem::
/// findMotionForces; with Simbody's sign convention it is +T_j when the cable
/// pulls quad and anchor together), i.e. the constraint plant's rod tension.
///
/// Re-tension, in joint space: ρ_j ← l_j (the root finder stops within its
/// tolerance of l_j), then the impulse Δu = M⁻¹Sᵀ(SM⁻¹Sᵀ)⁻¹(−Su), S selecting
/// the sliders of every taut cable, then lock. It is the constraint plant's
/// M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹(−Gu) in joint coordinates, where the constraint rows are
/// coordinate rows.
///
/// State:
/// - continuous x = [q; u] in Simbody's order: payload q = [quaternion w x y z
///   of R_IP, p_IP_I], per quad [a_j, b_j, ρ_j], then per quad the quaternion
///   of R_Ij; u = [ω_IP_I, v_IP_I], per quad [ȧ_j, ḃ_j, ρ̇_j], then per quad
///   ω_j (F_I). Size 13(N+1).
/// - discrete group kCableModeGroup, size N: the cable modes.
class SimbodyTreePlant final : public SimbodyPlantBase {
 public:
  SimbodyTreePlant(std::string name, SlungLoadDescription description);
  ~SimbodyTreePlant() override;

  /// Only the quaternions (payload, rotors) are normalized, and the
  /// radial part of their error estimate removed: Simbody forms q̇ from the
  /// normalized quaternion, so a norm drift |q| ≠ 1 would scale the rotation rate.
  /// There is no constraint to project on (a locked slider holds ρ_j exactly).
  bool ProjectState(Context* context, double tolerance,
                    Eigen::VectorXd* error_estimate) const override;

 private:
  struct Impl;

  void DoSetQuadrotors(const SlungLoadState& state, Scratch* scratch) const override;
  void DoPlaceQuadrotorWithSlackCable(Context* context, int j, const Eigen::Vector3d& p_IJ_I_m,
                                      const Eigen::Vector3d& v_IJ_I_mps) const override;
  /// The two above's part: puts cable j on L_I (anchor to quad CM, F_I) with
  /// rate Ldot_I and quad j in attitude R_Ij with angular velocity w_I; the
  /// payload must be set.
  void SetCable(Scratch* scratch, int j, const Eigen::Vector3d& L_I, const Eigen::Vector3d& Ldot_I,
                const Eigen::Matrix3d& R_Ij, const Eigen::Vector3d& w_Ij_I, bool taut) const;
  void DoHandleTaut(Context* context, int j) const override;

  std::unique_ptr<Impl> impl_;
};

}  // namespace slung::plant
