#include "stop_signals.h"

#include <csignal>
#include <cstdint>
#include <ctime>
#include <initializer_list>

#include <unistd.h>

namespace slung::experiments {

namespace {

std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_stop_signal{0};
std::atomic<int> g_signals_seen{0};
std::atomic<std::int64_t> g_first_signal_ns{0};
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag must be signal-safe");
static_assert(std::atomic<int>::is_always_lock_free, "the stop signal must be signal-safe");
static_assert(std::atomic<std::int64_t>::is_always_lock_free, "the signal time must be signal-safe");

std::int64_t MonotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX.1-2008)
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void WriteStderr(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, text, n);
}

extern "C" void HandleStopSignal(int signal) {
  const int seen = g_signals_seen.fetch_add(1) + 1;
  const std::int64_t now = MonotonicNs();
  if (seen == 1) {
    g_first_signal_ns.store(now);
    g_stop_signal.store(signal);
    g_stop_requested.store(true);
    return;
  }
  const double since_first_s = static_cast<double>(now - g_first_signal_ns.load()) * 1e-9;
  if (seen == 2 && since_first_s < StopSignals::kGracePeriod_s) {
    WriteStderr("slung: stop already requested; finishing the file (a third signal exits at once)\n");
    g_stop_requested.store(true);
    return;
  }
  WriteStderr("slung: repeated stop signal: exiting now; the .partial file is left as it is\n");
  ::_exit(128 + signal);
}

}  // namespace

void StopSignals::Install() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction action {};
  action.sa_handler = HandleStopSignal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);
  action.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, nullptr);
}

const std::atomic<bool>* StopSignals::flag() { return &g_stop_requested; }
const std::atomic<int>* StopSignals::signal() { return &g_stop_signal; }

int StopSignals::ExitCode() {
  const int s = g_stop_signal.load();
  return s > 0 ? 128 + s : 0;
}

}  // namespace slung::experiments
