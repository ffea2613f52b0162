#include "so3.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace slung::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d Rx(double a) {
  Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Matrix3d Ry(double a) {
  Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Matrix3d Rz(double a) {
  Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

// Skew([1, 2, 3]) is the matrix written out by hand; it is antisymmetric and Vee inverts it.
TEST(So3Test, SkewAnalyticValueAndVee) {
  Matrix3d expected;
  expected << 0, -3, 2, 3, 0, -1, -2, 1, 0;
  const Vector3d x(1, 2, 3);
  EXPECT_EQ(Skew(x), expected);
  EXPECT_EQ(Skew(x) + Skew(x).transpose(), Matrix3d::Zero());
  EXPECT_EQ(Vee(Skew(x)), x);
}

// x^ y = x × y, [a^, b^] = (a × b)^, and R x^ Rᵀ = (R x)^.
TEST(So3Test, SkewIdentities) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 100; ++i) {
    const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Matrix3d R = RotationZYX(u(rng), 0.7 * u(rng), u(rng));
    EXPECT_LT((Skew(a) * b - a.cross(b)).norm(), 1e-14);
    EXPECT_LT((Skew(a) * Skew(b) - Skew(b) * Skew(a) - Skew(a.cross(b))).norm(), 1e-13);
    EXPECT_LT((R * Skew(a) * R.transpose() - Skew(R * a)).norm(), 1e-13);
  }
}

// R = Rz(ψ) Ry(θ) Rx(φ) with the elementary rotations written out; a 90° yaw turns
// north (x) into east (y) in NED, and a 90° pitch turns north into up (−z).
TEST(So3Test, RotationZYXIsYawPitchRoll) {
  EXPECT_LT((RotationZYX(M_PI / 2, 0, 0) * Vector3d::UnitX() - Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((RotationZYX(0, M_PI / 2, 0) * Vector3d::UnitX() + Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((RotationZYX(0, 0, M_PI / 2) * Vector3d::UnitY() - Vector3d::UnitZ()).norm(), 1e-15);
  const double yaw = 0.7, pitch = -0.3, roll = 1.1;
  EXPECT_LT((RotationZYX(yaw, pitch, roll) - Rz(yaw) * Ry(pitch) * Rx(roll)).norm(), 1e-15);
}

// EulerZYX inverts RotationZYX for |pitch| < π/2, and YawZYX is its third entry.
TEST(So3Test, EulerRoundTrip) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI + 1e-9, M_PI);
  std::uniform_real_distribution<double> pitch(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  for (int i = 0; i < 200; ++i) {
    const double y = angle(rng), p = pitch(rng), r = angle(rng);
    const Matrix3d R = RotationZYX(y, p, r);
    const Vector3d e = EulerZYX(R);
    EXPECT_NEAR(e(0), r, 1e-12);
    EXPECT_NEAR(e(1), p, 1e-12);
    EXPECT_NEAR(e(2), y, 1e-12);
    EXPECT_EQ(YawZYX(R), e(2));
    EXPECT_LT((RotationZYX(e(2), e(1), e(0)) - R).norm(), 1e-13);
  }
}

// At pitch ±90° the asin argument can round past ±1: the pitch stays finite and exact.
TEST(So3Test, EulerAtGimbalLockStaysFinite) {
  Matrix3d R = RotationZYX(0.2, M_PI / 2, 0.0);
  R(2, 0) = -1.0 - 1e-15;
  const Vector3d e = EulerZYX(R);
  EXPECT_TRUE(e.allFinite());
  EXPECT_EQ(e(1), M_PI / 2);
}

// LogSO3 returns θ n for a rotation of θ ∈ [0, π) about a unit axis n, and 0 for 1.
TEST(So3Test, LogSO3RoundTrip) {
  EXPECT_EQ(LogSO3(Matrix3d::Identity()), Vector3d::Zero());
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double theta : {1e-9, 0.1, 1.0, 2.5, M_PI - 1e-6}) {
    const Vector3d n = Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Matrix3d R = Eigen::AngleAxisd(theta, n).toRotationMatrix();
    EXPECT_LT((LogSO3(R) - theta * n).norm(), 1e-9 * std::max(1.0, theta)) << theta;
  }
}

// Quaternion helpers: the (w, x, y, z) layout, normalization, and q̇ = ½ q ⊗ [0, ω].
TEST(So3Test, QuaternionHelpers) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  Eigen::VectorXd v(6);
  v << 7.0, 3.0 * q.w(), 3.0 * q.x(), 3.0 * q.y(), 3.0 * q.z(), 7.0;
  EXPECT_LT((RotationFromWxyz(v, 1) - q.toRotationMatrix()).norm(), 1e-15);
  EXPECT_EQ(QuaternionRateWxyz(Eigen::Vector4d(1, 0, 0, 0), Vector3d(1, 2, 3)),
            Eigen::Vector4d(0, 0.5, 1.0, 1.5));
  const Vector3d w(0.4, -1.2, 2.0);
  const Eigen::Quaterniond product = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  const Eigen::Vector4d expected =
      0.5 * Eigen::Vector4d(product.w(), product.x(), product.y(), product.z());
  EXPECT_LT((QuaternionRateWxyz(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), w) - expected).norm(),
            1e-15);
}

// Row-major packing: M(r, c) at offset + 3r + c, and back.
TEST(So3Test, RowMajorRoundTrip) {
  Matrix3d M;
  M << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(11);
  MatrixToRowMajor(M, &v, 2);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(v(2 + i), i + 1.0);
  EXPECT_EQ(MatrixFromRowMajor(v, 2), M);
}

}  // namespace
}  // namespace slung::math
