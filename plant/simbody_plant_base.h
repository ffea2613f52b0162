#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slung_load_plant_base.h"

namespace slung::plant {

namespace simbody_internal {
class SimbodySystem;
}  // namespace simbody_internal

/// What the two Simbody formulations of the slung-load system have in common:
/// the physics away from the cables and the evaluation of Simbody per Context.
/// SimbodySlungLoadPlant ties free bodies with Constraint::Rod cables;
/// SimbodyTreePlant makes each cable a chain of joints. Each says how it builds
/// a cable, how it reads the cable's tension and how a cable re-tensions, the
/// parts where the coordinate sets differ.
///
/// Shared physics (F_I = Simbody's Ground, NED, so gravity is g_I = [0, 0, +g]):
/// - payload on a Free mobilizer from Ground, first in x = [q; u]:
///   q = [quaternion w x y z of R_IP, p_IP_I (m)], u = [ω_IP_I (rad/s), v_IP_I (m/s)];
/// - gravity m g_I on every body (Force::UniformGravity, potential −m g·p_I, the NED −g m z);
/// - thrust f_L,j = −f_j R_Ij e3 and torque R_Ij τ_j (τ_j given in F_j) on quad j;
/// - disturbances Δ_t at the payload CM, Δ_r (F_P) on the payload, Δ_j at quad j's CM.
///
/// Rigid cables (cable_model kInextensible) are taut or slack: discrete group
/// kCableModeGroup, size N, 1 while cable j is taut, 0 while slack (default all
/// taut, the AtRest state). Witness functions switch the mode:
/// - taut → slack when T_j + 1e-9·(total weight) crosses 0 from above, with
///   T_j = CalcSignedTension (> 0 pulls quad and anchor together);
/// - slack → taut when l_j + 1e-9·l_j − ‖L_j‖ crosses 0 from above, with
///   ‖L_j‖ = CableDistance; the formulation then applies its perfectly
///   inelastic re-tension impulse (the velocity change of least kinetic energy
///   that stops every taut cable's length rate). If the cable is in
///   compression right after it, it stays slack (it only touched).
/// A guard that does not apply to the current mode returns +1. Right after a
/// switch the newly active guard would start at 0 and chatter on round-off,
/// hence the 1e-9 relative hysteresis bands.
///
/// Ports: those of SlungLoadPlantBase. quad_position, quad_velocity,
/// cable_vector and energy read the Simbody bodies, so they are exact for
/// slack and stretched cables; cable_tip (r_j) is the x,y part of the actual
/// cable vector L_j (anchor t_j to the cable's end on quad j, F_I). A state set
/// with every cable taut while a cable is already in compression stays taut (a
/// witness needs a crossing); SetState callers should start from tension > 0.
///
/// Evaluation: each Context owns one SimTK::State in a scratch entry of the
/// Context, a copy of the system's default state. Before any realize the plant
/// copies x, the cable modes and the inputs into it; inputs are a Simbody
/// discrete variable (Measure_<Vector>::Variable, invalidates Stage::Dynamics)
/// read by a Force::Custom element, so the Simbody system itself stays const.
/// Values that did not change are not rewritten, so Simbody's stage cache is reused.
class SimbodyPlantBase : public SlungLoadPlantBase {
 public:
  ~SimbodyPlantBase() override;

  SlungLoadState GetState(const Context& context) const override;
  /// Puts the bodies in `state` with every cable taut (mode 1). Throws
  /// std::invalid_argument when ‖r_j‖ ≥ l_j, naming the cable, or when the
  /// formulation's coordinates cannot represent the state (SimbodyTreePlant).
  void SetState(Context* context, const SlungLoadState& state) const override;
  SlungLoadAcceleration CalcAcceleration(const Context& context,
                                         const SlungLoadInput& input) const override;
  std::vector<bool> CableTaut(const Context& context) const override;
  /// Quad CM positions (m, F_I) and velocities (m/s, F_I) from the Simbody
  /// bodies, exact also for slack and stretched cables.
  using SlungLoadPlantBase::CalcQuadKinematics;
  void CalcQuadKinematics(const Context& context, std::vector<Eigen::Vector3d>* p_Ij_I_m,
                          std::vector<Eigen::Vector3d>* v_Ij_I_mps) const override;
  /// Simbody's kinetic + potential energy (gravitational −g Σ m z, and the
  /// elastic cables' ½k(d_j − l_j)²), J, from the bodies themselves, so exact
  /// also for slack and stretched cables (the base's CalcMechanicalEnergy
  /// (GetState) assumes ‖L_j‖ = l_j).
  double CalcEnergy(const Context& context) const override;
  bool has_state_projection() const override { return true; }
  /// Simbody's projectQ then projectU (quaternion norms and active
  /// constraints, such as the rods of SimbodySlungLoadPlant) to accuracy
  /// `tolerance` (m for lengths). With an error estimate, its constraint-normal
  /// part is removed too and the projection is local only.
  bool ProjectState(Context* context, double tolerance,
                    Eigen::VectorXd* error_estimate) const override;

