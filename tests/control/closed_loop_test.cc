#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "attitude_tracker.h"
#include "constant_vector_source.h"
#include "diagram_builder.h"
#include "disturbance_truth.h"
#include "kane_slung_load_model.h"
#include "path_following_controller.h"
#include "simulator.h"
#include "so3.h"
#include "ude_estimator.h"

namespace slung::control {
namespace {

// Wires Kane plant → UdeEstimator → PathFollowingController → AttitudeTracker → plant with
// Table 4's constant disturbances, and returns the diagram plus the systems.
struct Loop {
  std::unique_ptr<Diagram> diagram;
  const plant::KaneSlungLoadModel* plant = nullptr;
  const PathFollowingController* controller = nullptr;
  const estimation::UdeEstimator* estimator = nullptr;
  const estimation::DisturbanceTruth* truth = nullptr;
};

Loop BuildLoop() {
  const plant::SlungLoadDescription d = plant::Table1Description();
  DiagramBuilder b;
  Loop loop;
  auto& p = b.AddSystem<plant::KaneSlungLoadModel>("plant", d);
  auto& e = b.AddSystem<estimation::UdeEstimator>("estimator", d);
  auto& c = b.AddSystem<PathFollowingController>("controller", d, Section5Path());
  auto& t = b.AddSystem<AttitudeTracker>("tracker", d);
  auto& truth = b.AddSystem<estimation::DisturbanceTruth>("truth", d);
  Eigen::VectorXd dq(9);
  dq << 0.1, 0.2, 0.3, -0.1, -0.1, 0.25, -0.3, 0.3, -0.15;
  auto& ft = b.AddSystem<ConstantVectorSource>("delta_t", Eigen::Vector3d(0.2, -0.1, 0.3));
  auto& fr = b.AddSystem<ConstantVectorSource>("delta_r", Eigen::Vector3d(-0.3, 0.25, 0.2));
  auto& fq = b.AddSystem<ConstantVectorSource>("delta_q", dq);
  for (auto* s : std::vector<const System*>{&p, &truth}) {
    b.Connect(ft.GetOutputPort("y"), s->GetInputPort("disturbance_payload_force"));
    b.Connect(fr.GetOutputPort("y"), s->GetInputPort("disturbance_payload_torque"));
    b.Connect(fq.GetOutputPort("y"), s->GetInputPort("disturbance_quad_force"));
  }
  for (const char* name : {"payload_velocity", "payload_rotation", "payload_angular_velocity",
                           "cable_tip", "cable_tip_velocity", "quad_quaternion"}) {
    b.Connect(p.GetOutputPort(name), e.GetInputPort(name));
  }
  b.Connect(t.GetOutputPort("thrust"), e.GetInputPort("thrust"));
  for (const char* name : {"payload_position", "payload_velocity", "payload_rotation",
                           "payload_angular_velocity", "cable_tip", "cable_tip_velocity"}) {
    b.Connect(p.GetOutputPort(name), c.GetInputPort(name));
  }
  for (const char* name : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
    b.Connect(e.GetOutputPort(name), c.GetInputPort(name));
  }
  b.Connect(c.GetOutputPort("virtual_force"), t.GetInputPort("virtual_force"));
  b.Connect(c.GetOutputPort("quad_yaw_command"), t.GetInputPort("quad_yaw_command"));
  b.Connect(c.GetOutputPort("sample_time"), t.GetInputPort("reference_sample_time"));
  b.Connect(p.GetOutputPort("quad_quaternion"), t.GetInputPort("quad_quaternion"));
  b.Connect(p.GetOutputPort("quad_angular_velocity"), t.GetInputPort("quad_angular_velocity"));
  b.Connect(t.GetOutputPort("thrust"), p.GetInputPort("thrust"));
  b.Connect(t.GetOutputPort("torque"), p.GetInputPort("torque"));
  b.Connect(p.GetOutputPort("payload_rotation"), truth.GetInputPort("payload_rotation"));
  b.Connect(p.GetOutputPort("cable_tip"), truth.GetInputPort("cable_tip"));
  loop.plant = &p;
  loop.controller = &c;
  loop.estimator = &e;
  loop.truth = &truth;
  loop.diagram = b.Build("closed_loop");
  return loop;
}

// Closed loop on the Kane model from the Sec. V initial state (x_p = [5, 5, −3], φ = 10°):
// the payload reaches the first line and the estimates approach the truth.
TEST(ClosedLoopKane, Section5FirstLineConverges) {
  Loop loop = BuildLoop();
  auto context = loop.diagram->CreateDefaultContext();
  plant::SlungLoadState s = plant::SlungLoadState::AtRest(3);
  s.p_IP_I_m = Eigen::Vector3d(5, 5, -3);
  s.q_IP = Eigen::Quaterniond(RotationZYX(0, 0, 10.0 * M_PI / 180));
  loop.plant->SetState(&loop.diagram->GetMutableSubsystemContext(*loop.plant, context.get()), s);
  SimulatorConfig config;
  config.max_step_size = 1e-3;
  Simulator sim(*loop.diagram, std::move(context), config);
  const Context& root = sim.get_context();
  auto sub = [&](const System& sys) -> const Context& {
    return loop.diagram->GetSubsystemContext(sys, root);
  };
  double last_e_p = INFINITY, e_T_12 = 0.0;
  for (double t = 2.0; t <= 26.0; t += 2.0) {
    const SimulatorStatus status = sim.AdvanceTo(t);
    ASSERT_TRUE(status.succeeded()) << status.ToString();
    const Context& cc = sub(*loop.controller);
    const double e_p = loop.controller->GetOutputPort("position_error").Eval(cc).norm();
    const double e_v = loop.controller->GetOutputPort("velocity_error").Eval(cc).norm();
    const double e_r = loop.controller->GetOutputPort("attitude_error").Eval(cc).norm();
    const double e_T = (loop.estimator->GetOutputPort("delta_T_hat").Eval(sub(*loop.estimator)) -
                        loop.truth->GetOutputPort("delta_T_true").Eval(sub(*loop.truth)))
                           .norm();
    std::printf("t = %4.1f s: |e_p| = %.4f m, |e_v| = %.4f m/s, |e_r| = %.4f, |dT_hat - dT| = %.4f N\n",
                t, e_p, e_v, e_r, e_T);
    EXPECT_LT(e_p, last_e_p) << "t = " << t;
    last_e_p = e_p;
    if (t == 12.0) e_T_12 = e_T;
    if (t == 26.0) {
      EXPECT_LT(e_p, 0.05);
      EXPECT_LT(e_v, 0.01);
      EXPECT_LT(e_r, 0.08);
      EXPECT_LT(e_T, 0.5 * e_T_12);
    }
  }
}

}  // namespace
}  // namespace slung::control
