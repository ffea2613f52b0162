#include "demo_experiment.h"
#include "experiment_registry.h"
#include "hover_perturbed_experiment.h"
#include "sec5_experiment.h"
#include "sec6_experiment.h"

namespace slung::experiments {

std::vector<std::unique_ptr<Experiment>> BuiltinExperiments() {
  using Scenario = Sec6Experiment::Scenario;
  std::vector<std::unique_ptr<Experiment>> e;
  e.push_back(std::make_unique<DemoExperiment>());
  e.push_back(std::make_unique<HoverPerturbedExperiment>());
  e.push_back(std::make_unique<Sec5Experiment>());
  for (Scenario s : {Scenario::kPosition, Scenario::kAttitude, Scenario::kUncertainPosition,
                     Scenario::kUncertainAttitude}) {
    e.push_back(std::make_unique<Sec6Experiment>(s));
  }
  return e;
}

// Here, next to the table, so that the runtime room below needs no experiment.
ExperimentRegistry& ExperimentRegistry::Global() {
  static ExperimentRegistry registry = [] {
    ExperimentRegistry r;
    for (auto& e : BuiltinExperiments()) r.Register(std::move(e));
    return r;
  }();
  return registry;
}

}  // namespace slung::experiments
