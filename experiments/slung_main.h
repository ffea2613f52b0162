#pragma once

namespace slung::experiments {

/// The `slung` command line (see `slung --help`):
///
///   slung list
///   slung config EXPERIMENT [--config FILE.toml] [--set key.path=value]... [--t-final S] [--seed N]
///   slung run EXPERIMENT --out FILE.h5 [--config FILE.toml] [--set key.path=value]...
///             [--t-final S] [--seed N] [--force] [--timing]
///   slung inspect FILE.h5
///
/// Returns the process exit code (exit_codes.h). `run` installs SIGINT and
/// SIGTERM handlers that set the simulator's stop flag (a second signal
/// kills the process: SA_RESETHAND).
int SlungMain(int argc, char** argv);

}  // namespace slung::experiments
