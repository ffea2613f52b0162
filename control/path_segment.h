#pragma once

#include <string>

#include <Eigen/Core>

namespace slung::control {

/// Path errors and their rates at one instant (docs/equations.md §4, §11, §12), all F_I.
struct PathReference {
  Eigen::Vector3d e_p = Eigen::Vector3d::Zero();      ///< position error e_p, m.
  Eigen::Vector3d e_v = Eigen::Vector3d::Zero();      ///< velocity error e_v = v_p − v_d, m/s.
  Eigen::Vector3d e_p_dot = Eigen::Vector3d::Zero();  ///< ė_p, m/s.
  Eigen::Vector3d v_d = Eigen::Vector3d::Zero();      ///< reference velocity v_d, m/s.
  Eigen::Vector3d v_d_dot = Eigen::Vector3d::Zero();  ///< v̇_d, m/s² (0 on lines and points).
};

/// One segment of the reference path, in F_I (NED):
/// - Line (Sec. II.D): waypoint p, unit direction n, speed w ≥ 0.
///     e_p = (1 − n nᵀ)(x_p − p), v_d = w n, ė_p = (1 − n nᵀ) v_p, v̇_d = 0.
/// - Arc (Sec. V, docs/equations.md §11, erratum 20): centre x_c, radius R > 0, speed w_c ≥ 0,
///   horizontal radial direction n_r = ρ_h/‖ρ_h‖ (ρ = x_p − x_c, ρ_h = [ρ_x, ρ_y, 0]),
///   tangent n_c = e3 × n_r (counter-clockwise seen from below, i.e. +x → +y),
///     e_p = (‖ρ_h‖ − R) n_r + ρ_z e3,  v_d = w_c n_c,
///     ė_p = (1 − n_c n_cᵀ) v_p + (1 − R/‖ρ_h‖) n_c n_cᵀ v_p,
///     v̇_d = −w_c n_r (n_cᵀ v_p)/‖ρ_h‖.
///   At the centre (‖ρ_h‖ < 1e-9 R) n_r = e1 is used (the reference is undefined there).
/// - Point (§12, flight tests): target x_t, e_p = x_p − x_t, v_d = 0, ė_p = v_p.
/// Each segment also carries the payload yaw command ψ_d used while it is active.
class PathSegment {
 public:
  enum class Kind { kLine, kArc, kPoint };

  /// Throws std::invalid_argument for a zero or non-finite direction, a
  /// non-finite waypoint or yaw, or a negative or non-finite speed.
  static PathSegment Line(const Eigen::Vector3d& waypoint_I_m, const Eigen::Vector3d& direction_I,
                          double speed_mps, double payload_yaw_rad = 0.0);
  /// Throws for a non-finite centre, radius ≤ 0, negative speed.
  static PathSegment Arc(const Eigen::Vector3d& centre_I_m, double radius_m, double speed_mps,
                         double payload_yaw_rad = 0.0);
  static PathSegment Point(const Eigen::Vector3d& target_I_m, double payload_yaw_rad = 0.0);

  Kind kind() const { return kind_; }
  /// Line: waypoint; arc: centre; point: target.
  const Eigen::Vector3d& point_I_m() const { return point_; }
  /// Line: unit direction n (zero for arcs and points).
  const Eigen::Vector3d& direction_I() const { return direction_; }
  double radius_m() const { return radius_; }
  double speed_mps() const { return speed_; }
  double payload_yaw_rad() const { return yaw_; }

  /// Errors and rates at payload position x_p and velocity v_p. With
  /// `include_arc_acceleration` false the arc's v̇_d is reported as 0 (the
  /// paper's literal Eq. (14), docs/equations.md §11).
  PathReference Evaluate(const Eigen::Vector3d& x_p_I_m, const Eigen::Vector3d& v_p_I_mps,
                         bool include_arc_acceleration = true) const;

  /// Direction of travel at (the horizontal projection of) x: n for a line,
  /// n_c for an arc, zero for a point.
  Eigen::Vector3d TangentAt(const Eigen::Vector3d& x_I_m) const;

  std::string Describe() const;

 private:
  PathSegment() = default;
  /// The checks and fields every kind shares; `what` names the segment in errors.
  static PathSegment Checked(Kind kind, const char* what, const Eigen::Vector3d& point_I_m,
                             double speed_mps, double payload_yaw_rad);
  Eigen::Vector3d RadialDirection(const Eigen::Vector3d& x_I_m, double* rho_h) const;

  Kind kind_ = Kind::kLine;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_ = Eigen::Vector3d::Zero();
  double radius_ = 0.0;
  double speed_ = 0.0;
  double yaw_ = 0.0;
};

}  // namespace slung::control
