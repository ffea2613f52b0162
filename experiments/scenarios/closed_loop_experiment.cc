#include "closed_loop_experiment.h"

#include "closed_loop_diagram.h"
#include "exit_codes.h"
#include "run_context.h"
#include "run_diagnostics.h"
#include "sanity_monitor.h"
#include "simulator.h"
#include "stability_config.h"

namespace slung::experiments {

toml::table ClosedLoopExperiment::OptionalConfig() const { return OptionalClosedLoopTable(); }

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
  WarnIfLargeOutput(scenario, std::cerr);
  ClosedLoopDiagram loop = BuildClosedLoopDiagram(scenario, closed_loop, context.file());
  Simulator simulator(*loop.diagram, scenario.simulator);
  SetInitialState(scenario, *loop.diagram, *loop.plant, &simulator.get_mutable_context());
  RunDiagnostics diagnostics(*loop.diagram, *loop.plant, loop.tracker, context.file());
  context.AddMonitor([&](const Context& c, std::string* reason) { return diagnostics.Check(c, reason); });
  SanityMonitor sanity(*loop.diagram, *loop.plant, scenario.monitors, &simulator);
  context.AddMonitor([&](const Context& c, std::string* reason) { return sanity.Check(c, reason); });
  const int code = context.Simulate(&simulator, scenario.t_final_s);
  // After an I/O error the file takes no more writes; every other outcome gets its metrics.
  if (context.file() && code != exit_code::kIoError) {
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
