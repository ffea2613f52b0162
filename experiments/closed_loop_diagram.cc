#include "closed_loop_diagram.h"

#include <vector>

#include "continuous_attitude_tracker.h"
#include "diagram_builder.h"
#include "hdf5_logger_builder.h"
#include "px4_attitude_controller.h"

namespace slung::experiments {

namespace {
void LogAll(const System& system, double period_s, Hdf5LoggerBuilder* logs) {
  for (int i = 0; i < system.num_output_ports(); ++i) logs->Log(system.get_output_port(i), period_s);
}

// The hover share (m_j + m_p/N) g of each quad: the actuators' initial thrust.
std::vector<double> HoverThrust(const plant::SlungLoadDescription& d) {
  std::vector<double> f;
  for (const auto& q : d.quads) f.push_back((q.mass_kg + d.payload_mass_kg / d.num_quads()) * d.gravity_mps2);
  return f;
}
}  // namespace

ClosedLoopDiagram BuildClosedLoopDiagram(const ScenarioConfig& scenario,
                                         const ClosedLoopConfig& closed_loop,
                                         std::shared_ptr<Hdf5File> file) {
  DiagramBuilder builder;
  std::unique_ptr<Hdf5LoggerBuilder> logs;
  if (file) {
    logs = std::make_unique<Hdf5LoggerBuilder>(file);
    logs->set_selection(scenario.log);
  }
  const LabConfig& lab = closed_loop.lab;
  const SlungLoadParts parts = AddSlungLoadParts(WithLabAttachment(scenario, lab), &builder, logs.get());
  ClosedLoopDiagram out;
  out.plant = parts.plant;
  auto& plant = *parts.plant;
  const int n = scenario.description.num_quads();

  control::Path path(closed_loop.segments, closed_loop.path_options);
  auto& estimator =
      builder.AddSystem<estimation::UdeEstimator>("estimator", closed_loop.model, closed_loop.estimator);
  auto& controller = builder.AddSystem<control::PathFollowingController>(
      "controller", closed_loop.model, path, closed_loop.controller);
  LeafSystem* inner = nullptr;
  double inner_period_s = closed_loop.attitude.period_s;
  if (lab.px4) {
    inner = &builder.AddSystem<control::Px4AttitudeController>("px4_attitude", closed_loop.model,
                                                              lab.px4_config);
    inner_period_s = lab.px4_config.period_s;
  } else if (closed_loop.continuous_attitude) {
    control::AttitudeTrackerConfig continuous = closed_loop.attitude;
    continuous.period_s = closed_loop.controller.period_s;  // the reference's update
    continuous.offset_s = closed_loop.controller.offset_s;
    inner = &builder.AddSystem<control::ContinuousAttitudeTracker>("attitude_tracker",
                                                                   closed_loop.model, continuous);
    inner_period_s = continuous.period_s;
  } else {
    inner = &builder.AddSystem<control::AttitudeTracker>("attitude_tracker", closed_loop.model,
                                                         closed_loop.attitude);
  }
  auto& tracker = *inner;
  auto& truth = builder.AddSystem<estimation::DisturbanceTruth>("disturbance_truth", scenario.description);
  out.controller = &controller;
  out.tracker = &tracker;
  out.estimator = &estimator;
  out.truth = &truth;

  const System* mocap = nullptr;
  const System* imu = nullptr;
  if (lab.mocap) mocap = &builder.AddSystem<plant::sensors::MotionCapture>("mocap", n, lab.mocap_config);
  if (lab.imu) imu = &builder.AddSystem<plant::sensors::Imu>("imu", n, lab.imu_config);
  const System* actuators = nullptr;
  if (lab.actuators) {
    actuators = &builder.AddSystem<plant::actuators::RotorActuators>(
        "actuators", n, lab.actuators_config, HoverThrust(scenario.description));
  }

  // Every input named like a plant output is fed by the first listed sensor
  // that measures it, else by the plant itself.
  auto feed = [&](const System& block, std::vector<const System*> sensors) {
    for (int i = 0; i < block.num_input_ports(); ++i) {
      const InputPort& in = block.get_input_port(i);
      const System* source = &plant;
      for (const System* s : sensors) {
        if (s && s->HasOutputPort(in.name())) {
          source = s;
          break;
        }
      }
      if (source->HasOutputPort(in.name())) builder.Connect(source->GetOutputPort(in.name()), in);
    }
  };
  if (mocap) feed(*mocap, {});
  if (imu) feed(*imu, {});
  feed(estimator, {mocap, imu});
  feed(controller, {mocap});
  feed(tracker, {imu});
  for (const char* port : {"payload_rotation", "cable_tip"}) {
    builder.Connect(plant.GetOutputPort(port), truth.GetInputPort(port));
  }
  builder.Connect(parts.disturbance->GetOutputPort("payload_force"),
                  truth.GetInputPort("disturbance_payload_force"));
  builder.Connect(parts.disturbance->GetOutputPort("payload_torque"),
                  truth.GetInputPort("disturbance_payload_torque"));
  builder.Connect(parts.disturbance->GetOutputPort("quad_force"),
                  truth.GetInputPort("disturbance_quad_force"));

  builder.Connect(tracker.GetOutputPort("thrust"), estimator.GetInputPort("thrust"));
  for (const char* port : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
    builder.Connect(estimator.GetOutputPort(port), controller.GetInputPort(port));
  }
  for (const char* port : {"virtual_force", "quad_yaw_command"}) {
    builder.Connect(controller.GetOutputPort(port), tracker.GetInputPort(port));
  }
  builder.Connect(controller.GetOutputPort("sample_time"), tracker.GetInputPort("reference_sample_time"));
  if (actuators) {
    builder.Connect(tracker.GetOutputPort("thrust"), actuators->GetInputPort("thrust_command"));
    builder.Connect(tracker.GetOutputPort("torque"), actuators->GetInputPort("torque_command"));
    builder.Connect(actuators->GetOutputPort("thrust"), plant.GetInputPort("thrust"));
    builder.Connect(actuators->GetOutputPort("torque"), plant.GetInputPort("torque"));
  } else {
    builder.Connect(tracker.GetOutputPort("thrust"), plant.GetInputPort("thrust"));
    builder.Connect(tracker.GetOutputPort("torque"), plant.GetInputPort("torque"));
  }

  const double tc0 = closed_loop.controller.period_s;
  const std::pair<const char*, const char*> controller_metrics[] = {
      {"segment_index", "segment"}, {"position_error", "path_error"},
      {"attitude_error", "attitude_error"}, {"payload_yaw_command", "payload_yaw_command"}};
  for (const auto& [port, name] : controller_metrics) {
    out.metrics.Add(name, controller.GetOutputPort(port), tc0, &builder);
  }
  out.metrics.Add("torque", tracker.GetOutputPort("torque"), tc0, &builder);
  for (const char* port : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
    out.metrics.Add(port, estimator.GetOutputPort(port), closed_loop.estimator.period_s, &builder);
  }
  for (const char* port : {"delta_T_true", "delta_R_true", "delta_perp_true"}) {
    out.metrics.Add(port, truth.GetOutputPort(port), closed_loop.estimator.period_s, &builder);
  }
  for (const char* port : {"cable_tension", "cable_tip", "payload_euler_deg"}) {
    out.metrics.Add(port, plant.GetOutputPort(port), scenario.log_period_s, &builder);
  }
  for (const char* port : {"tilt_saturated", "thrust_saturated"}) {
    out.metrics.Add(port, tracker.GetOutputPort(port), closed_loop.attitude.period_s, &builder);
  }

  if (logs) {
    const double tc = closed_loop.controller.period_s;
    const std::pair<const char*, const char*> controller_logs[] = {
        {"segment_index", "segment"},        {"position_error", "path_error"},
        {"velocity_error", "velocity_error"}, {"attitude_error", "attitude_error"},
        {"virtual_force", "virtual_force"},   {"payload_yaw_command", "payload_yaw_command"},
        {"equilibrium_lift", "equilibrium_lift"}, {"cable_tip_command", "cable_tip_command"},
        {"filter_state", "filter_state"}};
    for (const auto& [port, name] : controller_logs) {
      logs->Log(controller.GetOutputPort(port), tc, "controller", name);
    }
    logs->Log(tracker.GetOutputPort("thrust"), tc, "controller", "lift");
    logs->Log(tracker.GetOutputPort("torque"), tc, "controller", "torque");
    LogAll(tracker, inner_period_s, logs.get());
    if (mocap) LogAll(*mocap, lab.mocap_config.period_s, logs.get());
    if (imu) LogAll(*imu, lab.imu_config.period_s, logs.get());
    if (actuators) LogAll(*actuators, inner_period_s, logs.get());
    const double te = closed_loop.estimator.period_s;
    for (const char* port : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
      logs->Log(estimator.GetOutputPort(port), te, "estimator", port);
    }
    for (const char* port : {"delta_T_true", "delta_R_true", "delta_perp_true"}) {
      logs->Log(truth.GetOutputPort(port), te, "estimator", port);
    }
    logs->AddTo(&builder);
  }
  out.diagram = builder.Build("closed_loop");
  return out;
}

}  // namespace slung::experiments
