#pragma once

#include <vector>

#include <Eigen/Core>

namespace slung::math {

/// The payload and cable state the controller and the estimator sample from
/// the plant's outputs (docs/equations.md §2, "From measurements").
struct SlungLoadMeasurement {
  Eigen::Vector3d p_IP_I_m = Eigen::Vector3d::Zero();      ///< x_p, F_I.
  Eigen::Vector3d v_IP_I_mps = Eigen::Vector3d::Zero();    ///< v_p, F_I.
  Eigen::Matrix3d R_IP = Eigen::Matrix3d::Identity();      ///< F_P → F_I.
  Eigen::Vector3d w_IP_P_radps = Eigen::Vector3d::Zero();  ///< ω_p, F_P.
  std::vector<Eigen::Vector2d> cable_tip_I_m;              ///< r_j, F_I x,y.
  std::vector<Eigen::Vector2d> cable_tip_velocity_I_mps;   ///< v_j = ṙ_j, F_I x,y.

  /// From the plant port vectors: payload_position (3), payload_velocity (3),
  /// payload_rotation (9, row-major R_IP), payload_angular_velocity (3),
  /// cable_tip (2N), cable_tip_velocity (2N).
  static SlungLoadMeasurement FromPortValues(const Eigen::VectorXd& payload_position,
                                             const Eigen::VectorXd& payload_velocity,
                                             const Eigen::VectorXd& payload_rotation,
                                             const Eigen::VectorXd& payload_angular_velocity,
                                             const Eigen::VectorXd& cable_tip,
                                             const Eigen::VectorXd& cable_tip_velocity);
};

}  // namespace slung::math
