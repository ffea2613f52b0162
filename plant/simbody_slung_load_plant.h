#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "simbody_plant_base.h"

namespace slung::plant {

/// The full multibody plant on Simbody, constraint form: the payload and the N
/// quadrotors are free rigid bodies (6 DOF each, quaternion attitude), tied by
/// N cables. Gravity, thrust, torques, disturbances, the cable modes and their
/// witnesses are those of SimbodyPlantBase; this class builds the cables.
///
/// Cables (description.cable_model):
/// - kInextensible: a Constraint::Rod of length l_j between the payload anchor
///   t_j (F_P) and the quad attachment point d_j (F_j) while taut, disabled
///   while slack. The rod force is +T_j L_j/l_j on the payload and −T_j L_j/l_j
///   on quad j, with T_j = Simbody's rod tension (> 0 pulls the points together).
///   Re-tension impulse: Δu = M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹(−Gu), G the velocity constraint
///   matrix of every active rod, after the rod is projected back on length
///   (the root finder stops within its tolerance of ‖L_j‖ = l_j). A rod is a
///   constraint, so the integrator keeps the state on it by projection.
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
/// - discrete group kCableModeGroup (kInextensible only): the cable modes.
///
/// Evaluation: a mode change enables or disables a rod in the SimTK::State.
class SimbodySlungLoadPlant final : public SimbodyPlantBase {
 public:
  SimbodySlungLoadPlant(std::string name, SlungLoadDescription description);
  ~SimbodySlungLoadPlant() override;

  double CalcElasticEnergy(const Context& context) const override;

 private:
  struct Impl;

  void DoSetQuadrotors(const SlungLoadState& state, Scratch* scratch) const override;
  void DoPlaceQuadrotorWithSlackCable(Context* context, int j, const Eigen::Vector3d& p_IJ_I_m,
                                      const Eigen::Vector3d& v_IJ_I_mps) const override;
  void DoHandleTaut(Context* context, int j) const override;

  std::unique_ptr<Impl> impl_;
};

}  // namespace slung::plant
