#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <gtest/gtest.h>

namespace slung::testing {

/// A fresh empty directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("slung_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// Fails the current test when `status` (of waitpid, system or pclose) is an
/// abort or a crash: exit 134 or 139 (a shell's report of SIGABRT, SIGSEGV) or
/// death by either signal. No command may end in an uncaught exception, a
/// failed assertion or a stack overflow, whatever the test expects of it.
inline void ExpectNoAbort(int status, const std::string& what) {
  const bool aborted = (WIFEXITED(status) && (WEXITSTATUS(status) == 134 || WEXITSTATUS(status) == 139)) ||
                       (WIFSIGNALED(status) && (WTERMSIG(status) == SIGABRT || WTERMSIG(status) == SIGSEGV));
  if (aborted) ADD_FAILURE() << "aborted or crashed (exit 134/139, SIGABRT/SIGSEGV): " << what;
}

/// Runs `command` through the shell and returns its stdout (stderr merged
/// when `merge_stderr`); *exit_status gets the exit code.
inline std::string RunCommand(const std::string& command, int* exit_status,
                              bool merge_stderr = true) {
  const std::string full = command + (merge_stderr ? " 2>&1" : "");
  FILE* pipe = ::popen(full.c_str(), "r");
  std::string out;
  if (pipe == nullptr) {
    *exit_status = -1;
    return out;
  }
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) out.append(buffer, n);
  const int status = ::pclose(pipe);
  ExpectNoAbort(status, command + "\n" + out);
  *exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace slung::testing
