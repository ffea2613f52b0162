#include "path_segment.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include "text_format.h"

namespace slung::control {

namespace {

void CheckSpeed(const std::string& what, double speed_mps) {
  if (!std::isfinite(speed_mps) || speed_mps < 0.0) {
    throw std::invalid_argument(what + ": speed_mps = " + FormatNumber(speed_mps) +
                                "; give a finite speed >= 0 (the direction sets the sense)");
  }
}

void CheckYaw(const std::string& what, double yaw_rad) {
  if (!std::isfinite(yaw_rad)) {
    throw std::invalid_argument(what + ": payload_yaw_rad is not finite; give an angle in rad");
  }
}

void CheckPoint(const std::string& what, const Eigen::Vector3d& p) {
  if (!p.allFinite()) {
    throw std::invalid_argument(what + ": point " + FormatVector(p) + " m is not finite");
  }
}

}  // namespace

PathSegment PathSegment::Checked(Kind kind, const char* what, const Eigen::Vector3d& point_I_m,
                                 double speed_mps, double payload_yaw_rad) {
  CheckSpeed(what, speed_mps);
  CheckYaw(what, payload_yaw_rad);
  PathSegment s;
  s.kind_ = kind;
  s.point_ = point_I_m;
  s.speed_ = speed_mps;
  s.yaw_ = payload_yaw_rad;
  return s;
}

PathSegment PathSegment::Line(const Eigen::Vector3d& waypoint_I_m,
                              const Eigen::Vector3d& direction_I, double speed_mps,
                              double payload_yaw_rad) {
  CheckPoint("path line", waypoint_I_m);
  const double norm = direction_I.norm();
  if (!direction_I.allFinite() || !(norm > 1e-12)) {
    throw std::invalid_argument("path line: direction " + FormatVector(direction_I) +
                                " is zero or not finite; give a nonzero direction (it is "
                                "normalized)");
  }
  PathSegment s = Checked(Kind::kLine, "path line", waypoint_I_m, speed_mps, payload_yaw_rad);
  s.direction_ = direction_I / norm;
  return s;
}

PathSegment PathSegment::Arc(const Eigen::Vector3d& centre_I_m, double radius_m, double speed_mps,
                             double payload_yaw_rad) {
  CheckPoint("path arc", centre_I_m);
  if (!std::isfinite(radius_m) || radius_m <= 0.0) {
    throw std::invalid_argument("path arc: radius_m = " + FormatNumber(radius_m) +
                                "; give a finite radius > 0");
  }
  PathSegment s = Checked(Kind::kArc, "path arc", centre_I_m, speed_mps, payload_yaw_rad);
  s.radius_ = radius_m;
  return s;
}

PathSegment PathSegment::Point(const Eigen::Vector3d& target_I_m, double payload_yaw_rad) {
  CheckPoint("path point", target_I_m);
  return Checked(Kind::kPoint, "path point", target_I_m, 0.0, payload_yaw_rad);
}

Eigen::Vector3d PathSegment::RadialDirection(const Eigen::Vector3d& x_I_m, double* rho_h) const {
  const Eigen::Vector3d rho = x_I_m - point_;
  const Eigen::Vector3d h(rho.x(), rho.y(), 0.0);
  *rho_h = h.norm();
  if (*rho_h < 1e-9 * radius_) {
    *rho_h = 1e-9 * radius_;
    return Eigen::Vector3d::UnitX();
  }
  return h / *rho_h;
}

Eigen::Vector3d PathSegment::TangentAt(const Eigen::Vector3d& x_I_m) const {
  switch (kind_) {
    case Kind::kLine:
      return direction_;
    case Kind::kArc: {
      double rho_h = 0.0;
      return Eigen::Vector3d::UnitZ().cross(RadialDirection(x_I_m, &rho_h));
    }
    case Kind::kPoint:
      break;
  }
  return Eigen::Vector3d::Zero();
}

// Eq. (9): e_p = (1 − n nᵀ)(x_p − p), e_v = v_p − v_d on a line; the arc and point forms of
// docs/equations.md §11-§12.
PathReference PathSegment::Evaluate(const Eigen::Vector3d& x_p, const Eigen::Vector3d& v_p,
                                    bool include_arc_acceleration) const {
  PathReference ref;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  switch (kind_) {
    case Kind::kLine: {
      const Eigen::Matrix3d P = I - direction_ * direction_.transpose();
      ref.e_p = P * (x_p - point_);
      ref.v_d = speed_ * direction_;
      ref.e_p_dot = P * v_p;
      break;
    }
    case Kind::kArc: {
      double rho_h = 0.0;
      const Eigen::Vector3d n_r = RadialDirection(x_p, &rho_h);
      const Eigen::Vector3d n_c = Eigen::Vector3d::UnitZ().cross(n_r);
      const double rho_z = x_p.z() - point_.z();
      ref.e_p = (rho_h - radius_) * n_r + rho_z * Eigen::Vector3d::UnitZ();
      ref.v_d = speed_ * n_c;
      const double vc = n_c.dot(v_p);
      ref.e_p_dot = (I - n_c * n_c.transpose()) * v_p + (1.0 - radius_ / rho_h) * vc * n_c;
      if (include_arc_acceleration) ref.v_d_dot = -speed_ * n_r * vc / rho_h;
      break;
    }
    case Kind::kPoint:
      ref.e_p = x_p - point_;
      ref.e_p_dot = v_p;
      break;
  }
  ref.e_v = v_p - ref.v_d;
  return ref;
}

std::string PathSegment::Describe() const {
  std::ostringstream os;
  os.precision(10);
  switch (kind_) {
    case Kind::kLine:
      os << "line from " << FormatVector(point_) << " along " << FormatVector(direction_) << " at "
         << speed_
         << " m/s";
      break;
    case Kind::kArc:
      os << "arc about " << FormatVector(point_) << " radius " << radius_ << " m at " << speed_
         << " m/s";
      break;
    case Kind::kPoint:
      os << "point " << FormatVector(point_);
      break;
  }
  os << ", payload yaw " << yaw_ << " rad";
  return os.str();
}

}  // namespace slung::control
