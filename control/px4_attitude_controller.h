#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "attitude_loop_inputs.h"
#include "attitude_reference.h"
#include "leaf_system.h"
#include "name_value.h"
#include "slung_load_description.h"

namespace slung::control {

/// Gains of the PX4-like cascade (per body axis x, y, z of F_j).
struct Px4AttitudeConfig {
  double period_s = 0.004;  ///< 250 Hz, as PX4's rate controller.
  Eigen::Vector3d attitude_p_per_s{6.5, 6.5, 2.8};    ///< K_att (MC_*_P).
  Eigen::Vector3d max_rate_radps{3.84, 3.84, 3.49};   ///< ω_sp limit (MC_*RATE_MAX).
  Eigen::Vector3d rate_p_Nms_per_rad{2.5, 2.5, 1.0};  ///< K_p of the rate PID.
  Eigen::Vector3d rate_i_Nm_per_rad{1.0, 1.0, 0.5};   ///< K_i.
  Eigen::Vector3d rate_d_Nms2_per_rad{0.005, 0.005, 0.0};  ///< K_d (on the measurement).
  double rate_integral_limit_Nm = 0.3;  ///< |I_i| ≤ this (anti-windup).
  double max_tilt_rad = kDefaultMaxTiltDeg * M_PI / 180.0;  ///< tilt limit of Eq. (19).
  double max_thrust_N = std::numeric_limits<double>::infinity();

  /// `[px4]`: the gains; the tilt and thrust limits are `[attitude]`'s.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::NonNegative;
    using schema::Positive;
    a->Visit(Field("period_s", &period_s, "s", schema::Period()));
    a->Visit(Field("attitude_p_per_s", &attitude_p_per_s, "1/s", Positive()));
    a->Visit(Field("max_rate_radps", &max_rate_radps, "rad/s", Positive()));
    a->Visit(Field("rate_p_Nms_per_rad", &rate_p_Nms_per_rad, "N*m*s/rad", Positive()));
    a->Visit(Field("rate_i_Nm_per_rad", &rate_i_Nm_per_rad, "N*m/rad", NonNegative()));
    a->Visit(Field("rate_d_Nms2_per_rad", &rate_d_Nms2_per_rad, "N*m*s^2/rad", NonNegative()));
    a->Visit(Field("rate_integral_limit_Nm", &rate_integral_limit_Nm, "N*m", NonNegative()));
  }
};

/// The PX4 cascade for one quadrotor (pure), at sample period T:
///   attitude P:  q_e = q(R_Ijᵀ R_Ij,d) with q_e,w ≥ 0,
///                ω_sp = clamp(2 K_att ⊙ vec(q_e), ±ω_max)       (F_j);
///   rate PID:    e_ω = ω_sp − ω,
///                I ← clamp(I + K_i ⊙ e_ω T, ±I_max),
///                τ = K_p ⊙ e_ω + I − K_d ⊙ (ω − ω_prev)/T.
struct Px4AttitudeLaw {
  Px4AttitudeConfig config;

  Eigen::Vector3d RateSetpoint(const Eigen::Matrix3d& R_Ij, const Eigen::Matrix3d& R_Ij_d,
                               Eigen::Vector3d* attitude_error = nullptr) const;
  /// One rate-PID step; updates `integral_Nm` in place. `omega_prev` is the
  /// previous sample's ω (pass ω itself at the first sample: no derivative kick).
  Eigen::Vector3d RateTorque(const Eigen::Vector3d& omega_sp, const Eigen::Vector3d& omega,
                             const Eigen::Vector3d& omega_prev, Eigen::Vector3d* integral_Nm) const;
};

/// A PX4-like inner loop, an alternative to Eq. (20): the desired attitude
/// and thrust come from Eq. (19) as for AttitudeTracker (f_j = min(‖f_v,j‖,
/// f_max)), and the torque from Px4AttitudeLaw: a P loop on attitude feeding a
/// PID loop on body rate. Unlike Eq. (20) it has no ω_d feedforward and no
/// gyroscopic compensation.
///
/// Discrete-time system, period T; at each update it samples its inputs,
/// computes thrust and torque, steps the integrators and stores the outputs;
/// all outputs are state-only, held until the next update.
///
/// Input ports: as AttitudeTracker (`virtual_force`, `quad_yaw_command`,
/// `reference_sample_time` (unused: no numerical derivatives), `quad_quaternion`,
/// `quad_angular_velocity`).
/// Output ports (state-only): `thrust` (N, N), `torque` (N×3, N·m, F_j);
/// logging: `attitude_error` 2 vec(q_e) (N×3, rad, F_j), `rate_setpoint` ω_sp
/// (N×3, rad/s, F_j), `rate_integral` I (N×3, N·m, F_j), `tilt_saturated`,
/// `thrust_saturated` (N, 0/1).
class Px4AttitudeController : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field for non-positive period,
  /// attitude or rate-P gains or limits, negative I/D gains.
  Px4AttitudeController(std::string name, plant::SlungLoadDescription model,
                        Px4AttitudeConfig config = {});

  const Px4AttitudeLaw& law() const { return law_; }

  /// The rate PID's memory between updates (abstract state), per quadrotor.
  struct RatePidState {
    struct Quad {
      Eigen::Vector3d integral_Nm = Eigen::Vector3d::Zero();       ///< I_j, F_j
      Eigen::Vector3d omega_prev_radps = Eigen::Vector3d::Zero();  ///< ω_j at the last update, F_j
    };
    std::vector<Quad> quads;
    bool started = false;  ///< false until the first update (no ω_prev for the D term yet)
  };

 private:
  // The discrete state group behind each output port.
  struct Outputs {
    DiscreteStateIndex thrust, torque, attitude_error, rate_setpoint, rate_integral,
        tilt_saturated, thrust_saturated;
  };

  void DeclarePorts(const plant::SlungLoadDescription& model);
  void Update(const Context& context, DiscreteValues* next) const;

  int n_;
  Px4AttitudeLaw law_;
  AttitudeLoopInputs in_;
  Outputs out_;
  AbstractStateIndex<RatePidState> pid_;
};

}  // namespace slung::control
