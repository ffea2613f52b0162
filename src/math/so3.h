#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

/// Rotation helpers shared by every layer.
///
/// Conventions (docs/equations.md §0): F_I is NED. A rotation matrix R_AB maps
/// F_B components to F_A components (x_A = R_AB x_B). Euler angles are ZYX
/// (yaw ψ about z, then pitch θ about the new y, then roll φ about the new x):
///   R = Rz(ψ) Ry(θ) Rx(φ),
/// with roll φ = atan2(R21, R22), pitch θ = asin(−R20) ∈ [−π/2, π/2],
/// yaw ψ = atan2(R10, R00). Quaternions are stored (w, x, y, z).
namespace slung::math {

/// Skew matrix x^ with x^ y = x × y (the paper's t^×).
Eigen::Matrix3d Skew(const Eigen::Vector3d& x);

/// vee(S) = [S32, S13, S21], the inverse of Skew for a skew-symmetric S.
Eigen::Vector3d Vee(const Eigen::Matrix3d& S);

/// Rotation vector θ·axis of a rotation matrix (principal logarithm, ‖θ‖ ≤ π),
/// so that R = exp(Skew(LogSO3(R))).
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R);

/// R = Rz(ψ) Ry(θ) Rx(φ) (ZYX Euler angles, rad).
Eigen::Matrix3d RotationZYX(double yaw_rad, double pitch_rad, double roll_rad);

/// ZYX yaw of a rotation matrix, atan2(R10, R00), rad in (−π, π].
double YawZYX(const Eigen::Matrix3d& R);

/// ZYX Euler angles [roll φ, pitch θ, yaw ψ] of a rotation matrix, rad; the
/// inverse of RotationZYX for |θ| < π/2. asin's argument is clamped to [−1, 1].
Eigen::Vector3d EulerZYX(const Eigen::Matrix3d& R);

/// Rotation matrix of a (w, x, y, z) quaternion stored in v[offset, offset+4); normalized first.
Eigen::Matrix3d RotationFromWxyz(const Eigen::VectorXd& v, int offset);

/// q̇ = ½ q ⊗ [0, ω_B] for a (w, x, y, z) quaternion q of R_IB and the body
/// rate ω_B (rad/s, in F_B).
Eigen::Vector4d QuaternionRateWxyz(const Eigen::Vector4d& q, const Eigen::Vector3d& w_B_radps);

/// 3×3 matrix from 9 row-major values v[offset, offset+9).
Eigen::Matrix3d MatrixFromRowMajor(const Eigen::VectorXd& v, int offset);

/// Writes a 3×3 matrix as 9 row-major values into v[offset, offset+9).
void MatrixToRowMajor(const Eigen::Matrix3d& M, Eigen::VectorXd* v, int offset);

}  // namespace slung::math
