#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slung_load_plant_base.h"

namespace slung::plant {

/// The full multibody plant on Simbody: the payload and the N quadrotors are
/// free rigid bodies (6 DOF each, quaternion attitude), tied by N cables.
/// Simbody's Ground frame is F_I (NED), so gravity is g_I = [0, 0, +g].
///
/// Forces (F_I unless marked):
/// - gravity m g_I on every body;
/// - thrust f_L,j = −f_j R_Ij e3 and torque R_Ij τ_j (τ_j given in F_j) on quad j;
/// - disturbances Δ_t at the payload CM, Δ_r (F_P) on the payload, Δ_j at quad j's CM.
///
/// Cables (description.cable_model):
/// - kInextensible: a Constraint::Rod of length l_j between the payload anchor
///   t_j (F_P) and the quad attachment point d_j (F_j) while taut; the rod
///   force is +T_j L_j/l_j on the payload and −T_j L_j/l_j on quad j, with
///   T_j = Simbody's rod tension (> 0 pulls the points together). The rod is
///   disabled while slack. Mode switches are witness events:
///     taut → slack when T_j crosses 0 from above (guard T_j);
///     slack → taut when l_j − ‖L_j‖ crosses 0 from above (guard l_j − ‖L_j‖),
///     with a perfectly inelastic re-tension impulse Δu = M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹(−Gu)
///     (the velocity change of least kinetic energy that satisfies every
///     active rod's velocity constraint). If the rod would be in compression
///     right after the impulse the cable is left slack (it only touched).
///   A guard that does not apply to the current mode returns +1. Right after a
///   switch the newly active guard would start at 0 (T_j = 0, ‖L_j‖ = l_j) and
///   chatter on round-off, so both carry a hysteresis band of 1e-9 relative:
///   slack at T_j = −1e-9·(total weight), taut at ‖L_j‖ = (1 + 1e-9) l_j (the
///   handler's projection then puts the rod back on length).
/// - kElastic: no constraint; a tension-only spring-damper
///   T_j = max(0, k(d_j − l_j) + c ḋ_j) for d_j = ‖L_j‖ > l_j, else 0.
///   Stored energy ½k(d_j − l_j)² for d_j > l_j; cable j is taut when d_j > l_j.
///
/// State:
/// - continuous x = [q; u] = Simbody's generalized coordinates and speeds, in
///   Simbody's mobilized-body order (payload, then quad 1..N). Per body
///   q = [quaternion w x y z of R_IB (4), p_IB_I (3), m] and
///   u = [ω_IB_I (3, rad/s, F_I), v_IB_I (3, m/s, F_I)], where B is the body
///   frame with origin at the CM. Size 13(N+1): all q's first (7(N+1)),
///   then all u's (6(N+1)). ẋ = [q̇; u̇]; q̇ is the quaternion rate.
/// - discrete group 0 (kInextensible only), size N: 1 while cable j is taut,
///   0 while slack. Default: all taut, the AtRest state.
///
/// Ports: those of SlungLoadPlantBase. quad_position, quad_velocity,
/// cable_vector and energy read the Simbody bodies, so they are exact for
/// slack and stretched cables; cable_tip (r_j) is the x,y part of the actual
/// cable vector. A state set with every
/// cable taut while a rod is already in compression stays taut (a witness
/// needs a crossing); SetState callers should start from tension > 0.
///
/// Evaluation: each Context owns one SimTK::State in a scratch entry of the Context,
/// created from the system's default state the first time the context is used.
/// Before any realize the plant copies x, the cable modes (as enabled/disabled
/// rods) and the inputs into it; inputs are a Simbody discrete variable
/// (Measure_<Vector>::Variable, invalidates Stage::Dynamics) read by a
/// Force::Custom element, so the Simbody system itself stays const. Values
/// that did not change are not rewritten, so Simbody's stage cache is reused.
class SimbodySlungLoadPlant final : public SlungLoadPlantBase {
 public:
  SimbodySlungLoadPlant(std::string name, SlungLoadDescription description);
  ~SimbodySlungLoadPlant() override;

