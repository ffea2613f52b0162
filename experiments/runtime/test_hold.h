#pragma once

#include <atomic>
#include <ostream>
#include <string>

namespace slung::experiments {

/// A test-only pause of a run at a known simulated time, so that a test that
/// signals, kills or races a run acts at a known point rather than after a
/// sleep. Off unless the environment variable SLUNG_TEST_HOLD is set.
///
/// SLUNG_TEST_HOLD = "T:PATH" (T in simulated seconds, PATH a file in an
/// existing directory). At its first step at or after T, a simulation flushes
/// its file (the .partial then holds every row so far), creates PATH holding
/// "PID OUT\n" (its process id and output file) and waits, polling every
/// millisecond, until PATH is removed; it then creates PATH.released. A run
/// does not hold when PATH or PATH.released exists: of the runs that share the
/// variable (a campaign's) exactly one holds, once.
///
/// While it waits, signals are handled as usual (a third stop signal exits at
/// once). A stop signal does not end the hold, so that a test can deliver
/// several at a known point; the hold acknowledges the first with the line
/// "slung: test hold: stop requested" on the progress stream, and the run
/// stops at its first step after PATH is removed. A hold no test ends gives
/// up after 300 s of wall time.
class TestHold {
 public:
  /// Reads SLUNG_TEST_HOLD; throws std::invalid_argument naming it when it is
  /// set but not "T:PATH" with a finite T >= 0.
  static TestHold FromEnvironment();

  bool armed() const { return armed_; }
  double time_s() const { return time_s_; }

  /// Holds (as described above) when armed and `time_s` >= T, then disarms.
  /// Returns whether it held; `flush` is called before PATH is created.
  template <typename Flush>
  bool MaybeHold(double time_s, const std::string& out, const std::atomic<bool>* stop, std::ostream* progress,
                 Flush&& flush) {
    if (!armed_ || time_s < time_s_) return false;
    armed_ = false;
    flush();
    return Hold(out, stop, progress);
  }

 private:
  bool Hold(const std::string& out, const std::atomic<bool>* stop, std::ostream* progress);

  bool armed_ = false;
  double time_s_ = 0.0;
  std::string path_;
};

}  // namespace slung::experiments
