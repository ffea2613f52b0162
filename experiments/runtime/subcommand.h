#pragma once

#include <string>

namespace CLI {
class App;
}

namespace slung::experiments {

/// One subcommand of `slung` (`run`, `config`, `campaign`, ...): the
/// interface every subcommand implements, wherever it lives (the CLI, the
/// campaign and the viewer rooms), so that SlungMain walks one table.
///
/// SlungMain calls Add() on each entry in table order (the order of
/// `slung --help`), parses the command line, and calls Run() on the one entry
/// whose name() the user chose. The options Add() registers are bound to
/// members, so Run() reads them after the parse.
class Subcommand {
 public:
  virtual ~Subcommand() = default;
  /// The word after `slung`.
  virtual std::string name() const = 0;
  /// Adds `slung name()` with its options and help text to `app`.
  virtual void Add(CLI::App* app) = 0;
  /// Runs the parsed subcommand; returns the process exit code (exit_codes.h).
  virtual int Run() = 0;
};

}  // namespace slung::experiments
