#pragma once

// Child processes for the CLI, fault and campaign tests, held at known points
// (SLUNG_TEST_HOLD, experiments/runtime/test_hold.h) rather than raced with sleeps.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "hdf5_test_util.h"

namespace slung::testing {

/// Forks `binary ARGS` with stdout and stderr to `log`. With `hold` ("T:PATH")
/// the child runs with SLUNG_TEST_HOLD = hold, otherwise without it.
inline pid_t SpawnChild(const std::string& binary, const std::vector<std::string>& args, const std::string& log,
                        const std::string& hold = "") {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    if (hold.empty()) {
      ::unsetenv("SLUNG_TEST_HOLD");
    } else {
      ::setenv("SLUNG_TEST_HOLD", hold.c_str(), 1);
    }
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Reaps `pid`: its exit code, or 128 + the signal that ended it (an abort
/// fails the test: ExpectNoAbort).
inline int WaitChild(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  ExpectNoAbort(status, "child " + std::to_string(pid));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Whether the child `pid` has ended (it is not reaped).
inline bool ChildEnded(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

/// Polls `done` every 2 ms until it holds, the child `pid` ended (pid > 0) or
/// `seconds` passed; returns done(). The limit only ends a hung test.
template <typename Done>
bool WaitUntil(Done done, pid_t pid, int seconds = 120) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (!done()) {
    if ((pid > 0 && ChildEnded(pid)) || std::chrono::steady_clock::now() > end) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Waits until a run holds at `hold_path` (the hold file appears) while `pid` runs.
inline bool WaitForHold(const std::string& hold_path, pid_t pid) {
  return WaitUntil([&] { return std::filesystem::exists(hold_path); }, pid);
}

/// The process that holds at `hold_path` (the first word of the file).
inline pid_t HolderPid(const std::string& hold_path) {
  std::ifstream in(hold_path);
  long pid = -1;
  in >> pid;
  return static_cast<pid_t>(pid);
}

/// The output file of the run that holds at `hold_path` (the second word).
inline std::string HolderOutput(const std::string& hold_path) {
  std::ifstream in(hold_path);
  long pid = -1;
  std::string out;
  in >> pid >> out;
  return out;
}

/// Waits until `log` contains `text` while `pid` runs.
inline bool WaitForLog(const std::string& log, const std::string& text, pid_t pid) {
  return WaitUntil([&] { return ReadAll(log).find(text) != std::string::npos; }, pid);
}

/// The line a held run prints once a stop signal reached it.
inline const char* kHoldSawStop = "slung: test hold: stop requested";

}  // namespace slung::testing
