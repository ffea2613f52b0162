#pragma once

#include "config_options.h"

namespace CLI {
class App;
}

namespace slung::experiments {

/// Registers the configuration options of `slung config`, `run` and
/// `compare` (EXPERIMENT [--config FILE.toml] [--set key.path=value]...
/// [--t-final S] [--seed N]) on `command`.
void AddConfigOptions(CLI::App* command, ConfigOptions* options);

}  // namespace slung::experiments
