// The switch guard's blend in isolation (control/switch_guard.h).

#include "switch_guard.h"

#include <cmath>

#include <gtest/gtest.h>

namespace slung::control {
namespace {

// s rises from 0 to 1 over T_b with zero rate at both ends, and ṡ is its derivative.
TEST(SwitchGuard, BlendWeightIsSmoothStep) {
  const double T = 6.0;
  double rate = -1.0;
  EXPECT_EQ(BlendWeight(0.0, T, &rate), 0.0);
  EXPECT_EQ(rate, 0.0);
  EXPECT_EQ(BlendWeight(-1.0, T, &rate), 0.0);
  EXPECT_DOUBLE_EQ(BlendWeight(3.0, T, &rate), 0.5);
  EXPECT_DOUBLE_EQ(rate, 1.5 / T);  // the largest rate, at mid-blend
  EXPECT_EQ(BlendWeight(T, T, &rate), 1.0);
  EXPECT_EQ(rate, 0.0);
  EXPECT_EQ(BlendWeight(10 * T, T, &rate), 1.0);
  const double h = 1e-6;
  for (double t : {0.4, 1.7, 4.9}) {
    BlendWeight(t, T, &rate);
    const double fd = (BlendWeight(t + h, T, nullptr) - BlendWeight(t - h, T, nullptr)) / (2 * h);
    EXPECT_NEAR(rate, fd, 1e-8) << t;
  }
}

// At the switch (s = 0) the guarded reference is the old segment's; at s = 1 the new one's.
TEST(SwitchGuard, JumpRemovedAtTheSwitchAndRestored) {
  const PathSegment l2 = PathSegment::Line({105, 23, -10}, {0, 1, 0}, 3.0, 0.0);
  const PathSegment l3 = PathSegment::Line({105, 83, -10}, {-0.98, -0.2, -0.1}, 3.0, M_PI / 2);
  const Eigen::Vector3d x(105.3, 83.1, -10.2), v(0.1, 2.9, 0.05);
  const PathReference a = l2.Evaluate(x, v), b = l3.Evaluate(x, v);
  const ReferenceJump jump = JumpBetween(a, 0.0, b, M_PI / 2);
  // At P3 the two references' v_d differ by the 101.5° turn at 3 m/s.
  EXPECT_NEAR(jump.v_d_mps.norm(), 2 * 3.0 * std::sin(0.5 * 101.5 * M_PI / 180), 0.02);
  EXPECT_DOUBLE_EQ(jump.psi_d_rad, M_PI / 2);
  const PathReference r0 = RemoveJump(b, jump, 0.0, 0.0, v);
  EXPECT_LT((r0.e_p - a.e_p).norm(), 1e-13);
  EXPECT_LT((r0.v_d - a.v_d).norm(), 1e-13);
  EXPECT_LT((r0.e_v - a.e_v).norm(), 1e-13);
  EXPECT_DOUBLE_EQ(RemoveYawJump(M_PI / 2, jump, 0.0), 0.0);
  const PathReference r1 = RemoveJump(b, jump, 1.0, 0.0, v);
  EXPECT_EQ((r1.e_p - b.e_p).norm(), 0.0);
  EXPECT_EQ((r1.v_d - b.v_d).norm(), 0.0);
  EXPECT_DOUBLE_EQ(RemoveYawJump(M_PI / 2, jump, 1.0), M_PI / 2);
  // Yaw steps go the shorter way round: 350° to 10° is +20°.
  EXPECT_NEAR(JumpBetween(a, 350 * M_PI / 180, b, 10 * M_PI / 180).psi_d_rad, 20 * M_PI / 180, 1e-12);
}

// ė_p and v̇_d of the guarded reference are the time derivatives of its e_p
// and v_d along a moving payload during the blend (on the arc, v̇_d ≠ 0).
TEST(SwitchGuard, GuardedRatesMatchFiniteDifferences) {
  const PathSegment from = PathSegment::Line({0, 3, -10}, {1, 0, 0}, 3.0);
  const PathSegment to = PathSegment::Arc({85, 23, -10}, 20.0, 3.0);
  const double T = 4.0, h = 1e-5;
  auto x = [](double t) { return Eigen::Vector3d(84 + 2.5 * t, 3.2 + 0.3 * t * t, -10 + 0.1 * t); };
  auto v = [](double t) { return Eigen::Vector3d(2.5, 0.6 * t, 0.1); };
  const ReferenceJump jump = JumpBetween(from.Evaluate(x(0), v(0)), 0.0, to.Evaluate(x(0), v(0)), 0.0);
  auto guarded = [&](double t) {
    double rate = 0.0;
    const double s = BlendWeight(t, T, &rate);
    return RemoveJump(to.Evaluate(x(t), v(t)), jump, s, rate, v(t));
  };
  for (double t : {0.3, 1.1, 2.0, 3.6}) {
    const PathReference r = guarded(t), plus = guarded(t + h), minus = guarded(t - h);
    EXPECT_LT((r.e_p_dot - (plus.e_p - minus.e_p) / (2 * h)).norm(), 1e-7) << t;
    EXPECT_LT((r.v_d_dot - (plus.v_d - minus.v_d) / (2 * h)).norm(), 1e-7) << t;
    EXPECT_LT((r.e_v - (v(t) - r.v_d)).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace slung::control
