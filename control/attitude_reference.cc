#include "attitude_reference.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "so3.h"
#include "text_format.h"

namespace slung::control {

AttitudeReference CalcAttitudeReference(const Eigen::Vector3d& f_v, double yaw_rad,
                                        double max_tilt_rad) {
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < 0.5 * M_PI)) {
    throw std::invalid_argument("CalcAttitudeReference: max_tilt_rad = " +
                                FormatNumber(max_tilt_rad) +
                                "; it must lie in (0, pi/2) because Eq. (19) is singular at "
                                "90 deg tilt");
  }
  AttitudeReference out;
  out.thrust_N = f_v.norm();
  Eigen::Vector3d n_z = Eigen::Vector3d::UnitZ();
  if (out.thrust_N > 0.0) n_z = -f_v / out.thrust_N;
  const double cos_max = std::cos(max_tilt_rad);
  if (n_z.z() < cos_max) {
    out.tilt_saturated = true;
    const Eigen::Vector2d h = n_z.head<2>();
    const double hn = h.norm();
    if (hn > 1e-12) {
      n_z << std::sin(max_tilt_rad) * h / hn, cos_max;
    } else {
      n_z = Eigen::Vector3d::UnitZ();
    }
  }
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Eigen::Vector3d nx_tilde(c, s, -(c * n_z.x() + s * n_z.y()) / n_z.z());
  const Eigen::Vector3d n_x = nx_tilde.normalized();
  const Eigen::Vector3d n_y = n_z.cross(n_x);
  out.R_Ij_d.col(0) = n_x;
  out.R_Ij_d.col(1) = n_y;
  out.R_Ij_d.col(2) = n_z;
  return out;
}

Eigen::Vector3d DifferenceDesiredRate(const Eigen::Matrix3d& R_d_prev, const Eigen::Matrix3d& R_d,
                                      double dt_s, double max_rate_radps) {
  Eigen::Vector3d w_d = math::LogSO3(R_d_prev.transpose() * R_d) / dt_s;
  if (w_d.norm() > max_rate_radps) w_d *= max_rate_radps / w_d.norm();
  return w_d;
}

}  // namespace slung::control
