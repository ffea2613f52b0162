#include "path_following_controller.h"

#include <gtest/gtest.h>

#include "so3.h"

namespace slung::control {

using math::MatrixToRowMajor;
using math::RotationZYX;
using math::SlungLoadMeasurement;
namespace {

// Fixes the controller's measurement inputs from a SlungLoadMeasurement and the estimates.
void FixInputs(const PathFollowingController& c, Context* context, const SlungLoadMeasurement& m,
               const Eigen::Vector3d& dT, const Eigen::Vector3d& dR, const Eigen::VectorXd& dperp) {
  const int n = c.num_quads();
  Eigen::VectorXd R(9), r(2 * n), v(2 * n);
  MatrixToRowMajor(m.R_IP, &R, 0);
  for (int j = 0; j < n; ++j) {
    r.segment<2>(2 * j) = m.cable_tip_I_m[j];
    v.segment<2>(2 * j) = m.cable_tip_velocity_I_mps[j];
  }
  c.GetInputPort("payload_position").FixValue(context, m.p_IP_I_m);
  c.GetInputPort("payload_velocity").FixValue(context, m.v_IP_I_mps);
  c.GetInputPort("payload_rotation").FixValue(context, R);
  c.GetInputPort("payload_angular_velocity").FixValue(context, m.w_IP_P_radps);
  c.GetInputPort("cable_tip").FixValue(context, r);
  c.GetInputPort("cable_tip_velocity").FixValue(context, v);
  c.GetInputPort("delta_T_hat").FixValue(context, dT);
  c.GetInputPort("delta_R_hat").FixValue(context, dR);
  c.GetInputPort("delta_perp_hat").FixValue(context, dperp);
}

void RunUpdate(const PathFollowingController& c, Context* context) {
  DiscreteValues next = context->CopyDiscreteValues();
  c.periodic_events().at(0).update(*context, &next);
  context->SetDiscreteValues(std::move(next));
}

SlungLoadMeasurement Swinging() {
  SlungLoadMeasurement m;
  m.p_IP_I_m = Eigen::Vector3d(20, 3.5, -9.8);
  m.v_IP_I_mps = Eigen::Vector3d(2.5, 0.3, -0.1);
  m.R_IP = RotationZYX(0.05, 0.02, 10.0 * M_PI / 180);
  m.w_IP_P_radps = Eigen::Vector3d(0.1, -0.05, 0.02);
  m.cable_tip_I_m = {{0.1, 0.0}, {-0.05, 0.08}, {0.0, -0.1}};
  m.cable_tip_velocity_I_mps = {{0.2, -0.1}, {0.0, 0.15}, {-0.1, 0.05}};
  return m;
}

// Every output is state-only (no algebraic loop) and the defaults are the hover trim and sample time −1.
TEST(PathFollowingController, OutputsAreStateOnlyWithHoverDefaults) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const PathFollowingController c("controller", d, Section5Path());
  for (int i = 0; i < c.num_output_ports(); ++i) {
    EXPECT_FALSE(c.get_output_port(i).direct_feedthrough()) << c.get_output_port(i).name();
  }
  EXPECT_EQ(c.GetOutputPort("virtual_force").size(), 9);
  EXPECT_EQ(c.GetOutputPort("cable_tip_command").size(), 6);
  EXPECT_EQ(c.GetInputPort("payload_rotation").size(), 9);
  EXPECT_EQ(c.GetInputPort("delta_perp_hat").size(), 9);
  auto context = c.CreateDefaultContext();
  const Eigen::VectorXd f = c.GetOutputPort("virtual_force").Eval(*context);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT((f.segment<3>(3 * j) - Eigen::Vector3d(0, 0, -(1.63 + 1.3 / 3) * 9.81)).norm(), 1e-12);
  }
  EXPECT_EQ(c.GetOutputPort("sampled").Eval(*context)(0), 0.0);
}

