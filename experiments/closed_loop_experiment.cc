#include "closed_loop_experiment.h"

#include "closed_loop_diagram.h"
#include "run_context.h"
#include "run_diagnostics.h"
#include "simulator.h"
#include "stability_config.h"

namespace slung::experiments {

std::vector<std::string> ClosedLoopExperiment::Validate(const toml::table& config) const {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  ParseClosedLoop(config, scenario, &problems);
  ParseStability(config, &problems);  // the simulation ignores [stability]; check it anyway
  return problems;
}

int ClosedLoopExperiment::Run(const toml::table& config, RunContext& context) const {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  const ClosedLoopConfig closed_loop = ParseClosedLoop(config, scenario, &problems);
  ClosedLoopDiagram loop = BuildClosedLoopDiagram(scenario, closed_loop, context.file());
  Simulator simulator(*loop.diagram, scenario.simulator);
  SetInitialState(scenario, *loop.diagram, *loop.plant, &simulator.get_mutable_context());
  RunDiagnostics diagnostics(*loop.diagram, *loop.plant, loop.tracker, context.file());
  context.AddMonitor([&](const Context& c, std::string* reason) { return diagnostics.Check(c, reason); });
  const int code = context.Simulate(&simulator, scenario.t_final_s);
  if (context.file()) {
    const auto traces = loop.metrics.Read(*loop.diagram, simulator.get_context());
    std::vector<Metric> metrics = ExperimentMetrics(traces, config);
    const std::vector<Metric> common =
        CommonClosedLoopMetrics(traces, scenario.description.num_quads(), simulator.statistics());
    metrics.insert(metrics.end(), common.begin(), common.end());
    WriteSummary(metrics, context.file().get());
  }
  return code;
}

std::vector<Metric> ClosedLoopExperiment::ExperimentMetrics(const std::map<std::string, Trace>&,
                                                            const toml::table&) const {
  return {};
}

}  // namespace slung::experiments
