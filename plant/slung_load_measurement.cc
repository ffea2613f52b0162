#include "slung_load_measurement.h"

#include <stdexcept>
#include <string>

#include "so3.h"

namespace slung::math {

SlungLoadMeasurement SlungLoadMeasurement::FromPortValues(
    const Eigen::VectorXd& payload_position, const Eigen::VectorXd& payload_velocity,
    const Eigen::VectorXd& payload_rotation, const Eigen::VectorXd& payload_angular_velocity,
    const Eigen::VectorXd& cable_tip, const Eigen::VectorXd& cable_tip_velocity) {
  if (cable_tip.size() % 2 != 0 || cable_tip.size() != cable_tip_velocity.size()) {
    throw std::invalid_argument("SlungLoadMeasurement: cable_tip has " +
                                std::to_string(cable_tip.size()) + " values and cable_tip_velocity " +
                                std::to_string(cable_tip_velocity.size()) +
                                "; both must hold 2 values per quadrotor");
  }
  SlungLoadMeasurement m;
  m.p_IP_I_m = payload_position;
  m.v_IP_I_mps = payload_velocity;
  m.R_IP = MatrixFromRowMajor(payload_rotation, 0);
  m.w_IP_P_radps = payload_angular_velocity;
  const int n = static_cast<int>(cable_tip.size() / 2);
  for (int j = 0; j < n; ++j) {
    m.cable_tip_I_m.push_back(cable_tip.segment<2>(2 * j));
    m.cable_tip_velocity_I_mps.push_back(cable_tip_velocity.segment<2>(2 * j));
  }
  return m;
}

}  // namespace slung::math
