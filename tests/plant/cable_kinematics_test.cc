#include "cable_kinematics.h"

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "slung_load_measurement.h"

namespace slung::math {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A 0.3-0.4-1.2 cable of length 1.3: L = [0.3, 0.4, −1.2] points up (NED) and ‖L‖ = l.
TEST(CableKinematicsTest, TautCableAnalyticValue) {
  const TautCable c = CalcTautCable(Vector2d(0.3, 0.4), 1.3);
  EXPECT_NEAR(c.s_squared_m2, 1.44, 1e-15);
  EXPECT_NEAR(c.s_m, 1.2, 1e-15);
  EXPECT_EQ(c.L_I_m.head<2>(), Vector2d(0.3, 0.4));
  EXPECT_EQ(c.L_I_m.z(), -c.s_m);
  EXPECT_NEAR(c.L_I_m.norm(), 1.3, 1e-15);
}

// L̇ = [v; rᵀv/s] is the time derivative of L(r + v t) (central difference), it is
// perpendicular to L, and CableKinematics' B v agrees with it to rounding.
TEST(CableKinematicsTest, RateIsTheDerivative) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  const double l = 0.98, h = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const Vector2d r(u(rng), u(rng)), v(u(rng), u(rng));
    const TautCable c = CalcTautCable(r, l);
    const Vector3d rate = CableVectorRate(r, v, c.s_m);
    const Vector3d fd =
        (CalcTautCable(r + h * v, l).L_I_m - CalcTautCable(r - h * v, l).L_I_m) / (2 * h);
    EXPECT_LT((rate - fd).norm(), 1e-7);
    EXPECT_NEAR(rate.dot(c.L_I_m), 0.0, 1e-14);
    const CableKinematics k(r, v, l);
    EXPECT_EQ(k.L(), c.L_I_m);
    EXPECT_LT((k.Ldot() - rate).norm(), 1e-14);
    EXPECT_LT((k.P_perp() * k.L()).norm(), 1e-14);
    EXPECT_LT((k.P_perp() * k.B() - k.B()).norm(), 1e-14);
  }
}

// A cable at or below the horizontal is refused, naming the cable when known.
TEST(CableKinematicsTest, RefusesHorizontalCable) {
  try {
    CalcTautCable(Vector2d(0.6, 0.8), 0.98, 2);
    FAIL() << "accepted |r| = 1 m > l = 0.98 m";
  } catch (const std::domain_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cable 2: |r_j| = 1 m >= l_j = 0.98 m; the reduced model cannot represent a cable "
              "at or below the horizontal");
  }
  try {
    CableKinematics(Vector2d(0.98, 0.0), Vector2d::Zero(), 0.98);
    FAIL() << "accepted |r| = l";
  } catch (const std::domain_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "|r_j| = 0.98 m >= l_j = 0.98 m; the reduced model cannot represent a cable at or "
              "below the horizontal");
  }
}

// FromPortValues unpacks row-major R_IP and two tip values per quadrotor.
TEST(SlungLoadMeasurementTest, FromPortValues) {
  Eigen::VectorXd R(9), tip(4), tip_rate(4);
  R << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  tip << 0.1, 0.2, 0.3, 0.4;
  tip_rate << -0.1, -0.2, -0.3, -0.4;
  const SlungLoadMeasurement m = SlungLoadMeasurement::FromPortValues(
      Vector3d(1, 2, 3), Vector3d(4, 5, 6), R, Vector3d(7, 8, 9), tip, tip_rate);
  EXPECT_EQ(m.R_IP(0, 1), 2.0);
  EXPECT_EQ(m.R_IP(1, 0), 4.0);
  ASSERT_EQ(m.cable_tip_I_m.size(), 2u);
  EXPECT_EQ(m.cable_tip_I_m[1], Vector2d(0.3, 0.4));
  EXPECT_EQ(m.cable_tip_velocity_I_mps[0], Vector2d(-0.1, -0.2));
  try {
    SlungLoadMeasurement::FromPortValues(Vector3d::Zero(), Vector3d::Zero(), R, Vector3d::Zero(),
                                         tip, tip_rate.head(2));
    FAIL() << "accepted 4 tip values and 2 tip rates";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "SlungLoadMeasurement: cable_tip has 4 values and cable_tip_velocity 2; both must "
              "hold 2 values per quadrotor");
  }
}

}  // namespace
}  // namespace slung::math
