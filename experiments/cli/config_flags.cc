#include "config_flags.h"

#include <CLI/CLI.hpp>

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

}  // namespace slung::experiments
