#include "config_options.h"

#include <iostream>
#include <stdexcept>

#include "config_builder.h"
#include "exit_codes.h"
#include "experiment_registry.h"

namespace slung::experiments {

void AddConfigOptions(CLI::App* command, ConfigOptions* options) {
  command->add_option("experiment", options->experiment, "Experiment name (see `slung list`)")
      ->required();
  // Single-valued options given twice: the last one wins, as in most tools.
  command
      ->add_option("--config,-c", options->config_file,
                   "TOML file overriding the defaults (keys as in `slung config EXPERIMENT`)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  command
      ->add_option("--set", options->sets,
                   "Override one key: key.path=value, value in TOML syntax (1.5, 3, true, "
                   "[1, 2]); bare words are strings. Repeatable; applied after --config")
      ->allow_extra_args(false);
  command->add_option("--t-final", options->t_final, "Final time, s (sets t_final_s, after --set)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  command->add_option("--seed", options->seed, "Random seed (sets seed, after --set)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

// Runs the config pipeline; on failure prints the problems and returns the exit code.
int BuildConfig(const ConfigOptions& options, const Experiment** experiment, toml::table* config,
                std::ostream& messages, std::vector<std::string>* problems_out) {
  *experiment = ExperimentRegistry::Global().Find(options.experiment);
  if (*experiment == nullptr) {
    messages << "slung: unknown experiment '" << options.experiment
              << "'; available: " << ExperimentRegistry::Global().Names() << "\n";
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
