#pragma once

#include <limits>
#include <map>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "action_outer_loop.h"
#include "closed_loop_experiment.h"
#include "hdf5_file.h"

namespace slung::experiments {

/// The weights of the reward terms (docs/env.md). Each step's reward is
/// −Σ weight × term, the terms taken at the step's end t_{k+1}:
/// `position` ‖e_p‖² (m²), `velocity` ‖e_v‖² (m²/s²), `attitude` ‖e_r‖²,
/// `effort` ‖action‖² (N², rad² for yaw), `slack` the share of slack cables
/// (0..1), `tension` the largest cable tension above `tension_limit_N` (N).
struct RewardWeights {
  double position = 1.0;
  double velocity = 0.1;
  double attitude = 0.1;
  double effort = 0.0;
  double slack = 1.0;
  double tension = 0.0;
  double tension_limit_N = std::numeric_limits<double>::infinity();
};

struct SessionOptions {
  ActionOuterLoop::Mode mode = ActionOuterLoop::Mode::kResidual;
  bool yaw = false;
  RewardWeights reward;
  std::string out;  ///< a run file for the episode ("" for none)
  bool force = false;
  std::string command_line;
};

/// One period's outcome.
struct StepResult {
  /// measurement (18 + 4N), reference position x_p − e_p (3, m, F_I),
  /// reference velocity v_p − e_v (3, m/s, F_I), ψ_d (1, rad), e_p (3, m,
  /// F_I), e_v (3, m/s, F_I), e_r (3, F_P): 34 + 4N values.
  Eigen::VectorXd observation;
  double reward = 0.0;
  std::map<std::string, double> terms;  ///< the reward terms, unweighted
  bool terminated = false;  ///< the run failed (status "failed: …")
  bool truncated = false;   ///< t_final_s reached
  std::string status = "ok";
  double time_s = 0.0;
  int segment_index = 0;
  Eigen::VectorXd paper_command;    ///< the paper's command at time_s (3N [+ N yaw])
  Eigen::VectorXd applied_command;  ///< the command applied over the last period
};

/// One episode of a closed-loop experiment stepped once per outer period:
/// the run of ClosedLoopExperiment::Prepare with the "env-action" outer
/// loop, its monitors, advanced with Simulator::AdvanceToBeforeEvents to the
/// next update time t_k = offset + k T_s, so that the action given to Step
/// is the loop's at t_k. The observation at t_k is the update's own
/// computation, previewed on the pre-update context (the update is a pure
/// function of it). The last step advances to t_final_s with its events.
/// With zero residual actions the run is the configured run, bit for bit.
class ClosedLoopSession {
 public:
  /// Throws std::invalid_argument for a non-closed-loop experiment or a
  /// controller.type other than "path-following".
  ClosedLoopSession(const Experiment& experiment, const toml::table& config, SessionOptions options);
  ~ClosedLoopSession();

  /// The state at the first update (what reset returns).
  const StepResult& last() const { return last_; }
  /// Applies `action` (action_size() values) for one period; after the
  /// episode ended it throws std::logic_error.
  const StepResult& Step(const Eigen::VectorXd& action);
  bool done() const { return last_.terminated || last_.truncated; }
  int observation_size() const { return 34 + 4 * num_quads_; }
  int action_size() const { return loop_->action_size(); }
  int num_quads() const { return num_quads_; }
  double period_s() const { return loop_->period_s(); }
  double t_final_s() const { return run_->scenario.t_final_s; }
  /// The largest hover share (m_j + m_p/N) g of a quad, N: a scale for the action bounds.
  double hover_force_N() const;

 private:
  double UpdateTime(long k) const;
  void Sample(const SimulatorStatus& result, bool updated);
  void Observe(const ActionOuterLoop::Sample& s);
  void Reward(const Eigen::VectorXd& action);
  void Finish();

  const ClosedLoopExperiment* experiment_ = nullptr;
  toml::table config_;
  SessionOptions options_;
  std::shared_ptr<Hdf5File> file_;
  std::unique_ptr<ClosedLoopRun> run_;
  ActionOuterLoop* loop_ = nullptr;
  int num_quads_ = 0;
  long k_ = 0;  ///< the next update's index
  StepResult last_;
  control::OuterLoop::Command paper_;  ///< the paper's command of the last sample
  bool finished_ = false;
};

}  // namespace slung::experiments
