#pragma once

#include <memory>
#include <vector>

#include "experiment.h"

namespace slung::experiments {

/// The `slung` command line (see `slung --help`):
///
///   slung list
///   slung config EXPERIMENT [--config FILE.toml] [--set key.path=value]... [--t-final S] [--seed N]
///   slung run EXPERIMENT --out FILE.h5 [--config FILE.toml] [--set key.path=value]...
///             [--t-final S] [--seed N] [--force] [--timing]
///   slung compare EXPERIMENT --out FILE.h5 [config options] [--tol-*]...
///   slung inspect FILE.h5
///   slung --version
///
/// Each subcommand is one entry of SlungSubcommands() (subcommands.h).
/// Returns the process exit code (exit_codes.h). `run` installs SIGINT and
/// SIGTERM handlers that set the simulator's stop flag (a second signal
/// kills the process: SA_RESETHAND).
///
/// This is also the entry point of a program built on Slung: its `main` calls
/// SlungMain with its own experiments in `extra_experiments`, which are added
/// to ExperimentRegistry::Global() next to the built-in ones and get every
/// subcommand. A name that is already registered is refused with exit code 70.
int SlungMain(int argc, char** argv,
              std::vector<std::unique_ptr<Experiment>> extra_experiments = {});

}  // namespace slung::experiments
