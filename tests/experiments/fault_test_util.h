#pragma once

// Helpers of the fault tests: running `slung`, reading a file's status.
#include <chrono>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "child_test_util.h"
#include "hdf5_reader.h"
#include "hdf5_test_util.h"

namespace slung::experiments::fault {

inline const std::string kSlung = SLUNG_EXECUTABLE;
inline const std::vector<std::string> kKane = {"--set", "plant=kane"};

inline std::string Quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string Command(const std::vector<std::string>& args) {
  std::string command = kSlung;
  for (const auto& a : args) command += " " + Quote(a);
  return command;
}

inline std::string Slung(const std::vector<std::string>& args, int* code) {
  return slung::testing::RunCommand(Command(args), code);
}

inline std::vector<std::string> Cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

/// The status of a file that must open, or "<unreadable: …>".
inline std::string StatusOf(const std::string& path) {
  try {
    Hdf5Reader reader(path);
    return reader.Attribute("/", "status").value_or("<none>");
  } catch (const std::exception& e) {
    return std::string("<unreadable: ") + e.what() + ">";
  }
}

/// `slung ARGS` as a child (output to `log`), held at `hold` ("T:PATH") if given.
inline pid_t Spawn(const std::vector<std::string>& args, const std::string& log, const std::string& hold = "") {
  return slung::testing::SpawnChild(kSlung, args, log, hold);
}

/// Runs `slung ARGS` held at its first step (the wall limit is checked only
/// after the hold) for at least `held_ms` of wall time, so that a
/// --max-wall-s below it is reached there however fast or slow the run (the
/// sleep bounds the wall time from below: it races nothing).
/// Returns the output; *code gets the exit code.
inline std::string SlungHeld(const std::vector<std::string>& args, int held_ms, const std::string& log,
                             int* code) {
  const std::string hold = log + ".hold";
  const pid_t pid = Spawn(args, log, "0:" + hold);
  if (slung::testing::WaitForHold(hold, pid)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(held_ms));
    std::filesystem::remove(hold);
  }
  *code = slung::testing::WaitChild(pid);
  return slung::testing::ReadAll(log);
}

}  // namespace slung::experiments::fault
