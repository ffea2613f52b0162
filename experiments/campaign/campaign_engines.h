#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "campaign_layout.h"

namespace slung::experiments::campaign {

/// How the pending runs are executed. Every engine runs each run as the plain
/// child command of RunCommand, so a run file does not depend on the engine.
struct EngineOptions {
  std::string engine = "local";  ///< local | parallel | slurm
  int jobs = 0;                  ///< concurrent runs (0: the number of cores)
  bool dry_run = false;
  bool process_per_run = false;  ///< local: one `slung run` process per run instead of workers
  std::string sshloginfile;      ///< parallel: passed through as --sshloginfile
  std::string partition;         ///< slurm: #SBATCH --partition
  double time_limit_min = 0.0;   ///< slurm --time; and the per-run wall limit when `slung run` has --max-wall-s
  std::string slung;             ///< absolute path of the slung executable
  std::string experiment;
  /// Set by the caller's SIGINT/SIGTERM handler: stop launching, stop children.
  const std::atomic<int>* stop_signal = nullptr;
};

/// argv of `slung run EXPERIMENT --config DIR/runs/NNNNN.toml --out DIR/runs/NNNNN.h5`,
/// plus `--max-wall-s` when a time limit is set and `slung run --help` offers it.
std::vector<std::string> RunCommand(const Layout& layout, const EngineOptions& options, std::int64_t run);

/// Whether `slung run --help` lists --max-wall-s (checked once per process).
bool RunSupportsMaxWall(const std::string& slung);

/// A pool of at most `jobs` child processes, one `slung run` each, output to
/// DIR/runs/NNNNN.log. Prints a progress line (done, failed, running, ETA) on
/// stderr. On the stop signal it forwards SIGINT to the children, waits for
/// them (they close their files as `interrupted`) and returns 128 + signal.
/// Children get SIGTERM if the driver dies (PR_SET_PDEATHSIG). Returns 0.
int RunLocal(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options,
             std::int64_t already_done);

/// GNU parallel over DIR/pending.txt with --joblog DIR/joblog (and
/// --sshloginfile); returns parallel's exit code mapped to 0 or 128 + signal.
int RunParallel(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options);

/// Writes DIR/slurm/array.sbatch (one array task per pending run, at most
/// `jobs` at once, logs DIR/slurm/task-%a.log) and, unless dry_run, submits it
/// with `sbatch --wait`.
int RunSlurm(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options);

/// The array script text (for tests and --dry-run).
std::string SlurmScript(const Layout& layout, std::size_t tasks, const EngineOptions& options);

}  // namespace slung::experiments::campaign
