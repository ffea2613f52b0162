#include "closed_loop_diagram.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "diagram_builder.h"
#include "hdf5_logger_builder.h"
#include "outer_loop_registry.h"
#include "continuous_attitude_tracker.h"
#include "px4_attitude_controller.h"
#include "text_format.h"

namespace slung::experiments {

namespace {
void LogAll(const System& system, double period_s, Hdf5LoggerBuilder* logs) {
  for (int i = 0; i < system.num_output_ports(); ++i) logs->Log(system.get_output_port(i), period_s);
}

// The hover share (m_j + m_p/N) g of each quad: the actuators' initial thrust.
std::vector<double> HoverThrust(const plant::SlungLoadDescription& d) {
  std::vector<double> f;
  for (int j = 0; j < d.num_quads(); ++j) f.push_back(d.HoverThrust(j));
  return f;
}

// The closed loop's blocks beside the plant; the lab's are null when off.
struct Blocks {
  control::OuterLoop* controller = nullptr;
  LeafSystem* tracker = nullptr;  ///< AttitudeTracker or Px4AttitudeController.
  double inner_period_s = 0.0;
  estimation::UdeEstimator* estimator = nullptr;
  estimation::DisturbanceTruth* truth = nullptr;
  const System* mocap = nullptr;
  const System* imu = nullptr;
  const System* actuators = nullptr;
};

// The outer loop of `controller.type`, checked against the contract the rest
// of the loop relies on.
control::OuterLoop& AddOuterLoop(const ScenarioConfig& scenario, const ClosedLoopConfig& closed_loop,
                                 DiagramBuilder* builder) {
  const auto type = OuterLoopRegistry::Global().Find(closed_loop.controller_type);
  if (!type) {
    throw std::invalid_argument("controller.type = \"" + closed_loop.controller_type +
                                "\" is not an outer-loop type of this program; use one of: " +
                                OuterLoopRegistry::Global().Names());
  }
  control::OuterLoop& loop = type->add(OuterLoopSetup{scenario, closed_loop}, closed_loop.controller_params, builder);
  const std::string who = "outer-loop type \"" + type->name + "\"";
  if (loop.name() != "controller") {
    throw std::logic_error(who + " named its block \"" + loop.name() + "\"; it must be \"controller\"");
  }
  if (loop.num_quads() != scenario.description.num_quads() || loop.period_s() != closed_loop.controller.period_s) {
    throw std::logic_error(who + " built a loop for " + std::to_string(loop.num_quads()) + " quadrotors at " +
                           FormatNumber(loop.period_s()) + " s; the run has " +
                           std::to_string(scenario.description.num_quads()) + " at controller.period_s = " +
                           FormatNumber(closed_loop.controller.period_s) + " s");
  }
  return loop;
}

Blocks AddBlocks(const ScenarioConfig& scenario, const ClosedLoopConfig& closed_loop,
                 DiagramBuilder* builder) {
  const LabConfig& lab = closed_loop.lab;
  const int n = scenario.description.num_quads();
  Blocks b;
  b.estimator =
      &builder->AddSystem<estimation::UdeEstimator>("estimator", closed_loop.model, closed_loop.estimator);
  b.controller = &AddOuterLoop(scenario, closed_loop, builder);
  b.inner_period_s = closed_loop.attitude.period_s;
  if (lab.px4) {
    b.tracker = &builder->AddSystem<control::Px4AttitudeController>("px4_attitude", closed_loop.model,
                                                                   lab.px4_config);
    b.inner_period_s = lab.px4_config.period_s;
  } else if (closed_loop.continuous_attitude) {
    control::AttitudeTrackerConfig continuous = closed_loop.attitude;
    continuous.period_s = closed_loop.controller.period_s;  // the reference's update
    continuous.offset_s = closed_loop.controller.offset_s;
    b.tracker = &builder->AddSystem<control::ContinuousAttitudeTracker>("attitude_tracker",
                                                                       closed_loop.model, continuous);
    b.inner_period_s = continuous.period_s;
  } else {
    b.tracker = &builder->AddSystem<control::AttitudeTracker>("attitude_tracker", closed_loop.model,
                                                              closed_loop.attitude);
  }
  b.truth = &builder->AddSystem<estimation::DisturbanceTruth>("disturbance_truth", scenario.description);
  if (lab.mocap) b.mocap = &builder->AddSystem<plant::sensors::MotionCapture>("mocap", n, lab.mocap_config);
  if (lab.imu) b.imu = &builder->AddSystem<plant::sensors::Imu>("imu", n, lab.imu_config);
  if (lab.actuators) {
    b.actuators = &builder->AddSystem<plant::actuators::RotorActuators>(
        "actuators", n, lab.actuators_config, HoverThrust(scenario.description));
  }
  return b;
}

void Connect(const SlungLoadParts& parts, const Blocks& b, DiagramBuilder* builder) {
  const System& plant = *parts.plant;
  auto& estimator = *b.estimator;
  auto& controller = *b.controller;
  auto& tracker = *b.tracker;
  auto& truth = *b.truth;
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
      if (source->HasOutputPort(in.name())) builder->Connect(source->GetOutputPort(in.name()), in);
    }
  };
  if (b.mocap) feed(*b.mocap, {});
  if (b.imu) feed(*b.imu, {});
  feed(estimator, {b.mocap, b.imu});
  feed(controller, {b.mocap});
  feed(tracker, {b.imu});
  for (const char* port : {"payload_rotation", "cable_tip"}) {
    builder->Connect(plant.GetOutputPort(port), truth.GetInputPort(port));
  }
  for (const char* port : {"payload_force", "payload_torque", "quad_force"}) {
    builder->Connect(parts.disturbance->GetOutputPort(port),
                     truth.GetInputPort(std::string("disturbance_") + port));
  }
  builder->Connect(tracker.GetOutputPort("thrust"), estimator.GetInputPort("thrust"));
  for (const char* port : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
    if (controller.HasInputPort(port)) builder->Connect(estimator.GetOutputPort(port), controller.GetInputPort(port));
  }
  control::ConnectCommand(controller, tracker, builder);
  // The inner loop drives the plant, through the actuator models when on.
  const System& drive = b.actuators ? *b.actuators : tracker;
  if (b.actuators) {
    builder->Connect(tracker.GetOutputPort("thrust"), b.actuators->GetInputPort("thrust_command"));
    builder->Connect(tracker.GetOutputPort("torque"), b.actuators->GetInputPort("torque_command"));
  }
  builder->Connect(drive.GetOutputPort("thrust"), parts.plant->GetInputPort("thrust"));
  builder->Connect(drive.GetOutputPort("torque"), parts.plant->GetInputPort("torque"));
}