// One update stores exactly VirtualControlLaw's f_v, the path errors, and steps the filters by Euler.
TEST(PathFollowingController, UpdateMatchesLawAndStepsFilters) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const PathFollowingController c("controller", d, Section5Path());
  auto context = c.CreateDefaultContext();
  const SlungLoadMeasurement m = Swinging();
  const Eigen::Vector3d dT(0.2, -0.1, 0.7), dR(-0.3, 0.2, 0.1);
  Eigen::VectorXd dperp(9);
  dperp << 0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1;
  FixInputs(c, context.get(), m, dT, dR, dperp);
  context->SetTime(0.37);
  RunUpdate(c, context.get());

  const std::vector<Eigen::Vector3d> perp = {dperp.segment<3>(0), dperp.segment<3>(3),
                                             dperp.segment<3>(6)};
  const PathReference ref = c.path().Evaluate(0, m.p_IP_I_m, m.v_IP_I_mps);
  const VirtualControlResult r = c.law().Calc(m, ref, Eigen::Matrix3d::Identity(),
                                              Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                              dT, dR, perp);
  const Eigen::VectorXd f = c.GetOutputPort("virtual_force").Eval(*context);
  for (int j = 0; j < 3; ++j) EXPECT_LT((f.segment<3>(3 * j) - r.f_v_I_N[j]).norm(), 1e-13);
  EXPECT_LT((c.GetOutputPort("position_error").Eval(*context) - Eigen::Vector3d(0, 0.5, 0.2)).norm(),
            1e-13);
  EXPECT_DOUBLE_EQ(c.GetOutputPort("sample_time").Eval(*context)(0), 0.37);
  EXPECT_EQ(c.GetOutputPort("sampled").Eval(*context)(0), 1.0);
  const PathFollowingController::State& state = c.state(*context);
  EXPECT_LT((state.F1_hat_mps - 0.01 * r.F1_dot).norm(), 1e-15);
  EXPECT_LT((state.F2_hat_per_s - 0.01 * r.F2_dot).norm(), 1e-15);
  EXPECT_GT(r.F1_dot.norm(), 1e-3);  // the swinging cables drive the filter
}

// Crossing x = 85 switches to the arc; filters stay continuous; with
// kPayloadYaw the quad yaw follows ψ_d (90° on L3).
TEST(PathFollowingController, SegmentSwitchAndYawSchedule) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  PathFollowingControllerConfig config;
  config.quad_yaw = PathFollowingControllerConfig::QuadYaw::kPayloadYaw;
  const PathFollowingController c("controller", d, Section5Path(), config);
  auto context = c.CreateDefaultContext();
  SlungLoadMeasurement m = Swinging();
  FixInputs(c, context.get(), m, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
            Eigen::VectorXd::Zero(9));
  RunUpdate(c, context.get());
  Eigen::VectorXd F_before(6);
  F_before << c.state(*context).F1_hat_mps, c.state(*context).F2_hat_per_s;
  m.p_IP_I_m = Eigen::Vector3d(85.2, 3.1, -10);
  FixInputs(c, context.get(), m, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
            Eigen::VectorXd::Zero(9));
  RunUpdate(c, context.get());
  EXPECT_EQ(c.GetOutputPort("segment_index").Eval(*context)(0), 1.0);
  // The stored filter output is the pre-update value: continuous across the switch.
  EXPECT_LT((c.GetOutputPort("filter_state").Eval(*context) - F_before).norm(), 1e-15);
  m.p_IP_I_m = Eigen::Vector3d(105, 84, -10);
  FixInputs(c, context.get(), m, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
            Eigen::VectorXd::Zero(9));
  RunUpdate(c, context.get());
  EXPECT_EQ(c.GetOutputPort("segment_index").Eval(*context)(0), 3.0);
  EXPECT_DOUBLE_EQ(c.GetOutputPort("payload_yaw_command").Eval(*context)(0), M_PI / 2);
  EXPECT_DOUBLE_EQ(c.GetOutputPort("quad_yaw_command").Eval(*context)(2), M_PI / 2);
}

}  // namespace
}  // namespace slung::control
