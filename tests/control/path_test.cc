#include "path.h"

#include <cmath>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace slung::control {
namespace {

// Payload moving with constant acceleration: x(t) = x0 + v0 t + ½ a t².
struct Motion {
  Eigen::Vector3d x0, v0, a;
  Eigen::Vector3d x(double t) const { return x0 + v0 * t + 0.5 * a * t * t; }
  Eigen::Vector3d v(double t) const { return v0 + a * t; }
};

// Central differences of e_p and v_d along a motion, compared with ė_p and v̇_d.
void ExpectRatesMatchFiniteDifferences(const PathSegment& s, const Motion& m) {
  const double h = 1e-5;
  for (double t : {0.0, 0.7, 1.9}) {
    const PathReference ref = s.Evaluate(m.x(t), m.v(t));
    const PathReference plus = s.Evaluate(m.x(t + h), m.v(t + h));
    const PathReference minus = s.Evaluate(m.x(t - h), m.v(t - h));
    EXPECT_LT((ref.e_p_dot - (plus.e_p - minus.e_p) / (2 * h)).norm(), 1e-8) << s.Describe();
    EXPECT_LT((ref.v_d_dot - (plus.v_d - minus.v_d) / (2 * h)).norm(), 1e-8) << s.Describe();
  }
}

// On a line e_p is the perpendicular offset and v_d = w n.
TEST(PathSegment, LineErrors) {
  const PathSegment s = PathSegment::Line({0, 3, -10}, {2, 0, 0}, 3.0);
  EXPECT_DOUBLE_EQ(s.direction_I().norm(), 1.0);
  const PathReference r = s.Evaluate({10, 5, -8}, {1, 2, 3});
  EXPECT_LT((r.e_p - Eigen::Vector3d(0, 2, 2)).norm(), 1e-14);
  EXPECT_LT((r.v_d - Eigen::Vector3d(3, 0, 0)).norm(), 1e-14);
  EXPECT_LT((r.e_v - Eigen::Vector3d(-2, 2, 3)).norm(), 1e-14);
  EXPECT_LT((r.e_p_dot - Eigen::Vector3d(0, 2, 3)).norm(), 1e-14);
  EXPECT_EQ(r.v_d_dot.norm(), 0.0);
}

// On the arc e_p = (‖ρ_h‖ − R) n_r + ρ_z e3 and v_d = w_c e3 × n_r (docs/equations.md §11).
TEST(PathSegment, ArcErrors) {
  const PathSegment s = PathSegment::Arc({85, 23, -10}, 20.0, 3.0);
  const PathReference r = s.Evaluate({85, 0, -9}, {0, 0, 0});
  EXPECT_LT((r.e_p - Eigen::Vector3d(0, -3, 1)).norm(), 1e-14);
  EXPECT_LT((r.v_d - Eigen::Vector3d(3, 0, 0)).norm(), 1e-14);  // +x at T1
  const PathReference r2 = s.Evaluate({105, 23, -10}, {0, 3, 0});
  EXPECT_LT(r2.e_p.norm(), 1e-14);
  EXPECT_LT((r2.v_d - Eigen::Vector3d(0, 3, 0)).norm(), 1e-14);  // +y at P2
  // On the circle at the reference speed: v̇_d is the centripetal acceleration w²/R.
  EXPECT_LT((r2.v_d_dot - Eigen::Vector3d(-9.0 / 20.0, 0, 0)).norm(), 1e-14);
}

// ė_p and v̇_d agree with finite differences on a line, the arc and a point.
TEST(PathSegment, RatesMatchFiniteDifferences) {
  const Motion m{{70, 8, -11}, {2.0, 1.5, -0.4}, {0.3, -0.2, 0.5}};
  ExpectRatesMatchFiniteDifferences(PathSegment::Line({0, 3, -10}, {-0.98, -0.2, -0.1}, 3.0), m);
  ExpectRatesMatchFiniteDifferences(PathSegment::Arc({85, 23, -10}, 20.0, 3.0), m);
  ExpectRatesMatchFiniteDifferences(PathSegment::Point({1, 2, -3}), m);
}

// Dropping the arc acceleration (paper's literal Eq. 14) zeroes v̇_d only.
TEST(PathSegment, ArcAccelerationSwitch) {
  const PathSegment s = PathSegment::Arc({85, 23, -10}, 20.0, 3.0);
  const PathReference with = s.Evaluate({90, 5, -10}, {3, 1, 0}, true);
  const PathReference without = s.Evaluate({90, 5, -10}, {3, 1, 0}, false);
  EXPECT_GT(with.v_d_dot.norm(), 0.1);
  EXPECT_EQ(without.v_d_dot.norm(), 0.0);
  EXPECT_EQ((with.e_p_dot - without.e_p_dot).norm(), 0.0);
}

// Bad segment parameters are refused with the field named.
TEST(PathSegment, RefusesBadParameters) {
  using testing::HasSubstr;
  using testing::ThrowsMessage;
  EXPECT_THAT([] { PathSegment::Line({0, 0, 0}, {0, 0, 0}, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("direction")));
  EXPECT_THAT([] { PathSegment::Line({0, 0, 0}, {NAN, 0, 0}, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("direction")));
  EXPECT_THAT([] { PathSegment::Line({0, 0, 0}, {1, 0, 0}, -1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("speed_mps")));
  EXPECT_THAT([] { PathSegment::Arc({0, 0, 0}, 0.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("radius_m")));
  EXPECT_THAT(
      [] {
        Path p({PathSegment::Arc({0, 0, 0}, 1.0, 1.0), PathSegment::Arc({5, 0, 0}, 1.0, 1.0)});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("does not follow a line")));
}

// Sec. V path: n_3 is normalized, the arc enters at the tangent point T1, yaw is 90° on L3.
TEST(Path, Section5Geometry) {
  const Path p = Section5Path();
  ASSERT_EQ(p.num_segments(), 4);
  const Eigen::Vector3d n3 = p.segment(3).direction_I();
  EXPECT_NEAR(n3.norm(), 1.0, 1e-15);
  EXPECT_LT((n3 - Eigen::Vector3d(-0.97494, -0.19897, -0.09948)).norm(), 1e-5);
  EXPECT_LT((p.entry_point(1) - Eigen::Vector3d(85, 3, -10)).norm(), 1e-14);
  EXPECT_EQ(p.PayloadYaw(2), 0.0);
  EXPECT_DOUBLE_EQ(p.PayloadYaw(3), M_PI / 2);
  EXPECT_LT((p.PayloadAttitudeCommand(3) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY())
                .norm(),
            1e-15);
}

// Switching on the Sec. V path: x ≥ 85 (L1→arc), y ≥ 23 (arc→L2), y ≥ 83 (L2→L3), never back.
TEST(Path, Section5SwitchingRule) {
  const Path p = Section5Path();
  EXPECT_EQ(p.Advance(0, 0.0, {84.999, 3, -10}), 0);
  EXPECT_EQ(p.Advance(0, 0.0, {85.0, 3.4, -10}), 1);
  EXPECT_EQ(p.Advance(1, 0.0, {104.9, 22.99, -10}), 1);
  EXPECT_EQ(p.Advance(1, 0.0, {104.9, 23.0, -10}), 2);
  EXPECT_EQ(p.Advance(2, 0.0, {105.2, 82.99, -10}), 2);
  EXPECT_EQ(p.Advance(2, 0.0, {105.2, 83.0, -10}), 3);
  EXPECT_EQ(p.Advance(3, 0.0, {0, 3, -10}), 3);      // never back
  EXPECT_EQ(p.Advance(1, 0.0, {0, 3, -10}), 1);      // never back
  EXPECT_EQ(p.Advance(0, 0.0, {106, 90, -10}), 3);   // several planes crossed at once
}

// Leave times replace the plane rule, e.g. for point-stabilization schedules (§12).
TEST(Path, LeaveTimes) {
  PathOptions options;
  options.leave_time_s = {10.0, INFINITY};
  const Path p({PathSegment::Point({-0.3, 0, -1}), PathSegment::Point({0.6, 0, -1}, 0.3)},
               options);
  EXPECT_EQ(p.Advance(0, 9.99, {5, 5, 5}), 0);
  EXPECT_EQ(p.Advance(0, 10.0, {5, 5, 5}), 1);
  const PathReference r = p.Evaluate(1, {0.5, 0.1, -1}, {0.2, 0, 0});
  EXPECT_LT((r.e_p - Eigen::Vector3d(-0.1, 0.1, 0)).norm(), 1e-15);
  EXPECT_LT((r.e_v - Eigen::Vector3d(0.2, 0, 0)).norm(), 1e-15);
  EXPECT_THAT([] { Path q({PathSegment::Point({0, 0, 0}), PathSegment::Point({1, 0, 0})}); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("leave time")));
}

}  // namespace
}  // namespace slung::control
