#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "outer_loop_test_util.h"

#include "attitude_reference.h"
#include "attitude_tracker.h"
#include "slung_load_description.h"
#include "so3.h"

namespace slung::control {

using math::LogSO3;
using math::RotationZYX;
using math::YawZYX;
namespace {

constexpr double kMaxTilt = 60.0 * M_PI / 180.0;

// Eq. (19): −f R_d e3 reproduces f_v, R_d is a rotation, and its ZYX yaw is ψ.
TEST(AttitudeReference, ReproducesVirtualForceAndYaw) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    // Upward forces tilted less than 55°.
    const Eigen::Vector3d f_v(8 * u(rng), 8 * u(rng), -20.0 - 5 * u(rng));
    if (std::acos(-f_v.z() / f_v.norm()) > 55.0 * M_PI / 180) continue;
    const double psi = M_PI * u(rng);
    const AttitudeReference a = CalcAttitudeReference(f_v, psi, kMaxTilt);
    EXPECT_FALSE(a.tilt_saturated);
    EXPECT_LT((-a.thrust_N * a.R_Ij_d.col(2) - f_v).norm(), 1e-12);
    EXPECT_LT((a.R_Ij_d.transpose() * a.R_Ij_d - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(a.R_Ij_d.determinant(), 1.0, 1e-14);
    EXPECT_NEAR(YawZYX(a.R_Ij_d), psi, 1e-12);
  }
  EXPECT_LT((CalcAttitudeReference({0, 0, -20}, 0.0, kMaxTilt).R_Ij_d -
             Eigen::Matrix3d::Identity()).norm(),
            1e-15);
}

// Beyond the tilt limit n_z is put on the 60° cone in the same azimuth; a downward f_v gives level.
TEST(AttitudeReference, TiltSaturation) {
  const Eigen::Vector3d f_v(10 * std::cos(0.3), 10 * std::sin(0.3), -2.0);  // ≈ 79° tilt
  const AttitudeReference a = CalcAttitudeReference(f_v, 0.2, kMaxTilt);
  EXPECT_TRUE(a.tilt_saturated);
  const Eigen::Vector3d n_z = a.R_Ij_d.col(2);
  EXPECT_NEAR(std::acos(n_z.z()), kMaxTilt, 1e-12);
  EXPECT_NEAR(std::atan2(-n_z.y(), -n_z.x()), 0.3, 1e-12);
  EXPECT_NEAR(a.thrust_N, f_v.norm(), 1e-12);
  const AttitudeReference down = CalcAttitudeReference({0, 0, 5}, 0.0, kMaxTilt);
  EXPECT_TRUE(down.tilt_saturated);
  EXPECT_LT((down.R_Ij_d - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

// With R = R_d and ω = R̃ᵀω_d the torque is the exact feedforward J ω̇_d + ω×Jω.
TEST(AttitudeTracker, PerfectTrackingTorqueIsFeedforward) {
  const Eigen::Matrix3d J = Eigen::Vector3d(0.1, 0.1, 0.2).asDiagonal();
  const Eigen::Matrix3d R = RotationZYX(0.5, 0.1, -0.3);
  const Eigen::Vector3d w(0.4, -0.2, 0.9), w_dot(1.0, 2.0, -0.5);
  Eigen::Vector3d e_r;
  const Eigen::Vector3d tau = AttitudeTracker::CalcTorque(J, 0.5, 2.0, R, w, R, w, w_dot, &e_r);
  EXPECT_LT(e_r.norm(), 1e-15);
  EXPECT_LT((tau - (J * w_dot + w.cross(J * w))).norm(), 1e-14);
}

// Rigid-body attitude state integrated by RK4: J ω̇ + ω×Jω = τ, q̇ = ½ q ⊗ [0, ω].
struct RigidBody {
  Eigen::Quaterniond q;
  Eigen::Vector3d w;
};

RigidBody Derivative(const RigidBody& s, const Eigen::Matrix3d& J, const Eigen::Vector3d& tau) {
  RigidBody d;
  const Eigen::Quaterniond wq(0.0, s.w.x(), s.w.y(), s.w.z());
  d.q.coeffs() = 0.5 * (s.q * wq).coeffs();
  d.w = J.inverse() * (tau - s.w.cross(J * s.w));
  return d;
}

void Rk4Step(RigidBody* s, const Eigen::Matrix3d& J, const Eigen::Vector3d& tau, double h) {
  auto add = [](const RigidBody& a, const RigidBody& d, double k) {
    RigidBody r;
    r.q.coeffs() = a.q.coeffs() + k * d.q.coeffs();
    r.w = a.w + k * d.w;
    return r;
  };
  const RigidBody k1 = Derivative(*s, J, tau);
  const RigidBody k2 = Derivative(add(*s, k1, h / 2), J, tau);
  const RigidBody k3 = Derivative(add(*s, k2, h / 2), J, tau);
  const RigidBody k4 = Derivative(add(*s, k3, h), J, tau);
  s->q.coeffs() += h / 6 * (k1.q.coeffs() + 2 * k2.q.coeffs() + 2 * k3.q.coeffs() + k4.q.coeffs());
  s->w += h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w);
  s->q.normalize();
}

// Runs the tracker's periodic update once at the context's time.
void RunUpdate(const AttitudeTracker& tracker, Context* context) {
  DiscreteValues next = context->CopyDiscreteValues();
  tracker.periodic_events().at(0).update(*context, &next);
  context->SetDiscreteValues(std::move(next));
}

// The tracker (2 ms, torque held) brings three rigid bodies from 150° away to the command (< 1e-6 rad).
TEST(AttitudeTracker, ConvergesFrom150Degrees) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const AttitudeTracker tracker("tracker", d);
  auto context = tracker.CreateDefaultContext();
  const double psi = 0.6;
  const Eigen::Vector3d f_cmd = RotationZYX(0.0, 0.0, 0.0) *
                                Eigen::Vector3d(3.0, -2.0, -20.0);
  Eigen::VectorXd f_v(9), yaw(3);
  for (int j = 0; j < 3; ++j) f_v.segment<3>(3 * j) = f_cmd;
  yaw.setConstant(psi);
  const Eigen::Matrix3d R_d = CalcAttitudeReference(f_cmd, psi, kMaxTilt).R_Ij_d;
  tracker.GetInputPort("virtual_force").FixValue(context.get(), f_v);
  tracker.GetInputPort("quad_yaw_command").FixValue(context.get(), yaw);
  FixReferenceSample(tracker, context.get(), 0.0);
  const Eigen::Vector3d axes[3] = {{1, 0, 0}, {0.3, -1, 0.2}, {0.2, 0.5, 1}};
  std::vector<RigidBody> bodies;
  for (const auto& a : axes) {
    bodies.push_back({Eigen::Quaterniond(R_d * Eigen::AngleAxisd(150.0 * M_PI / 180, a.normalized())),
                      Eigen::Vector3d::Zero()});
  }
  const double period = tracker.config().period_s;
  const int substeps = 8;
  for (int k = 0; k < static_cast<int>(60.0 / period); ++k) {
    context->SetTime(k * period);
    Eigen::VectorXd q(12), w(9);
    for (int j = 0; j < 3; ++j) {
      q.segment<4>(4 * j) << bodies[j].q.w(), bodies[j].q.x(), bodies[j].q.y(), bodies[j].q.z();
      w.segment<3>(3 * j) = bodies[j].w;
    }
    tracker.GetInputPort("quad_quaternion").FixValue(context.get(), q);
    tracker.GetInputPort("quad_angular_velocity").FixValue(context.get(), w);
    RunUpdate(tracker, context.get());
    const Eigen::VectorXd tau = tracker.GetOutputPort("torque").Eval(*context);
    for (int j = 0; j < 3; ++j) {
      for (int s = 0; s < substeps; ++s) {
        Rk4Step(&bodies[j], d.quads[j].inertia_B_kgm2, tau.segment<3>(3 * j), period / substeps);
      }
    }
  }
  for (int j = 0; j < 3; ++j) {
    const double angle = LogSO3(R_d.transpose() * bodies[j].q.toRotationMatrix()).norm();
    std::printf("quad %d: attitude error after 60 s = %.3e rad, |w| = %.3e rad/s\n", j, angle,
                bodies[j].w.norm());
    EXPECT_LT(angle, 1e-6) << "quad " << j;
    EXPECT_LT(bodies[j].w.norm(), 1e-6) << "quad " << j;
  }
  EXPECT_NEAR(tracker.GetOutputPort("thrust").Eval(*context)(0), f_cmd.norm(), 1e-12);
}

// ω_d is differenced at the outer-loop rate and held: a reference yawing at a constant rate
// gives the exact body rate R_d0ᵀ Ω e3 and ω̇_d = 0; samples with time −1 are not counted.
TEST(AttitudeTracker, DesiredRateDifferencedAtOuterRate) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const AttitudeTracker tracker("tracker", d);
  auto context = tracker.CreateDefaultContext();
  const Eigen::Vector3d f0(2.0, 1.0, -20.0);
  const double rate = 0.8, outer = 0.01, inner = tracker.config().period_s;
  Eigen::VectorXd q(12), w = Eigen::VectorXd::Zero(9);
  for (int j = 0; j < 3; ++j) q.segment<4>(4 * j) << 1, 0, 0, 0;
  tracker.GetInputPort("quad_quaternion").FixValue(context.get(), q);
  tracker.GetInputPort("quad_angular_velocity").FixValue(context.get(), w);
  const Eigen::Matrix3d R_d0 = CalcAttitudeReference(f0, 0.0, kMaxTilt).R_Ij_d;
  const Eigen::Vector3d w_exact = R_d0.transpose() * Eigen::Vector3d(0, 0, rate);
  for (int k = 0; k < 50; ++k) {
    const double t = k * inner;
    // Outer loop publishes at 0.01 s multiples, seen one inner tick later; none before that.
    const int sample = (k - 1) / 5;
    const std::optional<double> sample_time = k == 0 ? std::nullopt : std::optional<double>(sample * outer);
    const double psi = k == 0 ? 1.0 : rate * *sample_time;
    Eigen::VectorXd f_v(9), yaw(3);
    for (int j = 0; j < 3; ++j) f_v.segment<3>(3 * j) = RotationZYX(psi, 0, 0) * f0;
    yaw.setConstant(psi);
    context->SetTime(t);
    tracker.GetInputPort("virtual_force").FixValue(context.get(), f_v);
    tracker.GetInputPort("quad_yaw_command").FixValue(context.get(), yaw);
    FixReferenceSample(tracker, context.get(), sample_time);
    RunUpdate(tracker, context.get());
    const Eigen::Vector3d w_d = tracker.GetOutputPort("desired_angular_velocity").Eval(*context).head<3>();
    const AttitudeTracker::Reference& ref = tracker.reference(*context);
    if (sample <= 0 || k == 0) {
      EXPECT_LT(w_d.norm(), 1e-15) << "k = " << k;  // first sample and before: 0
    } else {
      EXPECT_LT((w_d - w_exact).norm(), 1e-10) << "k = " << k;
      if (sample >= 2) {
        EXPECT_LT(ref.quads[0].w_d_dot_radps2.norm(), 1e-8) << "k = " << k;
      }
    }
  }
}

// A 90° yaw step differenced raw gives ω_d = (π/2)/T_s about the body z axis; the optional
// rate limit scales it down to the limit in the same direction.
TEST(AttitudeTracker, DesiredRateLimit) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  for (const double limit : {std::numeric_limits<double>::infinity(), 5.0}) {
    AttitudeTrackerConfig config;
    config.max_desired_rate_radps = limit;
    const AttitudeTracker tracker("tracker", d, config);
    auto context = tracker.CreateDefaultContext();
    Eigen::VectorXd q(12), f_v(9);
    for (int j = 0; j < 3; ++j) {
      q.segment<4>(4 * j) << 1, 0, 0, 0;
      f_v.segment<3>(3 * j) << 0, 0, -20;
    }
    tracker.GetInputPort("virtual_force").FixValue(context.get(), f_v);
    tracker.GetInputPort("quad_quaternion").FixValue(context.get(), q);
    tracker.GetInputPort("quad_angular_velocity").FixValue(context.get(), Eigen::VectorXd::Zero(9));
    for (int k = 0; k < 2; ++k) {
      tracker.GetInputPort("quad_yaw_command")
          .FixValue(context.get(), Eigen::VectorXd::Constant(3, k * M_PI / 2));
      FixReferenceSample(tracker, context.get(), 0.01 * k);
      RunUpdate(tracker, context.get());
    }
    const Eigen::Vector3d w_d =
        tracker.GetOutputPort("desired_angular_velocity").Eval(*context).head<3>();
    const double expected = std::min(limit, M_PI / 2 / 0.01);
    EXPECT_LT((w_d - Eigen::Vector3d(0, 0, expected)).norm(), 1e-9 * expected) << limit;
  }
}

// Thrust above f_max is clipped and flagged.
TEST(AttitudeTracker, ThrustLimit) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  AttitudeTrackerConfig config;
  config.max_thrust_N = 15.0;
  const AttitudeTracker tracker("tracker", d, config);
  auto context = tracker.CreateDefaultContext();
  Eigen::VectorXd f_v(9), q(12);
  f_v << 0, 0, -20, 0, 0, -10, 1, 0, -30;
  for (int j = 0; j < 3; ++j) q.segment<4>(4 * j) << 1, 0, 0, 0;
  tracker.GetInputPort("virtual_force").FixValue(context.get(), f_v);
  tracker.GetInputPort("quad_yaw_command").FixValue(context.get(), Eigen::VectorXd::Zero(3));
  FixReferenceSample(tracker, context.get(), 0.0);
  tracker.GetInputPort("quad_quaternion").FixValue(context.get(), q);
  tracker.GetInputPort("quad_angular_velocity").FixValue(context.get(), Eigen::VectorXd::Zero(9));
  // Before the first update the thrust is the hover share (m_j + m_p/N) g.
  EXPECT_NEAR(tracker.GetOutputPort("thrust").Eval(*context)(0), (1.63 + 1.3 / 3) * 9.81, 1e-12);
  RunUpdate(tracker, context.get());
  const Eigen::VectorXd thrust = tracker.GetOutputPort("thrust").Eval(*context);
  const Eigen::VectorXd flag = tracker.GetOutputPort("thrust_saturated").Eval(*context);
  EXPECT_DOUBLE_EQ(thrust(0), 15.0);
  EXPECT_DOUBLE_EQ(thrust(1), 10.0);
  EXPECT_DOUBLE_EQ(thrust(2), 15.0);
  EXPECT_EQ(flag(0), 1.0);
  EXPECT_EQ(flag(1), 0.0);
}

}  // namespace
}  // namespace slung::control
