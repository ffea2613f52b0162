#pragma once

#include "experiment.h"

namespace slung::experiments {

/// An experiment that runs the closed loop of closed_loop_diagram.h (plant,
/// disturbances, path-following controller, UDE, attitude tracker): the
/// scenario keys of DefaultScenarioTable plus the controller keys of
/// DefaultClosedLoopTable. Subclasses give the name and the defaults; the
/// validation, the run and the /diag monitors are shared.
class ClosedLoopExperiment : public Experiment {
 public:
  std::vector<std::string> Validate(const toml::table& config) const final;
  int Run(const toml::table& config, RunContext& context) const final;
};

}  // namespace slung::experiments
