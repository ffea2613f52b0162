#pragma once

#include <Eigen/Core>

#include "path_following_controller.h"

namespace slung::experiments {

/// The outer loop of the learning environment (slung.env): the paper's
/// PathFollowingController whose command is the paper's plus an action set
/// from outside between updates (residual mode), or the action alone (direct
/// mode). Registered as controller.type = "env-action" (RegisterActionOuterLoop);
/// ClosedLoopSession builds it in place of the configured "path-following".
///
/// The action is a vector of N×3 forces (N, F_I) added to or replacing
/// f_v,j, then, with `yaw`, N quad yaw angles ψ_j (rad). It is held by the
/// system, not the context (set_action between Simulator::AdvanceTo calls):
/// a diagram with this block has one context, its session's.
///
/// Logged beside the contract: `paper_virtual_force` (N×3, N, F_I), the
/// paper's command of the update. The abstract state `sample()` holds what
/// the last update read and computed, for the observation.
class ActionOuterLoop : public control::PathFollowingController {
 public:
  enum class Mode { kResidual, kDirect };
  ActionOuterLoop(plant::SlungLoadDescription model, control::Path path,
                  control::PathFollowingControllerConfig config);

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

  void set_mode(Mode mode, bool yaw);
  Mode mode() const { return mode_; }
  bool yaw() const { return yaw_; }
  /// 3N, or 4N with yaw.
  int action_size() const { return yaw_ ? 4 * num_quads() : 3 * num_quads(); }
  /// Throws std::invalid_argument for a wrong size.
  void set_action(const Eigen::VectorXd& action);
  const Eigen::VectorXd& action() const { return action_; }
  /// The command the loop applies for the paper's command `paper` and the current action.
  Command Applied(const Command& paper) const;

 protected:
  void WriteUpdate(const Context& context, const Command& command, const Report& report,
                   DiscreteValues* next) const override;

 private:
  Mode mode_ = Mode::kResidual;
  bool yaw_ = false;
  Eigen::VectorXd action_;
  AbstractStateIndex<Sample> sample_;
  DiscreteStateIndex paper_force_;
};

/// Registers "env-action" in OuterLoopRegistry::Global() once (thread-safe).
void RegisterActionOuterLoop();

}  // namespace slung::experiments
