#pragma once

#include <iostream>
#include <string>
#include <vector>

#include "experiment_registry.h"

namespace slung::experiments {

/// The configuration options shared by `slung config`, `run`, `compare` and
/// the Python bindings:
/// EXPERIMENT [--config FILE.toml] [--set key.path=value]... [--t-final S] [--seed N].
struct ConfigOptions {
  std::string experiment;
  std::string config_file;
  std::vector<std::string> sets;
  std::string t_final;
  std::string seed;
};

/// Runs the config pipeline on the experiment of `registry` named
/// `options.experiment` (defaults, --config, --set, --t-final, --seed,
/// validation); on failure prints the problems on `messages` and returns the
/// exit code (64 unknown experiment or malformed --set, 65 bad values, 66
/// missing --config). With `problems`, the configuration problems (exit 65)
/// are also stored there, one per entry.
int BuildConfig(const ExperimentRegistry& registry, const ConfigOptions& options, const Experiment** experiment,
                toml::table* config, std::ostream& messages = std::cerr,
                std::vector<std::string>* problems = nullptr);

}  // namespace slung::experiments
