#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include "text_format.h"
#include "toml_config.h"

namespace slung::experiments {

/// Reads typed values out of a TOML table, collecting every problem (with the
/// key path, the value and the fix) instead of stopping at the first, so one
/// validation pass reports everything wrong with a configuration.
class ConfigReader {
 public:
  ConfigReader(const toml::table& table, std::string prefix, std::vector<std::string>* problems)
      : table_(table), prefix_(std::move(prefix)), problems_(problems) {}

  /// A finite number; with `allow_infinity`, +inf too (an absent bound).
  double Number(const std::string& key, double fallback, bool allow_infinity = false) const;
  std::int64_t Integer(const std::string& key, std::int64_t fallback) const;
  bool Boolean(const std::string& key, bool fallback) const;
  std::string String(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  /// A fixed-length array of finite numbers.
  Eigen::VectorXd Vector(const std::string& key, const Eigen::VectorXd& fallback) const;
  /// An array of any length, each element read by `read(reader, "key[i]")`
  /// (counted from 1); `fallback` when the key is missing or any element is bad.
  template <typename T, typename Read>
  std::vector<T> Each(const std::string& key, const std::vector<T>& fallback, Read read) const {
    std::vector<T> v;
    const bool ok = ForEachElement(key, [&](const ConfigReader& r, const std::string& k) { v.push_back(read(r, k)); });
    return ok ? v : fallback;
  }
  /// A 3-array (diagonal) or a 3×3 array of arrays (full matrix).
  Eigen::Matrix3d Inertia(const std::string& key, const Eigen::Matrix3d& fallback) const;

  bool Has(const std::string& key) const { return table_.contains(key); }
  /// Sub-table reader (missing table → reads fall back to defaults).
  ConfigReader Table(const std::string& key) const;
  /// The array of tables at `key` (empty when missing), each named `key[i]`
  /// counted from 1.
  std::vector<ConfigReader> TableArray(const std::string& key) const;

  /// Reports every key of this table that `allowed` lacks (arrays of tables
  /// are replaced whole by the config pipeline, so their elements' keys are
  /// checked here).
  void CheckKnownKeys(const std::vector<std::string>& allowed) const;

  void Problem(const std::string& key, const std::string& message) const;
  /// The number of problems recorded so far (by every reader of the list).
  std::size_t problem_count() const { return problems_->size(); }
  std::string Path(const std::string& key) const {
    return key.empty() ? prefix_ : prefix_.empty() ? key : prefix_ + "." + key;
  }

 private:
  // Calls `read(reader, element_key)` for each element of the array at
  // `key`; false when the key is missing, is not an array (reported) or an
  // element had a problem.
  bool ForEachElement(const std::string& key,
                      const std::function<void(const ConfigReader&, const std::string&)>& read) const;

  const toml::table& table_;
  std::string prefix_;
  std::vector<std::string>* problems_;
};


}  // namespace slung::experiments
