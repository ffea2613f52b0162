#include "cable_kinematics.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include "text_format.h"

namespace slung::control {

CableKinematics::CableKinematics(const Eigen::Vector2d& r_I_m, const Eigen::Vector2d& v_I_mps,
                                 double length_m)
    : r_(r_I_m), v_(v_I_mps) {
  const double s2 = length_m * length_m - r_.squaredNorm();
  if (!(s2 > 0.0)) {
    throw std::domain_error("CableKinematics: |r_j| = " + FormatNumber(r_.norm()) +
                            " m reaches the cable length " + FormatNumber(length_m) +
                            " m (cable horizontal); the reduced model is invalid there");
  }
  s_ = std::sqrt(s2);
  L_ << r_.x(), r_.y(), -s_;
  B_.topRows<2>().setIdentity();
  B_.row(2) = r_.transpose() / s_;
  Ldot_ = B_ * v_;
  const double l2 = length_m * length_m;
  P_perp_ = Eigen::Matrix3d::Identity() - L_ * L_.transpose() / l2;
  P_perp_dot_ = -(Ldot_ * L_.transpose() + L_ * Ldot_.transpose()) / l2;
}

Eigen::Vector3d CableKinematics::BdotTimes(const Eigen::Vector2d& mu) const {
  const double z = v_.dot(mu) / s_ + r_.dot(v_) * r_.dot(mu) / (s_ * s_ * s_);
  return Eigen::Vector3d(0.0, 0.0, z);
}

}  // namespace slung::control
