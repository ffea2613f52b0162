#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "attitude_tracker.h"
#include "constant_vector_source.h"
#include "diagram_builder.h"
#include "disturbance_truth.h"
#include "kane_slung_load_model.h"
#include "simbody_slung_load_plant.h"
#include "path_following_controller.h"
#include "simulator.h"
#include "so3.h"
#include "ude_estimator.h"

namespace slung::control {

using math::RotationZYX;
namespace {

// Wires a plant → UdeEstimator → PathFollowingController → AttitudeTracker → plant with
// Table 4's constant disturbances, and returns the diagram plus the systems.
struct Loop {
  std::unique_ptr<Diagram> diagram;
  const plant::SlungLoadPlantBase* plant = nullptr;
  const PathFollowingController* controller = nullptr;
  const estimation::UdeEstimator* estimator = nullptr;
  const estimation::DisturbanceTruth* truth = nullptr;
};

template <typename PlantT>
Loop BuildLoop() {
  const plant::SlungLoadDescription d = plant::Table1Description();
  DiagramBuilder b;
  Loop loop;
  auto& p = b.AddSystem<PlantT>("plant", d);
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
  ConnectCommand(c, t, &b);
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

// Closed loop from the Sec. V initial state (x_p = [5, 5, −3], φ = 10°) along the first line:
// the path error decreases monotonically and the estimate of Δ_T approaches the truth.
// Returns e_p at t_end_s.
template <typename PlantT>
Eigen::Vector3d RunFirstLine(double t_end_s) {
  Loop loop = BuildLoop<PlantT>();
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
  Eigen::Vector3d e_p_vec = Eigen::Vector3d::Constant(NAN);
  for (double t = 2.0; t <= t_end_s; t += 2.0) {
    const SimulatorStatus status = sim.AdvanceTo(t);
    EXPECT_TRUE(status.succeeded()) << status.ToString();
    if (!status.succeeded()) break;
    const Context& cc = sub(*loop.controller);
    e_p_vec = loop.controller->GetOutputPort("position_error").Eval(cc);
    const double e_p = e_p_vec.norm();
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
  return e_p_vec;
}

// On the Kane reduced model, 26 s.
TEST(ClosedLoop, Section5FirstLineConvergesOnKane) { RunFirstLine<plant::KaneSlungLoadModel>(26.0); }

// The Simbody plant (rope cables, taut throughout) gives the same closed-loop path error.
TEST(ClosedLoop, SimbodyAgreesWithKane) {
  const Eigen::Vector3d kane = RunFirstLine<plant::KaneSlungLoadModel>(8.0);
  const Eigen::Vector3d simbody = RunFirstLine<plant::SimbodySlungLoadPlant>(8.0);
  std::printf("e_p at 8 s: Kane [%.6f %.6f %.6f], Simbody [%.6f %.6f %.6f] m\n", kane(0), kane(1),
              kane(2), simbody(0), simbody(1), simbody(2));
  EXPECT_LT((kane - simbody).norm(), 1e-4);
}

}  // namespace
}  // namespace slung::control
