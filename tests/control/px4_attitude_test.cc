// The PX4-like cascade (attitude P on rate PID) alone: its set-point law,
// anti-windup, and that it brings a rigid quadrotor from 30 deg away to rest.

#include <cmath>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "px4_attitude_controller.h"

namespace slung::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d Rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(Px4AttitudeTest, RateSetpointIsPOnTheQuaternionError) {
  const Px4AttitudeLaw law{Px4AttitudeConfig{}};
  Eigen::Vector3d e;
  // Desired 0.1 rad about body x: omega_sp,x = K_x 2 sin(0.05).
  const Eigen::Vector3d w = law.RateSetpoint(Eigen::Matrix3d::Identity(), Rot(0.1, Eigen::Vector3d::UnitX()), &e);
  EXPECT_NEAR(e.x(), 2.0 * std::sin(0.05), 1e-14);
  EXPECT_NEAR(w.x(), 6.5 * 2.0 * std::sin(0.05), 1e-13);
  EXPECT_NEAR(w.tail<2>().norm(), 0.0, 1e-14);
  // The error is in the body frame: a yawed quad sees a roll error about its own x.
  const Eigen::Matrix3d R = Rot(1.0, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d w_body = law.RateSetpoint(R, R * Rot(0.1, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(w_body.x(), w.x(), 1e-13);
  // 170 deg about z: clamped to the yaw rate limit, along the short way.
  const Eigen::Vector3d w_big = law.RateSetpoint(Eigen::Matrix3d::Identity(), Rot(-170 * kDeg, Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(w_big.z(), -3.49);
}

TEST(Px4AttitudeTest, RateIntegralIsClampedAndDerivativeActsOnTheMeasurement) {
  Px4AttitudeConfig c;
  const Px4AttitudeLaw law{c};
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();
  const Eigen::Vector3d sp(1.0, 0.0, 0.0), w = Eigen::Vector3d::Zero();
  for (int k = 0; k < 1000; ++k) law.RateTorque(sp, w, w, &integral);
  EXPECT_EQ(integral.x(), c.rate_integral_limit_Nm);
  // Constant error, no motion: tau = K_p e + I; a set-point step gives no D kick.
  EXPECT_NEAR(law.RateTorque(sp, w, w, &integral).x(), 2.5 + 0.3, 1e-12);
  // Motion of 0.01 rad/s in one sample: D = -K_d 0.01 / T.
  Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const Eigen::Vector3d moving(0.01, 0.0, 0.0);
  const double tau = law.RateTorque(moving, moving, w, &zero).x();
  EXPECT_NEAR(tau, -0.005 * 0.01 / c.period_s, 1e-12);
}

// A rigid body J w' = tau - w x J w, R' = R w^x, under the 250 Hz loop (held
// torque, 0.25 ms Euler-exponential substeps): 30 deg roll + 30 deg yaw away
// from the set point, it comes to within 0.1 deg in 4 s.
TEST(Px4AttitudeTest, BringsARigidQuadToTheSetPoint) {
  const Px4AttitudeLaw law{Px4AttitudeConfig{}};
  const Eigen::Matrix3d J = Eigen::Vector3d(0.1, 0.1, 0.2).asDiagonal();
  const Eigen::Matrix3d R_d = Rot(0.3, Eigen::Vector3d(0.2, -1.0, 0.4));
  Eigen::Matrix3d R = R_d * Rot(30 * kDeg, Eigen::Vector3d::UnitX()) * Rot(30 * kDeg, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), w_prev = w, integral = Eigen::Vector3d::Zero();
  const double T = law.config.period_s;
  const int sub = 16;
  for (int k = 0; k < static_cast<int>(4.0 / T); ++k) {
    const Eigen::Vector3d tau = law.RateTorque(law.RateSetpoint(R, R_d), w, w_prev, &integral);
    w_prev = w;
    for (int s = 0; s < sub; ++s) {
      const double h = T / sub;
      w += h * J.inverse() * (tau - w.cross(J * w));
      if (w.norm() > 0) R = R * Rot(w.norm() * h, w);
    }
  }
  EXPECT_LT(Eigen::AngleAxisd(R_d.transpose() * R).angle(), 0.1 * kDeg);
  EXPECT_LT(w.norm(), 1e-3);
}

TEST(Px4AttitudeTest, RefusesANonPositiveGainNamingIt) {
  Px4AttitudeConfig c;
  c.rate_p_Nms_per_rad.y() = 0.0;
  try {
    Px4AttitudeController("px4", plant::SlungLoadDescription{}, c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Px4AttitudeController: rate_p_Nms_per_rad[2] = 0 N*m*s/rad; it must be finite and > 0");
  }
}

TEST(Px4AttitudeTest, RefusesAPeriodBelowTheFloorNamingIt) {
  Px4AttitudeConfig c;
  c.period_s = 0.0;
  EXPECT_THAT([&] { Px4AttitudeController("px4", plant::SlungLoadDescription{}, c); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "Px4AttitudeController: period_s = 0 s; a period must be >= 1e-6 s (e.g. 0.01 for 100 Hz)")));
}

}  // namespace
}  // namespace slung::control
