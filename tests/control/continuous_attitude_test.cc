#include <gtest/gtest.h>

#include "outer_loop_test_util.h"

#include "attitude_reference.h"
#include "attitude_tracker.h"
#include "continuous_attitude_tracker.h"
#include "slung_load_description.h"
#include "so3.h"

namespace slung::control {
namespace {

struct Sample {
  Eigen::VectorXd f_v, yaw;
  std::optional<double> time_s;
};

// Outer-loop samples: a virtual force that tilts and yaws (yaw step at k = 3).
Sample OuterSample(int k) {
  Sample s{Eigen::VectorXd(9), Eigen::VectorXd(3), k < 0 ? std::nullopt : std::optional<double>(0.01 * k)};
  for (int j = 0; j < 3; ++j) {
    const double psi = 0.3 * k + (k >= 3 ? 1.2 : 0.0) + 0.1 * j;
    s.f_v.segment<3>(3 * j) = Eigen::Vector3d(2.0 + 0.4 * k, -1.0 + 0.2 * j, -20.0 - k);
    s.yaw(j) = psi;
  }
  return s;
}

template <typename Tracker>
void Fix(const Tracker& tracker, Context* c, const Sample& s, const Eigen::VectorXd& q,
         const Eigen::VectorXd& w) {
  tracker.GetInputPort("virtual_force").FixValue(c, s.f_v);
  tracker.GetInputPort("quad_yaw_command").FixValue(c, s.yaw);
  FixReferenceSample(tracker, c, s.time_s);
  tracker.GetInputPort("quad_quaternion").FixValue(c, q);
  tracker.GetInputPort("quad_angular_velocity").FixValue(c, w);
}

template <typename Tracker>
void RunUpdate(const Tracker& tracker, Context* context) {
  DiscreteValues next = context->CopyDiscreteValues();
  tracker.periodic_events().at(0).update(*context, &next);
  context->SetDiscreteValues(std::move(next));
}

// At each outer sample the continuous block's reference (R_d, ω_d, ω̇_d) and
// law equal the sampled tracker's for the same inputs, including the first
// sample, a yaw step and the rate limit; between samples its torque follows
// the quadrotor state while the reference holds.
TEST(ContinuousAttitudeTracker, MatchesTheSampledTrackerAtEachOuterSample) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  AttitudeTrackerConfig config;
  config.max_desired_rate_radps = 20.0;
  const AttitudeTracker sampled("sampled", d, config);
  config.period_s = 0.01;
  const ContinuousAttitudeTracker continuous("continuous", d, config);
  auto sc = sampled.CreateDefaultContext();
  auto cc = continuous.CreateDefaultContext();
  Eigen::VectorXd q(12), w(9);
  for (int k = -1; k < 7; ++k) {
    for (int j = 0; j < 3; ++j) {
      const Eigen::Quaterniond r(Eigen::AngleAxisd(0.2 * k + 0.1 * j, Eigen::Vector3d(1, 0.5 * j, 0.3).normalized()));
      q.segment<4>(4 * j) << r.w(), r.x(), r.y(), r.z();
      w.segment<3>(3 * j) = Eigen::Vector3d(0.1 * k, -0.2, 0.05 * j);
    }
    const double t = 0.01 * std::max(k, 0);
    sc->SetTime(t);
    Fix(sampled, sc.get(), OuterSample(k), q, w);
    RunUpdate(sampled, sc.get());
    // The continuous block's update at t sees the sample held before t.
    cc->SetTime(t);
    Fix(continuous, cc.get(), OuterSample(k - 1), q, w);
    RunUpdate(continuous, cc.get());
    Fix(continuous, cc.get(), OuterSample(k), q, w);
    for (const char* port : {"thrust", "torque", "attitude_error", "desired_angular_velocity",
                             "desired_attitude", "tilt_saturated", "thrust_saturated"}) {
      const Eigen::VectorXd a = sampled.GetOutputPort(port).Eval(*sc);
      const Eigen::VectorXd b = continuous.GetOutputPort(port).Eval(*cc);
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12) << port << " at k = " << k;
    }
  }
  // Between samples: same reference, torque of the current state (Eq. 20).
  const Eigen::Matrix3d R_d = math::MatrixFromRowMajor(continuous.GetOutputPort("desired_attitude").Eval(*cc), 0);
  const Eigen::Vector3d w_d = continuous.GetOutputPort("desired_angular_velocity").Eval(*cc).head<3>();
  const Eigen::Vector3d w_d_dot = sampled.reference(*sc).quads[0].w_d_dot_radps2;
  q.head<4>() << 1.0, 0.0, 0.0, 0.0;
  w.head<3>() << 0.5, 0.0, -0.5;
  continuous.GetInputPort("quad_quaternion").FixValue(cc.get(), q);
  continuous.GetInputPort("quad_angular_velocity").FixValue(cc.get(), w);
  const Eigen::Vector3d expected = AttitudeTracker::CalcTorque(
      d.quads[0].inertia_B_kgm2, config.b_r, config.b_omega, Eigen::Matrix3d::Identity(),
      w.head<3>(), R_d, w_d, w_d_dot);
  EXPECT_LT((continuous.GetOutputPort("torque").Eval(*cc).head<3>() - expected).norm(), 1e-12);
}

TEST(ContinuousAttitudeTracker, RefusesWhatTheSampledTrackerRefuses) {
  AttitudeTrackerConfig config;
  config.b_r = -1.0;
  try {
    ContinuousAttitudeTracker("continuous", plant::Table1Description(), config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "AttitudeTracker: b_r = -1 N*m; it must be finite and > 0");
  }
}

}  // namespace
}  // namespace slung::control
