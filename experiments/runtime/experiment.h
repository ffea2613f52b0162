#pragma once

#include <string>
#include <vector>

#include "toml_config.h"

namespace slung::experiments {

class RunContext;

/// A named, configurable simulation run by `slung run NAME`.
///
/// The configuration is a TOML table. DefaultConfig() lists every key the
/// experiment reads with its default value (the command line accepts no other
/// key, and each key's type is the type of its default); Validate() reports
/// every out-of-range value; Run() builds the diagram from a validated
/// configuration, logs into context.file() and returns the process exit code
/// (normally RunContext::Simulate's).
///
/// Conventional top-level keys: `t_final_s` (set by --t-final) and `seed`
/// (set by --seed, recorded as the file's `seed` attribute).
class Experiment {
 public:
  virtual ~Experiment() = default;

  virtual std::string name() const = 0;
  /// One line for `slung list`.
  virtual std::string description() const = 0;
  /// Every key with its default value.
  virtual toml::table DefaultConfig() const = 0;
  /// The keys that have no default (absent means absent), each with a value
  /// of its type (an empty array stands for any array); see ConfigBuilder.
  virtual toml::table OptionalConfig() const { return {}; }
  /// All problems of a configuration that already has the default's keys and
  /// types, each naming the key, the value and the fix; empty when valid.
  virtual std::vector<std::string> Validate(const toml::table& config) const = 0;
  /// Runs the experiment; returns a process exit code (see exit_codes.h).
  virtual int Run(const toml::table& config, RunContext& context) const = 0;
};

}  // namespace slung::experiments
