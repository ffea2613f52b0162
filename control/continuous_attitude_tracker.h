#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "attitude_tracker.h"
#include "leaf_system.h"
#include "slung_load_description.h"

namespace slung::control {

/// The inner loop of AttitudeTracker in continuous time, as in the paper's
/// analysis: Eq. (19) and Eq. (20) (same law functions, same gains) evaluated
/// at every right-hand-side evaluation instead of sampled and held at 500 Hz:
///   τ_j(t) = CalcTorque(J_j, b_r, b_ω, R_Ij(t), ω_j(t), R_Ij,d, ω_d,j, ω̇_d,j),
///   f_j = min(‖f_v,j‖, f_max).
///
/// The reference R_Ij,d, ω_d,j, ω̇_d,j is AttitudeTracker's: R_Ij,d follows
/// the held f_v,j; ω_d and ω̇_d are the backward differences between
/// successive outer-loop samples (recognised by `reference_sample_time`):
///   ω_d[k] = vee(log(R_d[k−1]ᵀ R_d[k]))/Δt, ω̇_d[k] = (ω_d[k] − ω_d[k−1])/Δt,
/// 0 at the first sample and while the sample time is negative, with the same
/// optional limit max_desired_rate_radps. The previous sample is discrete
/// state, stored by a periodic update with config.period_s = the outer-loop
/// period (and offset): an update at t_k sees the sample held before t_k,
/// so from t_k on the outputs difference sample k against k−1 without delay.
///
/// Ports: AttitudeTracker's (inputs `virtual_force`, `quad_yaw_command`,
/// `reference_sample_time`, `quad_quaternion`, `quad_angular_velocity`;
/// outputs `thrust`, `torque`, `attitude_error`, `desired_angular_velocity`,
/// `desired_attitude`, `tilt_saturated`, `thrust_saturated`), but every output
/// depends on the inputs at the same instant (direct feedthrough). The thrust
/// before the outer loop's first sample is Eq. (19) of the held f_v, not
/// AttitudeTrackerConfig::initial_thrust_N.
class ContinuousAttitudeTracker : public AttitudeTrackerBase {
 public:
  /// See AttitudeTrackerBase; config.period_s is the reference update period.
  ContinuousAttitudeTracker(std::string name, plant::SlungLoadDescription model,
                            AttitudeTrackerConfig config = {});

 private:
  struct Quad {
    Eigen::Matrix3d R_d;
    Eigen::Vector3d w_d, w_d_dot, torque, e_r;
    double thrust_N = 0.0;
    bool tilt_saturated = false, thrust_saturated = false;
  };
  void Calc(const Context& context, std::vector<Quad>* quads) const;
  void Update(const Context& context, DiscreteValues* next) const;

  AbstractStateIndex<Reference> previous_;  ///< the stored outer-loop sample
  CacheEntry<std::vector<Quad>> quads_;     ///< reference and law at the context's inputs
};

}  // namespace slung::control
