#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "toml_config.h"

namespace slung::experiments {

/// Thrown by ConfigBuilder::MergeFile when the file does not exist.
class ConfigFileNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds an experiment's effective configuration in layers:
///
///   defaults ← MergeFile(--config FILE.toml) ← Set("key.path=value")... ← SetValue(--t-final, --seed)
///
/// The defaults fix the schema: an override of a key absent from the defaults
/// is an error naming the key and listing the valid keys of its table; an
/// override must have the default's type (an integer is accepted, and stored,
/// as a float where the default is a float; arrays are replaced whole, their
/// elements typed like the default's first element). Every number of the
/// result must be finite (TOML allows nan and inf), except +inf at an upper
/// bound of `[simulator]` (`max_step_size = inf`: no cap). Problems are collected,
/// not thrown, so one run reports all of them; TOML syntax errors (including
/// duplicated keys) are reported as "FILE:LINE:COLUMN: …".
///
/// Printing the result (operator<< of toml::table) gives TOML that, passed
/// back as --config, reproduces the same configuration: floats are printed
/// in shortest round-trip form.
///
/// Optional keys have no default: absent means absent. `optional` holds one
/// value of each such key's type (an empty array: any array); a layer may set
/// the key, and the result then holds it.
class ConfigBuilder {
 public:
  explicit ConfigBuilder(toml::table defaults, toml::table optional = {});

  /// Merges the TOML file at `path`. Throws ConfigFileNotFound when it is
  /// missing; syntax and schema problems are collected in errors().
  void MergeFile(const std::string& path);
  /// Parses `text` as TOML and merges it, naming `source` in messages. Text
  /// with a NUL or a non-ASCII byte is refused before parsing (toml++ 3.3
  /// aborts or reaches undefined behaviour on some such inputs; the fuzzer
  /// found both), so config files are ASCII.
  void MergeText(const std::string& text, const std::string& source);
  /// Merges `overrides`, naming `source` in messages.
  void MergeTable(const toml::table& overrides, const std::string& source);
  /// Applies "key.path=value". The value is parsed as a TOML value
  /// (1.5, 3, true, "text", [1, 2], {a = 1}); text that is not valid TOML is
  /// taken as a bare string. Throws std::invalid_argument when `assignment`
  /// has no '=' or an empty key (a usage error).
  void Set(const std::string& assignment, const std::string& source = "--set");
  /// Sets a number at `key_path` (for --t-final, --seed).
  void SetNumber(const std::string& key_path, double value, const std::string& source);
  void SetInteger(const std::string& key_path, std::int64_t value, const std::string& source);

  /// Every problem found so far, plus non-finite numbers anywhere in the config.
  std::vector<std::string> Errors() const;
  const toml::table& config() const { return config_; }

 private:
  void SetNode(const std::string& key_path, const toml::node& value, const std::string& source);
  void MergeInto(toml::table& target, const toml::table& overrides, const std::string& prefix,
                 const std::string& source, bool lines);

  bool AddOptional(toml::table& target, const std::string& key, const std::string& path);

  toml::table config_;
  toml::table optional_;
  std::vector<std::string> errors_;
};

/// The dotted paths of every leaf (non-table) key of `table`, prefixed by `prefix`.
std::vector<std::string> LeafKeyPaths(const toml::table& table, const std::string& prefix = "");

/// "float", "integer", "string", "boolean", "array", "table", …
std::string TomlTypeName(toml::node_type type);

/// A node's value as TOML text, e.g. 1.5, "abc", [1, 2].
std::string TomlValueText(const toml::node& node);

/// The config as TOML text.
std::string ToTomlText(const toml::table& table);

/// The text `slung config` prints: ToTomlText plus a commented line for each
/// unset key of `optional` (Experiment::OptionalConfig), described by
/// ExperimentOptionalKeyDocs; see config_text.h.
std::string ConfigText(const toml::table& config, const toml::table& optional);

}  // namespace slung::experiments
