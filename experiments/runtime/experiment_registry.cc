#include "experiment_registry.h"

#include <algorithm>
#include <stdexcept>

namespace slung::experiments {

void ExperimentRegistry::Register(std::unique_ptr<Experiment> experiment) {
  if (experiment == nullptr) throw std::logic_error("ExperimentRegistry: a null experiment");
  const std::string name = experiment->name();
  if (name.empty()) throw std::logic_error("ExperimentRegistry: an experiment has an empty name; give it a name");
  if (Find(name) != nullptr) {
    throw std::logic_error("ExperimentRegistry: experiment '" + name +
                           "' is registered twice; give the new one another name");
  }
  experiments_.push_back(std::move(experiment));
}

const Experiment* ExperimentRegistry::Find(const std::string& name) const {
  for (const auto& e : experiments_) {
    if (e->name() == name) return e.get();
  }
  return nullptr;
}

std::vector<const Experiment*> ExperimentRegistry::List() const {
  std::vector<const Experiment*> list;
  for (const auto& e : experiments_) list.push_back(e.get());
  std::sort(list.begin(), list.end(),
            [](const Experiment* a, const Experiment* b) { return a->name() < b->name(); });
  return list;
}

std::string ExperimentRegistry::Names() const {
  std::string names;
  for (const Experiment* e : List()) names += (names.empty() ? "" : ", ") + e->name();
  return names;
}

}  // namespace slung::experiments
