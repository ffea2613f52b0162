// libFuzzer harness of the configuration pipeline: the input is TOML text
// that `slung run EXPERIMENT --config FILE` would read.
//
// For every registered experiment class: toml::parse → ConfigBuilder(defaults)
// .MergeTable → Errors() → Experiment::Validate (only on a config without
// errors, as `slung` does). Each input line is also tried as a --set
// assignment. Properties checked (a violation aborts, which libFuzzer reports):
//  - nothing but toml::parse_error (bad TOML) and std::invalid_argument (a
//    malformed --set) is thrown; Validate never throws;
//  - a configuration the pipeline accepts prints (ToTomlText) as TOML that
//    parses back to an equal table, so the /config saved in each HDF5 file
//    reproduces the run.
// ASan and UBSan catch memory errors and undefined behaviour on the way.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

#include "toml_config.h"

#include "config_builder.h"
#include "experiment.h"
#include "experiment_registry.h"

namespace {

using slung::experiments::ConfigBuilder;
using slung::experiments::Experiment;
using slung::experiments::ExperimentRegistry;

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "config_fuzzer: property violated: %s\n", what.c_str());
  std::abort();
}

// Validates an accepted configuration and checks its printed form round-trips.
void CheckAccepted(const Experiment& experiment, const ConfigBuilder& builder) {
  if (!builder.Errors().empty()) return;
  experiment.Validate(builder.config());
  const std::string text = slung::experiments::ToTomlText(builder.config());
  toml::table reparsed;
  try {
    reparsed = toml::parse(text);
  } catch (const toml::parse_error& e) {
    Fail(experiment.name() + ": printed config does not parse: " + std::string(e.description()) +
         "\n" + text);
  }
  if (reparsed != builder.config()) {
    Fail(experiment.name() + ": printed config parses to a different table:\n" + text);
  }
}

// One experiment per class with its defaults, computed once (DefaultConfig is
// pure). Experiments of one class (the four sec6-* scenarios) share their
// keys, types and validation code, so the first by name stands for them all
// and the fuzzer spends its time on distinct code.
const std::vector<std::pair<const Experiment*, toml::table>>& Experiments() {
  static const auto* experiments = [] {
    auto* list = new std::vector<std::pair<const Experiment*, toml::table>>;
    std::set<std::type_index> classes;
    for (const Experiment* e : ExperimentRegistry::Global().List()) {
      if (classes.insert(std::type_index(typeid(*e))).second) {
        list->emplace_back(e, e->DefaultConfig());
      }
    }
    return list;
  }();
  return *experiments;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  // The input as a --config file, through the CLI's own path (ASCII check,
  // then parse, then merge).
  for (const auto& [experiment, defaults] : Experiments()) {
    ConfigBuilder builder(defaults, experiment->OptionalConfig());
    builder.MergeText(std::string(text), "fuzz.toml");
    CheckAccepted(*experiment, builder);
  }

  // Each line as a --set assignment, applied in order on one builder per experiment.
  std::istringstream lines{std::string(text)};
  std::string line;
  std::vector<std::string> assignments;
  while (std::getline(lines, line) && assignments.size() < 16) assignments.push_back(line);
  for (const auto& [experiment, defaults] : Experiments()) {
    ConfigBuilder builder(defaults, experiment->OptionalConfig());
    bool usage_error = false;
    for (const std::string& assignment : assignments) {
      try {
        builder.Set(assignment, "--set");
      } catch (const std::invalid_argument&) {
        usage_error = true;  // `slung` exits 64
      }
    }
    if (!usage_error) CheckAccepted(*experiment, builder);
  }
  return 0;
}
