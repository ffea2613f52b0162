#include "closed_loop_experiment.h"

#include "closed_loop_diagram.h"
#include "run_context.h"
#include "run_diagnostics.h"
#include "sanity_monitor.h"
#include "simulator.h"

namespace slung::experiments {

std::vector<std::string> ClosedLoopExperiment::Validate(const toml::table& config) const {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  ParseClosedLoop(config, scenario, &problems);
  return problems;
}

int ClosedLoopExperiment::Run(const toml::table& config, RunContext& context) const {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  const ClosedLoopConfig closed_loop = ParseClosedLoop(config, scenario, &problems);
  WarnIfLargeOutput(scenario, std::cerr);
  ClosedLoopDiagram loop = BuildClosedLoopDiagram(scenario, closed_loop, context.file());
  Simulator simulator(*loop.diagram, scenario.simulator);
  SetInitialState(scenario, *loop.diagram, *loop.plant, &simulator.get_mutable_context());
  RunDiagnostics diagnostics(*loop.diagram, *loop.plant, loop.tracker, context.file());
  context.AddMonitor([&](const Context& c, std::string* reason) { return diagnostics.Check(c, reason); });
  SanityMonitor sanity(*loop.diagram, *loop.plant, scenario.monitors, &simulator);
  context.AddMonitor([&](const Context& c, std::string* reason) { return sanity.Check(c, reason); });
  return context.Simulate(&simulator, scenario.t_final_s);
}

}  // namespace slung::experiments
