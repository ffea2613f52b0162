#pragma once

#include <atomic>

namespace slung::experiments {

/// Process-wide handling of the signals that ask a run to stop.
///
/// SIGINT, SIGTERM and SIGHUP set a stop flag (the run ends at its next step
/// with status `interrupted`, exit 128 + signal). A second stop signal within
/// the grace period of the first (5 s) is counted and ignored, so batch
/// systems that signal twice (timeout, scancel, process-group kills) never
/// abandon a file that is being closed. A third signal, or a second one after
/// the grace period, exits at once (128 + signal), leaving the `.partial`.
///
/// SIGXFSZ (file-size limit) is ignored, so writes past the limit fail with
/// EFBIG and are reported as I/O errors instead of killing the process.
///
/// Install() is idempotent and keeps the handlers until the process exits, so
/// no signal between set-up and the final rename falls back to the default
/// action. The handler only touches lock-free atomics and calls write(2) and
/// _exit(2), which are async-signal-safe.
class StopSignals {
 public:
  static constexpr double kGracePeriod_s = 5.0;

  static void Install();
  static const std::atomic<bool>* flag();
  static const std::atomic<int>* signal();
  static bool requested() { return flag()->load(); }
  /// 128 + the first stop signal, or 0 when none arrived.
  static int ExitCode();
};

}  // namespace slung::experiments
