#include "action_outer_loop.h"

#include <mutex>
#include <stdexcept>
#include <string>

#include "closed_loop_config.h"
#include "constant_vector_source.h"
#include "outer_loop_registry.h"
#include "slung_load_signals.h"

namespace slung::experiments {

namespace {
// In the observation's order (docs/env.md).
constexpr const char* kMeasurementPorts[] = {"payload_position", "payload_velocity", "payload_rotation",
                                             "payload_angular_velocity", "cable_tip", "cable_tip_velocity"};
}  // namespace

ActionOuterLoop::ActionOuterLoop(plant::SlungLoadDescription model, control::Path path,
                                 control::PathFollowingControllerConfig config, ActionOuterLoopParams params)
    : PathFollowingController("controller", std::move(model), std::move(path), std::move(config)),
      params_(params) {
  const int n = num_quads();
  const std::string use = mode() == Mode::kResidual ? "added to" : "replacing";
  action_force_ = &DeclareInputPort(
      "action_force", {{n, 3}, "N", plant::signals::kInertialFrame, "slung.env action: forces " + use + " f_v,j"});
  if (yaw()) {
    action_yaw_ = &DeclareInputPort("action_yaw", {{n}, "rad", "", "slung.env action: yaw angles " + use + " psi_j"});
  }
  Sample initial;
  initial.measurement = Eigen::VectorXd::Zero(18 + 4 * n);
  initial.paper = Command{std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()), Eigen::VectorXd::Zero(n)};
  sample_ = DeclareAbstractState(initial);
  paper_force_ = DeclareLoggedOutput(
      "paper_virtual_force",
      {{n, 3}, "N", plant::signals::kInertialFrame, "the paper's virtual control force f_v,j (slung.env)"});
}

const InputPort& ActionOuterLoop::action_yaw() const {
  if (action_yaw_ == nullptr) throw std::logic_error("ActionOuterLoop: action_yaw exists only with yaw = true");
  return *action_yaw_;
}

void ActionOuterLoop::FixAction(Context* context, const Eigen::VectorXd& action) const {
  const int n = num_quads();
  if (action.size() != action_size()) {
    throw std::invalid_argument("the action has " + std::to_string(action.size()) + " values; this env takes " +
                                std::to_string(action_size()) + (yaw() ? " (N x 3 forces, then N yaw angles)"
                                                                       : " (N x 3 forces)"));
  }
  action_force_->FixValue(context, action.head(3 * n));
  if (yaw()) action_yaw_->FixValue(context, action.tail(n));
}

Eigen::VectorXd ActionOuterLoop::ReadAction(const Context& context) const {
  const int n = num_quads();
  Eigen::VectorXd action(action_size());
  action.head(3 * n) = action_force_->Eval(context);
  if (yaw()) action.tail(n) = action_yaw_->Eval(context);
  return action;
}

ActionOuterLoop::Command ActionOuterLoop::Applied(const Command& paper, const Eigen::VectorXd& action) const {
  const int n = num_quads();
  const bool residual = mode() == Mode::kResidual;
  Command out = paper;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d a = action.segment<3>(3 * j);
    out.f_v_I_N[j] = residual ? Eigen::Vector3d(paper.f_v_I_N[j] + a) : a;
  }
  if (yaw()) {
    const Eigen::VectorXd a = action.tail(n);
    out.quad_yaw_rad = residual ? Eigen::VectorXd(paper.quad_yaw_rad + a) : a;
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
  PathFollowingController::WriteUpdate(context, Applied(command, ReadAction(context)), report, next);
}

void RegisterActionOuterLoop() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto add = [](const OuterLoopSetup& s, const ActionOuterLoopParams& params,
                  DiagramBuilder* b) -> control::OuterLoop& {
      const ClosedLoopConfig& c = s.closed_loop;
      auto& loop = b->AddSystem<ActionOuterLoop>(c.model, control::Path(c.segments, c.path_options), c.controller,
                                                 params);
      // Zeros unless a session fixes the ports: the paper's loop (residual) or a zero command (direct).
      std::vector<const InputPort*> ports{&loop.action_force()};
      if (params.yaw) ports.push_back(&loop.action_yaw());
      for (const InputPort* port : ports) {
        auto& zero = b->AddSystem<ConstantVectorSource>(port->name() + "_zero", Eigen::VectorXd::Zero(port->size()),
                                                        port->info());
        b->Connect(zero.get_output_port(0), *port);
      }
      return loop;
    };
    OuterLoopRegistry::Global().Register(MakeOuterLoopType<ActionOuterLoopParams>(
        "env-action", "the learning environment's loop (slung.env): the paper's command plus an action", add));
  });
}

}  // namespace slung::experiments