  /// Moves quadrotor j's CM to p_IJ_I_m with velocity v_IJ_I_mps (attitude and
  /// body rate unchanged) and marks its cable slack. Throws
  /// std::invalid_argument unless the anchor–attachment distance is < l_j.
  /// For kElastic only the kinematics change.
  void PlaceQuadrotorWithSlackCable(Context* context, int j, const Eigen::Vector3d& p_IJ_I_m,
                                    const Eigen::Vector3d& v_IJ_I_mps) const;
  /// Per cable, T_j without clamping, as the Kane model's CalcSignedTension:
  /// negative in compression, 0 while slack; for kElastic the (never negative)
  /// spring-damper tension. The slack witness and the re-tension handler read it.
  std::vector<double> CalcSignedTension(const Context& context, const SlungLoadInput& input) const;
  /// Anchor-to-attachment distance ‖L_j‖ (m) and its rate (m/s) at the
  /// context's state: measured between the bodies' points in the constraint
  /// form, read from the cable's slider coordinate ρ_j in the tree.
  double CableDistance(const Context& context, int j) const;
  double CableDistanceRate(const Context& context, int j) const;
  /// Total linear momentum Σ m v_CM (N·s, F_I) at the context's state.
  Eigen::Vector3d CalcLinearMomentum(const Context& context) const;

  /// Index of the cable-mode discrete state group (kInextensible only).
  static constexpr int kCableModeGroup = 0;

 protected:
  /// The SimTK::State of one Context.
  struct Scratch;

  SimbodyPlantBase(std::string name, SlungLoadDescription description);

  /// Declares x = [q; u] of `system`, the per-Context SimTK::State and, for
  /// rigid cables, the cable modes and their witnesses. The formulation's
  /// constructor calls it once its system is built; the formulation owns `system`.
  void DeclareSimbodyState(const simbody_internal::SimbodySystem* system);

  /// Copies x, modes and (when non-null) inputs into the scratch state.
  Scratch& Prepare(const Context& context, const SlungLoadInput* input) const;
  /// Writes the scratch state's q, u into the context's continuous state.
  void WriteBack(const Scratch& scratch, Context* context) const;
  /// Throws std::invalid_argument unless span_m < l_j (PlaceQuadrotorWithSlackCable).
  void CheckSlackSpan(int j, double span_m) const;

  void SetDefaultState(Context* context) const override;
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;

 private:
  Scratch& GetScratch(const Context& context) const;
  /// SetState's part in the formulation's coordinates: places the quadrotors
  /// (and their cables) of `state` in `scratch`, whose payload is already set.
  virtual void DoSetQuadrotors(const SlungLoadState& state, Scratch* scratch) const = 0;
  /// PlaceQuadrotorWithSlackCable for a valid j, in the formulation's coordinates.
  virtual void DoPlaceQuadrotorWithSlackCable(Context* context, int j,
                                              const Eigen::Vector3d& p_IJ_I_m,
                                              const Eigen::Vector3d& v_IJ_I_mps) const = 0;
  /// Marks cable j taut and applies the formulation's re-tension impulse.
  virtual void DoHandleTaut(Context* context, int j) const = 0;
  void HandleTaut(Context* context, int j) const;
  void HandleSlack(Context* context, int j) const;
  void DeclareCableWitnesses();

  const simbody_internal::SimbodySystem* system_ = nullptr;
  CacheEntry<std::shared_ptr<Scratch>> scratch_;
};

}  // namespace slung::plant
