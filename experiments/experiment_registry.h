#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiment.h"

namespace slung::experiments {

/// The experiments known to `slung`, by name. Experiments register
/// themselves from their .cc file with SLUNG_REGISTER_EXPERIMENT(Class),
/// which runs at static-initialization time (slung_experiments is an OBJECT
/// library so that every registration is linked in).
class ExperimentRegistry {
 public:
  /// The process-wide registry.
  static ExperimentRegistry& Global();

  /// Throws std::logic_error when the name is empty or already registered.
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

/// Registers an Experiment of type T at static-initialization time.
template <class T>
struct ExperimentRegistrar {
  ExperimentRegistrar() { ExperimentRegistry::Global().Register(std::make_unique<T>()); }
};

}  // namespace slung::experiments

#define SLUNG_REGISTER_EXPERIMENT(Class) \
  static const ::slung::experiments::ExperimentRegistrar<Class> slung_registrar_##Class
