#pragma once

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace slung::experiments::campaign {

/// The local engines' progress line on stderr: done/total, failed, running,
/// elapsed time and ETA (elapsed / finished × remaining). On a terminal it
/// rewrites one line at most once a second; otherwise it prints a line at
/// most once a second.
class Progress {
 public:
  Progress(std::int64_t already_done, std::size_t pending)
      : already_done_(already_done), pending_(pending), tty_(isatty(STDERR_FILENO) != 0) {}

  std::size_t finished = 0;  ///< runs of this invocation that ended ok or failed
  std::size_t failed = 0;

  void Report(std::size_t running, bool final_line) {
    const auto now = std::chrono::steady_clock::now();
    if (!final_line && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = finished > 0 ? elapsed / static_cast<double>(finished) *
                                          static_cast<double>(pending_ - finished)
                                    : NAN;
    std::fprintf(stderr, "%s[campaign] done %lld/%lld, failed %zu, running %zu, elapsed %s, ETA %s%s",
                 tty_ ? "\r" : "", static_cast<long long>(already_done_ + static_cast<std::int64_t>(finished)),
                 static_cast<long long>(already_done_ + static_cast<std::int64_t>(pending_)), failed, running,
                 Duration(elapsed).c_str(), Duration(eta).c_str(), tty_ && !final_line ? "   " : "\n");
    std::fflush(stderr);
  }

  /// Counts a child's exit code: >= 128 is an interrupted run (not finished).
  void Count(int code) {
    if (code >= 128) return;
    ++finished;
    if (code != 0) ++failed;
  }

  static std::string Duration(double s) {
    char text[32];
    if (!std::isfinite(s)) return "?";
    const long t = std::lround(s);
    if (t >= 3600) {
      std::snprintf(text, sizeof(text), "%ldh%02ldm", t / 3600, (t / 60) % 60);
    } else {
      std::snprintf(text, sizeof(text), "%ldm%02lds", t / 60, t % 60);
    }
    return text;
  }

 private:
  std::int64_t already_done_;
  std::size_t pending_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_ - std::chrono::seconds(10);
};

}  // namespace slung::experiments::campaign
