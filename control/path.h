#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "path_segment.h"

namespace slung::control {

/// Options of a Path (docs/equations.md §11 interpretations, as switches).
struct PathOptions {
  /// Include the arc's v̇_d in ζ̂̇ (exact derivative, default) or drop it (the
  /// paper's literal Eq. (14)).
  bool include_arc_acceleration = true;
  /// Empty, or one entry per segment: the time at which segment i is left
  /// (s, absolute). +inf (default) uses the plane-crossing rule. Point
  /// segments that are not last need a finite time (they have no direction).
  std::vector<double> leave_time_s;
};

/// A piecewise reference path (Sec. II.D, V; docs/equations.md §4, §11) with its
/// switching rule and payload attitude schedule.
///
/// Entry points: a line's waypoint, a point's target, and for an arc the foot
/// of the perpendicular from its centre onto the preceding line (the tangent
/// point T1 of Sec. V); an arc must follow a line unless it is first.
/// Switching (interpretation, docs/equations.md §11): segment i is left when the payload
/// crosses the plane through segment i+1's entry point e_{i+1} whose normal is
/// segment i's direction of travel there, i.e. when
///   TangentAt_i(e_{i+1})ᵀ (x_p − e_{i+1}) ≥ 0,
/// or, if a leave time is given, when t ≥ leave_time_s[i]. It never switches
/// back; the last segment is unbounded. Several switches may happen at once.
/// Payload attitude command: R_IP,d = Rz(ψ_d) (φ_d = θ_d = 0), ψ_d from the
/// active segment.
class Path {
 public:
  /// Throws std::invalid_argument for an empty path, an arc that does not
  /// follow a line, a leave_time_s of the wrong size or a non-last point
  /// without a finite leave time.
  explicit Path(std::vector<PathSegment> segments, PathOptions options = {});

  int num_segments() const { return static_cast<int>(segments_.size()); }
  const PathSegment& segment(int i) const { return segments_.at(i); }
  const PathOptions& options() const { return options_; }
  /// Entry point of segment i (F_I, m); see the class comment.
  const Eigen::Vector3d& entry_point(int i) const { return entry_.at(i); }

  /// The active segment after applying the switching rule from `index` at
  /// time t and payload position x_p (never smaller than `index`).
  int Advance(int index, double time_s, const Eigen::Vector3d& x_p_I_m) const;
  /// True when segment `index` (not the last) must be left.
  bool ShouldLeave(int index, double time_s, const Eigen::Vector3d& x_p_I_m) const;

  PathReference Evaluate(int index, const Eigen::Vector3d& x_p_I_m,
                         const Eigen::Vector3d& v_p_I_mps) const;
  double PayloadYaw(int index) const { return segment(index).payload_yaw_rad(); }
  /// R_IP,d = Rz(ψ_d) of segment `index`.
  Eigen::Matrix3d PayloadAttitudeCommand(int index) const;

 private:
  std::vector<PathSegment> segments_;
  PathOptions options_;
  std::vector<Eigen::Vector3d> entry_;
};

/// The path of Sec. V (Table 3, docs/equations.md §11): L1 from P1 = [0, 3, −10] along +x,
/// the arc about [85, 23, −10] with R = 20 m, L2 from P2 = [105, 23, −10]
/// along +y, L3 from P3 = [105, 83, −10] along n_3 = [−0.98, −0.20, −0.10]
/// normalized; all at 3 m/s. Payload yaw 0 on L1, arc, L2 and 90° on L3.
Path Section5Path(PathOptions options = {});

}  // namespace slung::control
