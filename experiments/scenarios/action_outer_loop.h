#pragma once

#include <Eigen/Core>

#include "name_value.h"
#include "path_following_controller.h"

namespace slung::experiments {

/// `[controller.env-action]`: how the learning environment's action enters.
struct ActionOuterLoopParams {
  /// "residual": the action is added to the paper's command (residual
  /// learning); "direct": the action is the command.
  enum class Mode { kResidual, kDirect };
  Mode mode = Mode::kResidual;
  /// The action also carries the N quad yaw angles ψ_j (rad).
  bool yaw = false;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Choice<Mode>("mode", &mode, {{"residual", Mode::kResidual}, {"direct", Mode::kDirect}}));
    a->Visit(schema::Field("yaw", &yaw));
  }
};

/// The outer loop of the learning environment (slung.env): the paper's
/// PathFollowingController whose command at each update is the paper's
/// plus the action on its input ports (residual mode), or the action alone
/// (direct mode). Registered as controller.type = "env-action"
/// (RegisterActionOuterLoop); ClosedLoopSession builds it in place of the
/// configured "path-following".
///
/// Input ports, read at each update only:
/// - `action_force` (N×3, N, F_I): added to or replacing f_v,j;
/// - `action_yaw` (N, rad), with `yaw`: added to or replacing ψ_j.
/// The registered type feeds them zeros, so `slung run` with this type flies
/// the paper's loop (residual) or a zero command (direct). A session fixes
/// their values in its context before each update; a fixed value takes
/// precedence over the connection.
///
/// Logged beside the contract: `paper_virtual_force` (N×3, N, F_I), the
/// paper's command of the update. The abstract state `sample()` holds what
/// the last update read and computed, for the observation.
class ActionOuterLoop : public control::PathFollowingController {
 public:
  using Mode = ActionOuterLoopParams::Mode;
  ActionOuterLoop(plant::SlungLoadDescription model, control::Path path,
                  control::PathFollowingControllerConfig config, ActionOuterLoopParams params);

  /// What one update read (the measurement on its inputs: payload_position,
  /// payload_velocity, payload_rotation, payload_angular_velocity, cable_tip,
  /// cable_tip_velocity, concatenated: 18 + 4N values) and computed.
  struct Sample {
    Eigen::VectorXd measurement;
    Command paper;
    Report report;
  };
  const Sample& sample(const Context& context) const { return context.get_abstract_state(sample_); }
  AbstractStateIndex<Sample> sample_index() const { return sample_; }

  Mode mode() const { return params_.mode; }
  bool yaw() const { return params_.yaw; }
  /// 3N, or 4N with yaw: `action_force` row by row, then `action_yaw`.
  int action_size() const { return yaw() ? 4 * num_quads() : 3 * num_quads(); }
  const InputPort& action_force() const { return *action_force_; }
  /// Only with yaw(); throws std::logic_error otherwise.
  const InputPort& action_yaw() const;
  /// Fixes the action ports in `context` (this system's) to `action`.
  /// Throws std::invalid_argument for a wrong size.
  void FixAction(Context* context, const Eigen::VectorXd& action) const;
  /// The command the loop applies for the paper's command `paper` and the
  /// action `action` (action_size() values).
  Command Applied(const Command& paper, const Eigen::VectorXd& action) const;

 protected:
  void WriteUpdate(const Context& context, const Command& command, const Report& report,
                   DiscreteValues* next) const override;

 private:
  Eigen::VectorXd ReadAction(const Context& context) const;

  ActionOuterLoopParams params_;
  const InputPort* action_force_ = nullptr;
  const InputPort* action_yaw_ = nullptr;
  AbstractStateIndex<Sample> sample_;
  DiscreteStateIndex paper_force_;
};

/// Registers "env-action" in OuterLoopRegistry::Global() once (thread-safe).
void RegisterActionOuterLoop();

}  // namespace slung::experiments
