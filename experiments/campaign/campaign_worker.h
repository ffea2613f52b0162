#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "campaign_engines.h"
#include "campaign_layout.h"

namespace slung::experiments::campaign {

/// `slung run` in-process: (argc, argv) as for main(); returns the exit code.
using RunMain = std::function<int(int, char**)>;

/// The local engine's worker mode (its default). A pool of at most `jobs`
/// child processes, each `slung campaign worker`, runs the pending runs as a
/// queue: the driver hands one run at a time to an idle worker (a line
/// "NNNNN" on the worker's stdin) and the worker answers "NNNNN CODE" on a
/// report pipe when the run's file is closed. The process start (exec,
/// dynamic loading of Simbody, HDF5, ...) is paid once per worker, not once
/// per run. Every run still executes the argv of RunCommand, so its file is
/// the one `slung run` alone writes, bit for bit.
///
/// Progress, signals and death of the driver behave as in RunLocal: on the
/// stop signal the busy workers get SIGINT (their run closes as
/// `interrupted`) and the queue closes; a worker that dies (crash, kill)
/// loses only its current run, which stays pending, and is replaced while
/// runs remain. Returns 0, or 128 + the stop signal.
int RunLocalWorkers(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options,
                    std::int64_t already_done);

/// argv of the worker: `slung campaign worker DIR --experiment E --report-fd 3`
/// (plus `--time-limit` when set).
std::vector<std::string> WorkerCommand(const Layout& layout, const EngineOptions& options);

/// The worker's loop: reads run indices, one a line, from stdin; runs each as
/// `run_main(RunCommand(layout, options, run))` with stdout and stderr to the
/// run's log; writes "run code\n" to `report_fd`. Ends at the end of its
/// input or after a run that a stop signal interrupted; returns 0 or
/// 128 + signal.
int RunWorker(const Layout& layout, const EngineOptions& options, int report_fd, const RunMain& run_main);

}  // namespace slung::experiments::campaign