  SlungLoadState GetState(const Context& context) const override;
  /// Puts the bodies in `state` with every cable taut (mode 1). Throws
  /// std::invalid_argument when ‖r_j‖ ≥ l_j, naming the cable.
  void SetState(Context* context, const SlungLoadState& state) const override;
  SlungLoadAcceleration CalcAcceleration(const Context& context,
                                         const SlungLoadInput& input) const override;
  std::vector<bool> CableTaut(const Context& context) const override;
  double CalcElasticEnergy(const Context& context) const override;
  /// Quad CM positions (m, F_I) and velocities (m/s, F_I) from the Simbody
  /// bodies, exact also for slack and stretched cables.
  using SlungLoadPlantBase::CalcQuadKinematics;
  void CalcQuadKinematics(const Context& context, std::vector<Eigen::Vector3d>* p_Ij_I_m,
                          std::vector<Eigen::Vector3d>* v_Ij_I_mps) const override;
  /// Kinetic + gravitational (−g Σ m z) + elastic cable energy, J, from the
  /// Simbody bodies themselves, so exact also for slack and stretched cables
  /// (the base's CalcMechanicalEnergy(GetState) assumes ‖L_j‖ = l_j).
  double CalcEnergy(const Context& context) const override;

  bool has_state_projection() const override { return true; }
  /// Simbody's projectQ then projectU (quaternion norms and active rods) to
  /// accuracy `tolerance` (m for rod lengths). With an error estimate, its
  /// constraint-normal part is removed too and the projection is local only.
  bool ProjectState(Context* context, double tolerance,
                    Eigen::VectorXd* error_estimate) const override;

  /// Moves quadrotor j's CM to p_IJ_I_m with velocity v_IJ_I_mps (attitude and
  /// body rate unchanged) and marks its cable slack. Throws
  /// std::invalid_argument unless the anchor–attachment distance is < l_j.
  /// For kElastic only the kinematics change.
  void PlaceQuadrotorWithSlackCable(Context* context, int j, const Eigen::Vector3d& p_IJ_I_m,
                                    const Eigen::Vector3d& v_IJ_I_mps) const;

  /// Per cable, the rod tension without clamping (kInextensible: Simbody's rod
  /// tension, negative in compression; 0 while slack), as the Kane model's
  /// CalcSignedTension. kElastic: the (never negative) spring-damper tension.
  /// The slack witness and the re-tension handler read it too.
  std::vector<double> CalcSignedTension(const Context& context, const SlungLoadInput& input) const;

  /// Anchor-to-attachment distance ‖L_j‖ (m) and its rate (m/s) at the context's state.
  double CableDistance(const Context& context, int j) const;
  double CableDistanceRate(const Context& context, int j) const;

  /// Total linear momentum Σ m v_CM (N·s, F_I) at the context's state.
  Eigen::Vector3d CalcLinearMomentum(const Context& context) const;

  /// Index of the cable-mode discrete state group (kInextensible only).
  static constexpr int kCableModeGroup = 0;

 protected:
  void SetDefaultState(Context* context) const override;
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;

 private:
  struct Impl;
  struct Scratch;

  Scratch& GetScratch(const Context& context) const;
  /// Copies x, modes and (when non-null) inputs into the scratch state.
  Scratch& Prepare(const Context& context, const SlungLoadInput* input) const;
  /// Writes the scratch state's q, u into the context's continuous state.
  void WriteBack(const Scratch& scratch, Context* context) const;
  /// The slack and taut witness functions of every cable (kInextensible).
  void DeclareCableWitnesses();
  void HandleSlack(Context* context, int j) const;
  void HandleTaut(Context* context, int j) const;

  std::unique_ptr<Impl> impl_;
  CacheEntry<std::shared_ptr<Scratch>> scratch_;
};

}  // namespace slung::plant
