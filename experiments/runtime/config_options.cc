#include "config_options.h"

#include <iostream>
#include <stdexcept>

#include "config_builder.h"
#include "exit_codes.h"

namespace slung::experiments {

// Runs the config pipeline; on failure prints the problems and returns the exit code.
int BuildConfig(const ExperimentRegistry& registry, const ConfigOptions& options, const Experiment** experiment,
                toml::table* config, std::ostream& messages, std::vector<std::string>* problems_out) {
  *experiment = registry.Find(options.experiment);
  if (*experiment == nullptr) {
    messages << "slung: unknown experiment '" << options.experiment
              << "'; available: " << registry.Names() << "\n";
    return exit_code::kUsage;
  }
  ConfigBuilder builder((*experiment)->DefaultConfig(), (*experiment)->OptionalConfig());
  try {
    if (!options.config_file.empty()) builder.MergeFile(options.config_file);
    for (const std::string& set : options.sets) builder.Set(set, "--set");
    if (!options.t_final.empty()) builder.Set("t_final_s=" + options.t_final, "--t-final");
    if (!options.seed.empty()) builder.Set("seed=" + options.seed, "--seed");
  } catch (const ConfigFileNotFound& e) {
    messages << "slung: " << e.what() << "\n";
    return exit_code::kNoInput;
  } catch (const std::invalid_argument& e) {
    messages << "slung: " << e.what() << "\n";
    return exit_code::kUsage;
  }
  std::vector<std::string> problems = builder.Errors();
  if (problems.empty()) problems = (*experiment)->Validate(builder.config());
  if (!problems.empty()) {
    if (problems_out != nullptr) *problems_out = problems;
    for (const auto& p : problems) messages << "slung: config error: " << p << "\n";
    messages << "slung: " << problems.size() << " configuration problem"
             << (problems.size() == 1 ? "" : "s") << "; see `slung config " << options.experiment
             << "` for every key and its default\n";
    return exit_code::kDataError;
  }
  *config = builder.config();
  return exit_code::kOk;
}

}  // namespace slung::experiments
