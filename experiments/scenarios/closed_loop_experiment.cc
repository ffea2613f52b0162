#include "closed_loop_experiment.h"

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

bool ClosedLoopRun::Check(const Context& context, std::string* reason) {
  return diagnostics->Check(context, reason) && sanity->Check(context, reason);
}

std::unique_ptr<ClosedLoopRun> ClosedLoopExperiment::Prepare(const toml::table& config,
                                                             std::shared_ptr<RecordSink> file,
                                                             const std::string& controller_type,
                                                             std::any controller_params) const {
  std::vector<std::string> problems;
  auto run = std::make_unique<ClosedLoopRun>();
  run->scenario = ParseScenario(config, &problems);
  run->closed_loop = ParseClosedLoop(config, run->scenario, &problems);
  if (!controller_type.empty()) {
    run->closed_loop.controller_type = controller_type;
    run->closed_loop.controller_params = std::move(controller_params);
  }
  const ScenarioConfig& scenario = run->scenario;
  run->loop = BuildClosedLoopDiagram(scenario, run->closed_loop, file);
  const ClosedLoopDiagram& loop = run->loop;
  run->simulator = std::make_unique<Simulator>(*loop.diagram, scenario.simulator);
  SetInitialState(scenario, *loop.diagram, *loop.plant, &run->simulator->get_mutable_context());
  run->diagnostics = std::make_unique<RunDiagnostics>(*loop.diagram, *loop.plant, loop.tracker, file);
  run->sanity = std::make_unique<SanityMonitor>(*loop.diagram, *loop.plant, scenario.monitors, run->simulator.get());
  return run;
}

void ClosedLoopExperiment::WriteRunSummary(const ClosedLoopRun& run, const toml::table& config,
                                           RecordSink* file) const {
  const auto traces = run.loop.metrics.Read(*run.loop.diagram, run.simulator->get_context());
  std::vector<Metric> metrics = ExperimentMetrics(traces, config);
  const std::vector<Metric> common =
      CommonClosedLoopMetrics(traces, run.scenario.description.num_quads(), run.simulator->statistics());
  metrics.insert(metrics.end(), common.begin(), common.end());
  WriteSummary(metrics, file);
}

int ClosedLoopExperiment::Run(const toml::table& config, RunContext& context) const {
  std::unique_ptr<ClosedLoopRun> run = Prepare(config, context.file());
  WarnIfLargeOutput(run->scenario, std::cerr);
  ClosedLoopRun* r = run.get();
  context.AddMonitor([r](const Context& c, std::string* reason) { return r->diagnostics->Check(c, reason); });
  context.AddMonitor([r](const Context& c, std::string* reason) { return r->sanity->Check(c, reason); });
  const int code = context.Simulate(run->simulator.get(), run->scenario.t_final_s);
  // After an I/O error the file takes no more writes; every other outcome gets its metrics.
  if (context.file() && code != exit_code::kIoError) WriteRunSummary(*run, config, context.file().get());
  return code;
}

std::vector<Metric> ClosedLoopExperiment::ExperimentMetrics(const std::map<std::string, Trace>&,
                                                            const toml::table&) const {
  return {};
}

}  // namespace slung::experiments
