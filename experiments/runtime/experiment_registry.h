#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiment.h"

namespace slung::experiments {

/// The experiments known to `slung`, by name.
///
/// Global() starts with the built-in experiments of BuiltinExperiments(), an
/// explicit table (no static-initialization registrars, so the experiments
/// work from a static library). A program built on Slung adds its own with
/// Register() or through SlungMain's `extra_experiments`.
class ExperimentRegistry {
 public:
  /// The process-wide registry, holding the built-in experiments on first use
  /// (defined with BuiltinExperiments() in the scenarios room, so it links
  /// slung_scenarios; the runtime's own functions take a registry).
  static ExperimentRegistry& Global();

  /// Throws std::logic_error for a null experiment, an empty name or a name
  /// already registered.
  void Register(std::unique_ptr<Experiment> experiment);
  /// nullptr when absent.
  const Experiment* Find(const std::string& name) const;
  /// Registered experiments sorted by name.
  std::vector<const Experiment*> List() const;
  /// "a, b, c" for error messages.
  std::string Names() const;

 private:
  std::vector<std::unique_ptr<Experiment>> experiments_;
};

/// The experiments shipped with Slung (`demo`, `hover-perturbed`, `sec5`,
/// `sec6-*`): the table in builtin_experiments.cc. A new built-in experiment
/// is one line there.
std::vector<std::unique_ptr<Experiment>> BuiltinExperiments();

}  // namespace slung::experiments

// Experiments are listed in BuiltinExperiments(); static registration is gone
// because a static library drops unreferenced registrar objects.
#define SLUNG_REGISTER_EXPERIMENT(Class) \
  static_assert(sizeof(Class) == 0, "add " #Class " to BuiltinExperiments() in builtin_experiments.cc")