// The in-memory recorders of the /summary metrics.
void AddMetrics(const ScenarioConfig& scenario, const ClosedLoopConfig& closed_loop, const System& plant,
                const Blocks& b, DiagramBuilder* builder, MetricSinks* metrics) {
  const double tc = closed_loop.controller.period_s;
  const double te = closed_loop.estimator.period_s;
  for (const char* port : {"segment_index", "position_error", "attitude_error", "payload_yaw_command"}) {
    metrics->Add(port, b.controller->GetOutputPort(port), tc, builder);
  }
  metrics->Add("torque", b.tracker->GetOutputPort("torque"), tc, builder);
  for (const char* port : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
    metrics->Add(port, b.estimator->GetOutputPort(port), te, builder);
  }
  for (const char* port : {"delta_T_true", "delta_R_true", "delta_perp_true"}) {
    metrics->Add(port, b.truth->GetOutputPort(port), te, builder);
  }
  for (const char* port : {"cable_tension", "cable_tip", "payload_euler_deg"}) {
    metrics->Add(port, plant.GetOutputPort(port), scenario.log_period_s, builder);
  }
  for (const char* port : {"tilt_saturated", "thrust_saturated"}) {
    metrics->Add(port, b.tracker->GetOutputPort(port), closed_loop.attitude.period_s, builder);
  }
}

// The HDF5 groups of the closed-loop blocks (each port under its own name).
void AddLogs(const ClosedLoopConfig& closed_loop, const Blocks& b, Hdf5LoggerBuilder* logs) {
  const LabConfig& lab = closed_loop.lab;
  const double tc = closed_loop.controller.period_s;
  for (const std::string& port : b.controller->logged_outputs()) {
    logs->Log(b.controller->GetOutputPort(port), tc, "controller", port);
  }
  // The inner loop's commands sampled at the outer period, next to e_p.
  logs->Log(b.tracker->GetOutputPort("thrust"), tc, "controller", "thrust");
  logs->Log(b.tracker->GetOutputPort("torque"), tc, "controller", "torque");
  LogAll(*b.tracker, b.inner_period_s, logs);
  if (b.mocap) LogAll(*b.mocap, lab.mocap_config.period_s, logs);
  if (b.imu) LogAll(*b.imu, lab.imu_config.period_s, logs);
  if (b.actuators) LogAll(*b.actuators, b.inner_period_s, logs);
  const double te = closed_loop.estimator.period_s;
  for (const char* port : {"delta_T_hat", "delta_R_hat", "delta_perp_hat"}) {
    logs->Log(b.estimator->GetOutputPort(port), te, "estimator", port);
  }
  for (const char* port : {"delta_T_true", "delta_R_true", "delta_perp_true"}) {
    logs->Log(b.truth->GetOutputPort(port), te, "estimator", port);
  }
}
}  // namespace

ClosedLoopDiagram BuildClosedLoopDiagram(const ScenarioConfig& scenario,
                                         const ClosedLoopConfig& closed_loop,
                                         std::shared_ptr<RecordSink> file) {
  DiagramBuilder builder;
  std::unique_ptr<Hdf5LoggerBuilder> logs;
  if (file) {
    logs = std::make_unique<Hdf5LoggerBuilder>(file);
    logs->set_selection(scenario.log);
  }
  const SlungLoadParts parts =
      AddSlungLoadParts(WithLabAttachment(scenario, closed_loop.lab), &builder, logs.get());
  if (file) file->SetAttribute("plant_formulation", parts.formulation);
  const Blocks b = AddBlocks(scenario, closed_loop, &builder);
  Connect(parts, b, &builder);
  ClosedLoopDiagram out;
  out.plant = parts.plant;
  out.controller = b.controller;
  out.tracker = b.tracker;
  out.estimator = b.estimator;
  out.truth = b.truth;
  AddMetrics(scenario, closed_loop, *parts.plant, b, &builder, &out.metrics);
  if (logs) {
    AddLogs(closed_loop, b, logs.get());
    logs->AddTo(&builder);
  }
  out.diagram = builder.Build("closed_loop");
  return out;
}

}  // namespace slung::experiments
