#pragma once

#include <any>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "closed_loop_diagram.h"
#include "closed_loop_metrics.h"
#include "experiment.h"
#include "run_diagnostics.h"
#include "sanity_monitor.h"
#include "simulator.h"

namespace slung::experiments {

/// A closed-loop run built from a validated config and ready to advance: what
/// ClosedLoopExperiment::Run simulates to t_final_s in one go, and what a
/// stepping caller (slung.env's ClosedLoopSession) advances period by period.
struct ClosedLoopRun {
  ScenarioConfig scenario;
  ClosedLoopConfig closed_loop;
  ClosedLoopDiagram loop;
  std::unique_ptr<Simulator> simulator;  ///< at the initial state
  std::unique_ptr<RunDiagnostics> diagnostics;
  std::unique_ptr<SanityMonitor> sanity;
  /// The run's monitors, diagnostics then sanity (Simulator::Monitor).
  bool Check(const Context& context, std::string* reason);
};

/// An experiment that runs the closed loop of closed_loop_diagram.h (plant,
/// disturbances, path-following controller, UDE, attitude tracker): the
/// scenario keys of DefaultScenarioTable plus the controller keys of
/// DefaultClosedLoopTable. Subclasses give the name and the defaults; the
/// validation, the run, the /diag monitors and the /summary metrics of
/// CommonClosedLoopMetrics are shared; ExperimentMetrics adds the
/// experiment's own.
class ClosedLoopExperiment : public Experiment {
 public:
  toml::table OptionalConfig() const final;
  std::vector<std::string> Validate(const toml::table& config) const final;
  int Run(const toml::table& config, RunContext& context) const final;

  /// The run of a validated `config`, logging into `file` (none when null).
  /// `controller_type`, when not empty, replaces controller.type (an outer
  /// loop registered by the caller, with its parameters `controller_params`,
  /// the type's Params; /config keeps the configured type).
  std::unique_ptr<ClosedLoopRun> Prepare(const toml::table& config, std::shared_ptr<RecordSink> file,
                                         const std::string& controller_type = "",
                                         std::any controller_params = {}) const;
  /// Writes /summary of a run that ended (the experiment's metrics, then the common ones).
  void WriteRunSummary(const ClosedLoopRun& run, const toml::table& config, RecordSink* file) const;

 protected:
  /// This experiment's /summary metrics beyond the common ones, from the
  /// recorded traces (see ClosedLoopDiagram::metrics) of a finished run.
  virtual std::vector<Metric> ExperimentMetrics(const std::map<std::string, Trace>& traces,
                                                const toml::table& config) const;
};

}  // namespace slung::experiments
