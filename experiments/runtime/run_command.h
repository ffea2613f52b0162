#pragma once

#include <iostream>
#include <memory>
#include <string>

#include "experiment.h"
#include "memory_record.h"
#include "run_context.h"

namespace slung::experiments {

/// What a run is asked to do beyond its configuration: the command line
/// recorded as the `command_line` attribute, the RunContext options (stop
/// flag, timing, wall limit, progress) and where messages go.
struct RunRequest {
  std::string command_line;
  RunContext::Options context;
  std::ostream* messages = &std::cerr;
};

/// The outcome of a run: its exit code (exit_codes.h) and the status the
/// file or record got ("" when nothing ran, e.g. the output exists).
struct RunOutcome {
  int code = 0;
  std::string status;
};

/// Refuses an existing output (without `force`: 73), a target that is not a
/// regular file (73) or a missing directory (74), before anything runs; the
/// reason goes to `messages`. 0 when `out` may be written.
int CheckOutput(const std::string& out, bool force, std::ostream& messages);

/// The run's header: how it was made (attributes) and its configuration.
void WriteRunHeader(RecordSink& file, const Experiment& experiment, const toml::table& config,
                    const std::string& command_line);

/// `slung run`'s work on a validated configuration: writes `out` (as
/// OUT.partial, renamed when the run ends) and returns the exit code and status.
RunOutcome RunToFile(const Experiment& experiment, const toml::table& config, const std::string& out,
                     bool force, const RunRequest& request);

/// The same run into `record` (no file, no HDF5 call): the same header,
/// datasets and /summary, and the attribute `status`.
RunOutcome RunToMemory(const Experiment& experiment, const toml::table& config, MemoryRecord* record,
                       const RunRequest& request);

}  // namespace slung::experiments
