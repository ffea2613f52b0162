#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "config_options.h"
#include "experiment.h"
#include "run_command.h"

namespace slung::python {

/// A configuration as `slung config` builds it, with what went wrong.
struct BuiltConfig {
  int code = 0;  ///< exit code of the config pipeline (0, 64, 65, 66)
  std::string messages;
  std::vector<std::string> problems;
  const experiments::Experiment* experiment = nullptr;
  toml::table config;
};

BuiltConfig Build(const experiments::ConfigOptions& options);

/// The stop flag of a call, set when Ctrl-C reaches Python.
struct StopFlag {
  std::atomic<bool> stop{false};
  std::atomic<int> signal{0};
};

/// A RunRequest for an in-process run: no progress lines, stopped by `flag`.
experiments::RunRequest MakeRequest(const std::string& command_line, StopFlag* flag,
                                    std::ostream* messages);

/// Calls `wait(ms)` with the GIL released until it returns true, checking
/// for signals (Ctrl-C) every 50 ms with the GIL held. On a pending Python
/// exception it sets the stop flag, waits for the work to end and throws
/// pybind11::error_already_set.
void WaitInterruptibly(const std::function<bool(int)>& wait, StopFlag* flag);

void BindRollout(pybind11::module_& m);
void BindEnv(pybind11::module_& m);

}  // namespace slung::python
