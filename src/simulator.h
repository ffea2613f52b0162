#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "context.h"
#include "simulator_config.h"
#include "system.h"

namespace slung {

namespace sundials {
class OdeIntegrator;
}

/// Result of Simulator::AdvanceTo.
struct SimulatorStatus {
  enum class Outcome { kReachedBoundaryTime, kStopRequested, kFailed };
  Outcome outcome = Outcome::kReachedBoundaryTime;
  double time_s = 0.0;     ///< time reached (the last good time on failure).
  std::string flag_name;   ///< SUNDIALS flag name on integrator failure (e.g. "CV_TOO_MUCH_WORK").
  std::string message;     ///< human-readable reason.
  bool succeeded() const { return outcome == Outcome::kReachedBoundaryTime; }
  /// "ok", "interrupted" or "failed: <flag> at t = <t> s: <message>".
  std::string ToString() const;
};

struct SimulatorStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  /// ERK end-of-step evaluations not made because a restart follows the step
  /// (after a projection, a discrete update or at the boundary time).
  long rhs_evaluations_skipped = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long discrete_updates = 0;   ///< periodic discrete-update events handled.
  long publishes = 0;          ///< periodic publish events handled.
  long witness_triggers = 0;   ///< witness handlers run (roots found and accepted).
  long root_evaluations = 0;
  long projections = 0;
  long integrator_restarts = 0;
  double wall_time_s = 0.0;
};

/// Advances a System's Context in time.
///
/// Between events the continuous state of every leaf is integrated with a
/// SUNDIALS integrator (see SimulatorConfig::integration_scheme). Periodic
/// events fire exactly at t = offset + k·period (the integrator is stopped at
/// each event time with a stop time; times are computed as offset + k·period,
/// never accumulated). At one instant: first all discrete updates (each sees
/// the pre-update context), then all publishes. Witness crossings are located
/// by the integrator's root finding; their handlers run at the root and the
/// integrator restarts. Any discrete update or handler restarts the integrator,
/// since the right-hand side or the state may jump there.
///
/// Constrained leaves (LeafSystem::has_state_projection) are projected: inside
/// CVODE BDF through CVodeSetProjFn; after every step for ARKODE ERK; at every
/// event boundary for CVODE Adams.
///
/// A failure never continues silently: AdvanceTo returns kFailed with the
/// SUNDIALS flag, the time and the reason, and the context holds the last good
/// state. RequestStop() (async-signal-safe flag) ends AdvanceTo at the next
/// step boundary with kStopRequested.
class Simulator {
 public:
  Simulator(const System& system, std::unique_ptr<Context> context,
            SimulatorConfig config = SimulatorConfig{});
  explicit Simulator(const System& system, SimulatorConfig config = SimulatorConfig{});
  ~Simulator();

  const Context& get_context() const { return *context_; }
  /// Mutable access resets the integrator at the next AdvanceTo.
  Context& get_mutable_context();
  const SimulatorConfig& config() const { return config_; }

  /// Advances to `boundary_time_s` (events at exactly that time are processed).
  SimulatorStatus AdvanceTo(double boundary_time_s);
  /// The same, but stops before the events at exactly `boundary_time_s`: the
  /// next AdvanceTo processes them first. A stepping caller (slung.env) sets a
  /// discrete block's command between the sample at t_k and its update there;
  /// the run is the same as one AdvanceTo over the whole span.
  SimulatorStatus AdvanceToBeforeEvents(double boundary_time_s);

  /// Called after every integrator step and event with the context (progress,
  /// monitors). Returning false stops the run with kFailed and the given message
  /// in *reason.
  using Monitor = std::function<bool(const Context&, std::string* reason)>;
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

  /// Ask AdvanceTo to stop at the next step boundary (safe from a signal handler
  /// when `flag` points to a lock-free std::atomic<bool>).
  void set_stop_flag(const std::atomic<bool>* flag) { stop_flag_ = flag; }

  const SimulatorStatistics& statistics() const { return stats_; }

 private:
  struct Impl;

  // The steps of AdvanceTo, named after the contract above (simulator.cc,
  // simulator_steps.cc).
  SimulatorStatus Advance(double boundary_time_s, bool boundary_events);
  /// Collects the leaves, their events and witnesses; schedules the events.
  void CollectLeaves();
  /// Leaf continuous states → the flat vector x, and back (with the time).
  void GatherState();
  void ScatterState(double t, const double* x);
  /// Projects every constrained leaf (and, when non-null, the error estimate).
  bool ProjectAll(Eigen::VectorXd* error);
  /// The integrator's view of the diagram: ẋ, witness guards, projection.
  void BuildProblem();
  void RestartIntegrator();
  /// The earliest scheduled event time (+inf without events).
  double NextEventTime() const;
  /// Everything that happens at an event instant t: projection (CVODE Adams),
  /// the due discrete updates and publishes, then jump crossings.
  void HandleEventsAt(double t);
  void ProcessEvents(double t);
  /// Witness guards of every leaf at the current context.
  std::vector<double> EvalGuards() const;
  /// Runs the handlers of guards that crossed between `before` and now
  /// (except those in `skip`), i.e. across a discontinuity.
  void FireJumpCrossings(const std::vector<double>& before, const std::vector<bool>& skip);
  /// Runs the handlers of the roots the integrator stopped at.
  void HandleRootsFound();
  /// One integrator step towards t_stop; false (with *status) on failure.
  bool IntegrateToNextStop(double t_stop, SimulatorStatus* status);
  /// Whether the integrator is restarted after a step that ends at t, before
  /// the next step (sundials::Problem::restarts_after_step).
  bool RestartsAfterStepAt(double t) const;
  /// Stop flag, finite state, monitor, real-time pacing; false ends the run.
  bool CheckAfterStep(SimulatorStatus* status);
  /// Fills the time and the statistics into a final status.
  SimulatorStatus Finish(SimulatorStatus status);

  const System& system_;
  std::unique_ptr<Context> context_;
  SimulatorConfig config_;
  Monitor monitor_;
  const std::atomic<bool>* stop_flag_ = nullptr;
  SimulatorStatistics stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slung
