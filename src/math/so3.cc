#include "so3.h"

#include <algorithm>
#include <cmath>

namespace slung::math {

Eigen::Matrix3d Skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d S;
  S << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return S;
}

Eigen::Vector3d Vee(const Eigen::Matrix3d& S) { return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0)); }

Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R) {
  // Eigen's AngleAxis uses a quaternion internally, which is accurate near 0 and π.
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(R).normalized());
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > M_PI) {
    angle = 2.0 * M_PI - angle;
    axis = -axis;
  }
  return angle * axis;
}

Eigen::Matrix3d RotationZYX(double yaw_rad, double pitch_rad, double roll_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double YawZYX(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Vector3d EulerZYX(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                         YawZYX(R));
}

Eigen::Matrix3d RotationFromWxyz(const Eigen::VectorXd& v, int offset) {
  return Eigen::Quaterniond(v(offset), v(offset + 1), v(offset + 2), v(offset + 3))
      .normalized()
      .toRotationMatrix();
}

Eigen::Vector4d QuaternionRateWxyz(const Eigen::Vector4d& q, const Eigen::Vector3d& w_B_radps) {
  const Eigen::Vector3d v = q.tail<3>();
  Eigen::Vector4d qdot;
  qdot(0) = -0.5 * v.dot(w_B_radps);
  qdot.tail<3>() = 0.5 * (q(0) * w_B_radps + v.cross(w_B_radps));
  return qdot;
}

Eigen::Matrix3d MatrixFromRowMajor(const Eigen::VectorXd& v, int offset) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = v(offset + 3 * r + c);
  }
  return M;
}

void MatrixToRowMajor(const Eigen::Matrix3d& M, Eigen::VectorXd* v, int offset) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) (*v)(offset + 3 * r + c) = M(r, c);
  }
}

}  // namespace slung::math
