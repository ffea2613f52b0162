#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slung_load_plant_base.h"

namespace slung::plant {

/// The full multibody plant on Simbody in tree (joint-space) form: the same
/// physics as SimbodySlungLoadPlant with inextensible cables, but every cable
/// is a chain of mobilizers instead of a constraint, so there is no constraint
/// force, no constraint projection (only quaternion normalization) and the cost
/// of a realize is O(N). F_I is Ground (NED).
///
/// Tree, per quadrotor j (payload on a Free mobilizer from Ground):
///   payload --Universal at t_j--> link_j (massless) --Slider--> tip_j (massless)
///           --Ball at the tip--> quad j (its CM at the tip).
/// - Universal: F = F_P axes at the anchor t_j; q = (a_j, b_j), u = q̇; the cable
///   direction in F_P is c_j = Rx(a_j) Ry(b_j) (0, 0, −1) (up when level).
///   Singular when c_j ∥ x_P (b_j = ±90°): SetState refuses cables within 1° of it.
/// - Slider: along c_j; q = ρ_j = ‖L_j‖ (m), u = ρ̇_j (m/s). While cable j is taut
///   the slider is locked (MobilizedBody::lockAt, velocity level, u = 0), so
///   ρ_j = l_j exactly; while slack it is free.
/// - Ball: quaternion of R_tip,j (3 u = ω of quad j relative to the tip, F_tip).
/// The cable ends at the quad CM: a description with attachment_B_m ≠ 0 or
/// with elastic cables is refused (std::invalid_argument naming the key).
///
/// Forces: as SimbodySlungLoadPlant (gravity, thrust −f_j R_Ij e3 and torque
/// R_Ij τ_j on quad j, disturbances Δ_t, Δ_r, Δ_j).
///
/// Tension: T_j = the slider lock's multiplier on ρ_j (SimbodyMatterSubsystem::
/// findMotionForces; with Simbody's sign convention it is +T_j when the cable
/// pulls quad and anchor together), i.e. the constraint plant's rod tension:
/// > 0 in traction, negative in compression; the output clamps it at 0.
///
/// Slack and re-tension (the constraint plant's semantics, in joint space):
/// - taut → slack when T_j + 1e-9·(total weight) crosses 0 from above: unlock.
/// - slack → taut when l_j(1 + 1e-9) − ρ_j crosses 0 from above: ρ_j ← l_j, then
///   the perfectly inelastic impulse Δu = M⁻¹Sᵀ(SM⁻¹Sᵀ)⁻¹(−Su), S selecting the
///   sliders of every taut cable (the least-kinetic-energy velocity change that
///   stops every taut cable's length rate, which is the constraint plant's
///   M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹(−Gu) in joint coordinates), then lock. If the cable is
///   in compression right after it stays slack (it only touched).
///
/// State:
/// - continuous x = [q; u] in Simbody's order: payload q = [quaternion w x y z
///   of R_IP, p_IP_I], then per quad [a_j, b_j, ρ_j, quaternion of R_tip,j];
///   u = [ω_IP_I, v_IP_I], then per quad [ȧ_j, ḃ_j, ρ̇_j, ω_FM (3)]. Size 13(N+1).
/// - discrete group 0, size N: 1 while cable j is taut, 0 while slack.
///
/// Evaluation: a SimTK::State per Context in a scratch entry; only values
/// that changed are rewritten (Simbody's stage cache is reused); a mode change
/// locks/unlocks a slider (an Instance-stage change, so a full re-realize).
class SimbodyTreePlant final : public SlungLoadPlantBase {
 public:
  SimbodyTreePlant(std::string name, SlungLoadDescription description);
  ~SimbodyTreePlant() override;

  SlungLoadState GetState(const Context& context) const override;
  /// Every cable taut. Throws std::invalid_argument when ‖r_j‖ ≥ l_j or when
  /// cable j is within 1° of the payload x axis (the Universal's singularity).
  void SetState(Context* context, const SlungLoadState& state) const override;
  SlungLoadAcceleration CalcAcceleration(const Context& context,
                                         const SlungLoadInput& input) const override;
  std::vector<bool> CableTaut(const Context& context) const override;
  using SlungLoadPlantBase::CalcQuadKinematics;
  void CalcQuadKinematics(const Context& context, std::vector<Eigen::Vector3d>* p_I_m,
                          std::vector<Eigen::Vector3d>* v_I_mps) const override;
  /// Kinetic + gravitational (−g Σ m z) energy, J.
  double CalcEnergy(const Context& context) const override;

  /// Only the quaternions (payload, quad Ball joints) are normalized, and the
  /// radial part of their error estimate removed: Simbody forms q̇ from the
  /// normalized quaternion, so a norm drift |q| ≠ 1 would scale the rotation rate.
  /// There is no constraint to project on.
  bool has_state_projection() const override { return true; }
  bool ProjectState(Context* context, double tolerance,
                    Eigen::VectorXd* error_estimate) const override;

  /// As SimbodySlungLoadPlant::PlaceQuadrotorWithSlackCable: moves quad j's CM
  /// (attitude and body rate unchanged) and marks its cable slack; throws
  /// std::invalid_argument unless the distance to the anchor is < l_j.
  void PlaceQuadrotorWithSlackCable(Context* context, int j, const Eigen::Vector3d& p_IJ_I_m,
                                    const Eigen::Vector3d& v_IJ_I_mps) const;
  /// Per cable, T_j without clamping (negative in compression; 0 while slack).
  std::vector<double> CalcSignedTension(const Context& context, const SlungLoadInput& input) const;
  /// ρ_j = ‖L_j‖ (m) and ρ̇_j (m/s), read from the slider coordinate.
  double CableDistance(const Context& context, int j) const;
  double CableDistanceRate(const Context& context, int j) const;
  /// Σ m v_CM (N·s, F_I).
  Eigen::Vector3d CalcLinearMomentum(const Context& context) const;

  static constexpr int kCableModeGroup = 0;

 protected:
  void SetDefaultState(Context* context) const override;
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;

 private:
  struct Impl;
  struct Scratch;

  Scratch& GetScratch(const Context& context) const;
  Scratch& Prepare(const Context& context, const SlungLoadInput* input) const;
  void WriteBack(const Scratch& scratch, Context* context) const;
  /// Puts cable j on L_I (anchor to quad CM, F_I) with rate Ldot_I and quad j
  /// in attitude R_Ij with angular velocity w_I; the payload must be set.
  void SetCable(Scratch* scratch, int j, const Eigen::Vector3d& L_I, const Eigen::Vector3d& Ldot_I,
                const Eigen::Matrix3d& R_Ij, const Eigen::Vector3d& w_Ij_I, bool taut) const;
  void DeclareCableWitnesses();
  void HandleSlack(Context* context, int j) const;
  void HandleTaut(Context* context, int j) const;

  std::unique_ptr<Impl> impl_;
  CacheEntry<std::shared_ptr<Scratch>> scratch_;
};

}  // namespace slung::plant
