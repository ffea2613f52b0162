#pragma once

#include <Eigen/Core>

namespace slung::control {

/// The default tilt limit of Eq. (19), deg (the inner loops and `attitude.max_tilt_deg`).
constexpr double kDefaultMaxTiltDeg = 60.0;

/// Result of Eq. (19) for one quadrotor.
struct AttitudeReference {
  Eigen::Matrix3d R_Ij_d = Eigen::Matrix3d::Identity();  ///< desired attitude F_j → F_I.
  double thrust_N = 0.0;                                 ///< f_j = ‖f_v,j‖.
  bool tilt_saturated = false;                           ///< n_z was limited to the tilt cone.
};

/// Desired quadrotor attitude from the virtual force, Eq. (19) (docs/equations.md §9):
///   f_j = ‖f_v,j‖, n_z = −f_v,j/f_j,
///   ñ_x = [cψ, sψ, −(cψ n_z,x + sψ n_z,y)/n_z,z], n_x = ñ_x/‖ñ_x‖, n_y = n_z × n_x,
///   R_Ij,d = [n_x n_y n_z],
/// so −f_j R_Ij,d e3 = f_v,j and the ZYX yaw of R_Ij,d is ψ. The construction
/// is singular as n_z,z → 0, so the tilt angle acos(n_z,z) is limited to
/// max_tilt_rad (< 90°): n_z is moved onto the cone's edge in the same
/// azimuth, and straight up when f_v,j points down with no horizontal part.
/// f_v,j = 0 gives the level attitude Rz(ψ) with zero thrust.
AttitudeReference CalcAttitudeReference(const Eigen::Vector3d& f_v_I_N, double yaw_rad,
                                        double max_tilt_rad);

/// The desired rate of the inner loops (paper Sec. V, docs/equations.md §9):
/// the backward difference between successive desired attitudes Δt apart,
///   ω_d = vee(log(R_d,prevᵀ R_d))/Δt   (rad/s, desired frame),
/// scaled down to ‖ω_d‖ ≤ max_rate_radps (+inf keeps the raw difference).
Eigen::Vector3d DifferenceDesiredRate(const Eigen::Matrix3d& R_d_prev, const Eigen::Matrix3d& R_d,
                                      double dt_s, double max_rate_radps);

}  // namespace slung::control
