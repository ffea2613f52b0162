#pragma once

#include <map>
#include <string>
#include <vector>

#include "closed_loop_metrics.h"
#include "experiment.h"

namespace slung::experiments {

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

 protected:
  /// This experiment's /summary metrics beyond the common ones, from the
  /// recorded traces (see ClosedLoopDiagram::metrics) of a finished run.
  virtual std::vector<Metric> ExperimentMetrics(const std::map<std::string, Trace>& traces,
                                                const toml::table& config) const;
};

}  // namespace slung::experiments
