#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "hdf5_file.h"
#include "record_sink.h"
#include "simulator.h"
#include "test_hold.h"

namespace slung::experiments {

/// The status a run's file gets for `result` when nothing else ended the run
/// (a write error, the wall limit, a caller's failure_reason): "ok",
/// "interrupted", "failed: DIVERGED: …" for a monitor's divergence, else
/// SimulatorStatus::ToString().
std::string RunStatusOf(const SimulatorStatus& result);

/// What `slung run` gives an Experiment: the output (an Hdf5File, or a
/// MemoryRecord for an in-process run), the stop flag set by SIGINT/SIGTERM,
/// progress reporting and timing.
///
/// Simulate() is the usual way to run: it attaches the stop flag and a
/// monitor that reports progress on `progress` (sim time, %, wall time; at
/// most once per wall second, and only once the run has taken 2 s) and
/// flushes the file every second; afterwards it sets the status written to
/// the file and, with --timing, prints simulator statistics as `key: value`
/// lines on `report`.
class RunContext {
 public:
  struct Options {
    const std::atomic<bool>* stop_flag = nullptr;
    /// The signal that set the stop flag (0 if none), for the exit code 128 + n.
    const std::atomic<int>* stop_signal = nullptr;
    bool timing = false;
    /// Wall-time limit, s (0 = none): the run ends with status
    /// "failed: WALL_LIMIT" and exit 3 once it has taken longer.
    double max_wall_s = 0.0;
    std::ostream* progress = &std::cerr;
    std::ostream* report = &std::cout;
    /// For an in-process caller whose own block ended the run (a Python outer
    /// loop whose update raised): when the simulation fails and this returns
    /// a non-empty reason, the status is "failed: " + reason (exit code 3).
    std::function<std::string()> failure_reason;
  };

  RunContext(std::shared_ptr<RecordSink> file, Options options);

  const std::shared_ptr<RecordSink>& file() const { return file_; }
  const std::atomic<bool>* stop_flag() const { return options_.stop_flag; }
  bool stop_requested() const { return options_.stop_flag != nullptr && options_.stop_flag->load(); }

  /// Status the command line writes to the file: "ok" until set otherwise.
  const std::string& status() const { return status_; }
  void set_status(std::string status) { status_ = std::move(status); }

  /// Adds a monitor run after every step with the progress one (e.g.
  /// RunDiagnostics); a monitor returning false fails the run with its reason.
  void AddMonitor(Simulator::Monitor monitor) { monitors_.push_back(std::move(monitor)); }

  /// Advances `simulator` to `t_final_s` as described above, after flushing
  /// the file's skeleton (every dataset created, no rows) so that even a run
  /// stopped at once leaves a readable file. Returns 0 (reached t_final_s),
  /// 3 (numerical failure, "failed: …"; a monitor reason starting with
  /// "DIVERGED: " gives "failed: DIVERGED: …"; the wall limit gives
  /// "failed: WALL_LIMIT"), 74 (a write failed, "failed: I/O error: …") or
  /// 128 + signal (stopped, status "interrupted").
  int Simulate(Simulator* simulator, double t_final_s);

  /// Runs `run` (an Experiment::Run) and turns what it throws into a status
  /// and an exit code: std::bad_alloc → "failed: OUT_OF_MEMORY" (71), a
  /// write failure → "failed: I/O error: …" (74), std::invalid_argument →
  /// "failed: …" (65), anything else → "failed: internal error: …" (70).
  int RunGuarded(const std::function<int()>& run);

  /// Prints progress when at least 1 s passed since the last report and 2 s
  /// since the run started.
  void ReportProgress(double time_s, double t_final_s);

  /// Wall time since this RunContext was created, s.
  double ElapsedWallTime() const;

 private:
  // The named steps of Simulate().
  void ApplyFlushIntervalFromEnvironment();
  void InstallMonitor(Simulator* simulator, double t_final_s);
  int SetStatusFrom(const SimulatorStatus& result);
  void WriteTiming(const Simulator& simulator, const SimulatorStatus& result) const;
  std::shared_ptr<RecordSink> file_;
  Hdf5File* hdf5_ = nullptr;  ///< file_ when it is an Hdf5File (flush interval, path)
  Options options_;
  std::string status_ = "ok";
  std::vector<Simulator::Monitor> monitors_;
  TestHold hold_;  ///< off unless SLUNG_TEST_HOLD is set (test_hold.h)
  std::string pending_status_;  ///< set by a check that stopped the run.
  int pending_code_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_report_;
  bool reported_ = false;
};

}  // namespace slung::experiments
