#include "path.h"

#include <cmath>
#include <stdexcept>

#include "so3.h"

namespace slung::control {

using math::RotationZYX;

Path::Path(std::vector<PathSegment> segments, PathOptions options)
    : segments_(std::move(segments)), options_(std::move(options)) {
  const int n = num_segments();
  if (n == 0) throw std::invalid_argument("Path: no segments; give at least one");
  if (!options_.leave_time_s.empty() && static_cast<int>(options_.leave_time_s.size()) != n) {
    throw std::invalid_argument("Path: leave_time_s has " +
                                std::to_string(options_.leave_time_s.size()) + " entries for " +
                                std::to_string(n) + " segments; give one per segment or none");
  }
  for (int i = 0; i < n; ++i) {
    const PathSegment& s = segments_[i];
    if (s.kind() == PathSegment::Kind::kArc) {
      if (i == 0) {
        entry_.push_back(s.point_I_m());  // unused: nothing switches into the first segment
      } else if (segments_[i - 1].kind() == PathSegment::Kind::kLine) {
        const PathSegment& prev = segments_[i - 1];
        const Eigen::Vector3d& n_prev = prev.direction_I();
        entry_.push_back(prev.point_I_m() +
                         n_prev * n_prev.dot(s.point_I_m() - prev.point_I_m()));
      } else {
        throw std::invalid_argument("Path: segment " + std::to_string(i + 1) + " (" +
                                    s.Describe() +
                                    ") is an arc that does not follow a line; its entry point "
                                    "is the foot of the perpendicular from its centre on the "
                                    "preceding line. Insert a line before it");
      }
    } else {
      entry_.push_back(s.point_I_m());
    }
    const bool has_time =
        !options_.leave_time_s.empty() && std::isfinite(options_.leave_time_s[i]);
    if (s.kind() == PathSegment::Kind::kPoint && i + 1 < n && !has_time) {
      throw std::invalid_argument("Path: segment " + std::to_string(i + 1) +
                                  " is a point that is not last but has no finite leave time; "
                                  "give it one (PathOptions::leave_time_s, or leave_time_s in "
                                  "its [[path.segment]] table)");
    }
  }
}

bool Path::ShouldLeave(int index, double time_s, const Eigen::Vector3d& x_p) const {
  if (index + 1 >= num_segments()) return false;
  if (!options_.leave_time_s.empty() && std::isfinite(options_.leave_time_s[index])) {
    return time_s >= options_.leave_time_s[index];
  }
  const Eigen::Vector3d& e_next = entry_[index + 1];
  const Eigen::Vector3d normal = segments_[index].TangentAt(e_next);
  return normal.dot(x_p - e_next) >= 0.0;
}

int Path::Advance(int index, double time_s, const Eigen::Vector3d& x_p) const {
  if (index < 0 || index >= num_segments()) {
    throw std::out_of_range("Path::Advance: segment index " + std::to_string(index) +
                            " outside [0, " + std::to_string(num_segments()) + ")");
  }
  while (ShouldLeave(index, time_s, x_p)) ++index;
  return index;
}

PathReference Path::Evaluate(int index, const Eigen::Vector3d& x_p,
                             const Eigen::Vector3d& v_p) const {
  return segment(index).Evaluate(x_p, v_p, options_.include_arc_acceleration);
}

Eigen::Matrix3d Path::PayloadAttitudeCommand(int index) const {
  return RotationZYX(PayloadYaw(index), 0.0, 0.0);
}

Path Section5Path(PathOptions options) {
  std::vector<PathSegment> s;
  s.push_back(PathSegment::Line({0, 3, -10}, {1, 0, 0}, 3.0, 0.0));
  s.push_back(PathSegment::Arc({85, 23, -10}, 20.0, 3.0, 0.0));
  s.push_back(PathSegment::Line({105, 23, -10}, {0, 1, 0}, 3.0, 0.0));
  s.push_back(PathSegment::Line({105, 83, -10}, {-0.98, -0.20, -0.10}, 3.0, M_PI / 2.0));
  return Path(std::move(s), std::move(options));
}

}  // namespace slung::control
