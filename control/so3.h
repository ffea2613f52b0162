#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slung::control {

/// Skew matrix x^ with x^ y = x × y.
Eigen::Matrix3d Skew(const Eigen::Vector3d& x);

/// vee(S) = [S32, S13, S21], the inverse of Skew for a skew-symmetric S.
Eigen::Vector3d Vee(const Eigen::Matrix3d& S);

/// Rotation vector θ·axis of a rotation matrix (principal logarithm, ‖θ‖ ≤ π),
/// so that R = exp(Skew(LogSO3(R))).
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R);

/// R = Rz(ψ) Ry(θ) Rx(φ) (ZYX Euler angles, docs/equations.md §0).
Eigen::Matrix3d RotationZYX(double yaw_rad, double pitch_rad, double roll_rad);

/// ZYX yaw of a rotation matrix, atan2(R10, R00).
double YawZYX(const Eigen::Matrix3d& R);

/// Rotation matrix of a (w, x, y, z) quaternion stored in v[offset, offset+4); normalized first.
Eigen::Matrix3d RotationFromWxyz(const Eigen::VectorXd& v, int offset);

/// 3×3 matrix from 9 row-major values v[offset, offset+9).
Eigen::Matrix3d MatrixFromRowMajor(const Eigen::VectorXd& v, int offset);

/// Writes a 3×3 matrix as 9 row-major values into v[offset, offset+9).
void MatrixToRowMajor(const Eigen::Matrix3d& M, Eigen::VectorXd* v, int offset);

}  // namespace slung::control
