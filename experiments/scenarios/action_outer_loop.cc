#include "action_outer_loop.h"

#include <mutex>
#include <stdexcept>
#include <string>

#include "closed_loop_config.h"
#include "outer_loop_registry.h"
#include "slung_load_signals.h"

namespace slung::experiments {

namespace {
// In the observation's order (docs/env.md).
constexpr const char* kMeasurementPorts[] = {"payload_position", "payload_velocity", "payload_rotation",
                                             "payload_angular_velocity", "cable_tip", "cable_tip_velocity"};
}  // namespace

ActionOuterLoop::ActionOuterLoop(plant::SlungLoadDescription model, control::Path path,
                                 control::PathFollowingControllerConfig config)
    : PathFollowingController("controller", std::move(model), std::move(path), std::move(config)),
      action_(Eigen::VectorXd::Zero(3 * num_quads())) {
  const int n = num_quads();
  Sample initial;
  initial.measurement = Eigen::VectorXd::Zero(18 + 4 * n);
  initial.paper = Command{std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()), Eigen::VectorXd::Zero(n)};
  sample_ = DeclareAbstractState(initial);
  paper_force_ = DeclareLoggedOutput(
      "paper_virtual_force",
      {{n, 3}, "N", plant::signals::kInertialFrame, "the paper's virtual control force f_v,j (slung.env)"});
}

void ActionOuterLoop::set_mode(Mode mode, bool yaw) {
  mode_ = mode;
  yaw_ = yaw;
  action_ = Eigen::VectorXd::Zero(action_size());
}

void ActionOuterLoop::set_action(const Eigen::VectorXd& action) {
  if (action.size() != action_size()) {
    throw std::invalid_argument("the action has " + std::to_string(action.size()) + " values; this env takes " +
                                std::to_string(action_size()) + (yaw_ ? " (N x 3 forces, then N yaw angles)"
                                                                      : " (N x 3 forces)"));
  }
  action_ = action;
}

ActionOuterLoop::Command ActionOuterLoop::Applied(const Command& paper) const {
  const int n = num_quads();
  Command out = paper;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d a = action_.segment<3>(3 * j);
    out.f_v_I_N[j] = mode_ == Mode::kResidual ? Eigen::Vector3d(paper.f_v_I_N[j] + a) : a;
  }
  if (yaw_) {
    const Eigen::VectorXd a = action_.tail(n);
    out.quad_yaw_rad = mode_ == Mode::kResidual ? Eigen::VectorXd(paper.quad_yaw_rad + a) : a;
  }
  return out;
}

void ActionOuterLoop::WriteUpdate(const Context& context, const Command& command, const Report& report,
                                  DiscreteValues* next) const {
  Sample& s = next->get_mutable(sample_);
  int offset = 0;
  for (const char* port : kMeasurementPorts) {
    const Eigen::VectorXd& v = GetInputPort(port).Eval(context);
    s.measurement.segment(offset, v.size()) = v;
    offset += static_cast<int>(v.size());
  }
  s.paper = command;
  s.report = report;
  for (int j = 0; j < num_quads(); ++j) (*next)[paper_force_].segment<3>(3 * j) = command.f_v_I_N[j];
  PathFollowingController::WriteUpdate(context, Applied(command), report, next);
}

void RegisterActionOuterLoop() {
  static std::once_flag once;
  std::call_once(once, [] {
    OuterLoopType type;
    type.name = "env-action";
    type.description = "the learning environment's loop (slung.env): the paper's command plus an action";
    type.read = [](const ConfigReader&) { return std::any(); };
    type.add = [](const OuterLoopSetup& s, const std::any&, DiagramBuilder* b) -> control::OuterLoop& {
      const ClosedLoopConfig& c = s.closed_loop;
      return b->AddSystem<ActionOuterLoop>(c.model, control::Path(c.segments, c.path_options), c.controller);
    };
    OuterLoopRegistry::Global().Register(std::move(type));
  });
}

}  // namespace slung::experiments
