#include "cable_kinematics.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "number_format.h"

namespace slung::math {

TautCable CalcTautCable(const Eigen::Vector2d& r_I_m, double length_m, int cable_number) {
  TautCable c;
  c.s_squared_m2 = length_m * length_m - r_I_m.squaredNorm();
  if (!(c.s_squared_m2 > 0.0)) {
    const std::string cable =
        cable_number > 0 ? "cable " + std::to_string(cable_number) + ": " : "";
    throw std::domain_error(cable + "|r_j| = " + FormatNumber(r_I_m.norm()) + " m >= l_j = " +
                            FormatNumber(length_m) +
                            " m; the reduced model cannot represent a cable at or below the "
                            "horizontal");
  }
  c.s_m = std::sqrt(c.s_squared_m2);
  c.L_I_m << r_I_m, -c.s_m;
  return c;
}

Eigen::Vector3d CableVectorRate(const Eigen::Vector2d& r_I_m, const Eigen::Vector2d& v_I_mps,
                                double s_m) {
  return Eigen::Vector3d(v_I_mps.x(), v_I_mps.y(), r_I_m.dot(v_I_mps) / s_m);
}

CableKinematics::CableKinematics(const Eigen::Vector2d& r_I_m, const Eigen::Vector2d& v_I_mps,
                                 double length_m)
    : r_(r_I_m), v_(v_I_mps) {
  const TautCable cable = CalcTautCable(r_, length_m);
  s_ = cable.s_m;
  L_ = cable.L_I_m;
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

}  // namespace slung::math
