#pragma once

// A config struct lists each field once, in a `Serialize` member:
//
//   template <typename Archive>
//   void Serialize(Archive* a) {
//     a->Visit(Field("accuracy", &accuracy, "(relative)", Positive()));
//     a->Visit(Choice("mode", &mode, {{"off", Mode::kOff}, {"force", Mode::kForce}}));
//   }
//
// (as Drake's DRAKE_NVP name-value pairs). Small visitors then give what the
// pipeline needs from that one list: the defaults table (DefaultsTable), the
// reader that collects every problem (ReadConfig) and the dotted key list
// (ConfigKeys). Rules that involve more than one field live in the struct's
// Validate().

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "config_reader.h"
#include "toml_config.h"

namespace slung::experiments::schema {

/// The check of one numeric field. Out-of-range values are reported with the
/// key, the value, the units and the fix, and the field keeps its default.
struct Check {
  enum class Kind { kFinite, kPositive, kNonNegative, kPeriod, kInterval };
  Kind kind = Kind::kFinite;
  double low = -std::numeric_limits<double>::infinity();  ///< kInterval: value > low
  double high = std::numeric_limits<double>::infinity();  ///< kInterval: value < high
  std::string fix;                                         ///< kInterval: the message after "= v units; "
};
inline Check Finite() { return {}; }
inline Check Positive() { return {Check::Kind::kPositive}; }
inline Check NonNegative() { return {Check::Kind::kNonNegative}; }
/// A sampling period: >= 1e-6 s.
inline Check Period() { return {Check::Kind::kPeriod}; }
/// low < value < high, else "= value units; fix".
inline Check Between(double low, double high, std::string fix) {
  return {Check::Kind::kInterval, low, high, std::move(fix)};
}

/// A named field: its TOML key, a pointer to its value, its units (printed in
/// messages; "" when dimensionless) and its check.
template <typename T>
struct NameValue {
  const char* key;
  T* value;
  const char* units;
  Check check;
};
template <typename T>
NameValue<T> Field(const char* key, T* value, const char* units = "", Check check = {}) {
  return {key, value, units, std::move(check)};
}

/// A field stored as an enum and written as one of a few strings.
template <typename E>
struct NamedChoice {
  const char* key;
  E* value;
  std::vector<std::pair<std::string, E>> names;
};
template <typename E>
NamedChoice<E> Choice(const char* key, E* value, std::vector<std::pair<std::string, E>> names) {
  return {key, value, std::move(names)};
}

/// A sub-table `[key]` whose fields are `value`'s own Serialize.
template <typename T>
struct NamedTable {
  const char* key;
  T* value;
};
template <typename T>
NamedTable<T> Table(const char* key, T* value) {
  return {key, value};
}

/// Calls `value->Serialize(a)`, or the free `Serialize(a, value)` (found by
/// argument-dependent lookup in this namespace) for structs of other layers.
template <typename Archive, typename T>
auto SerializeFields(Archive* a, T* value, int) -> decltype(value->Serialize(a), void()) {
  value->Serialize(a);
}
template <typename Archive, typename T>
void SerializeFields(Archive* a, T* value, long) {
  Serialize(a, value);
}

/// Writes every field's current value into a TOML table.
class TableWriter {
 public:
  explicit TableWriter(toml::table* out) : out_(out) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    Put(f.key, *f.value);
  }
  template <typename E>
  void Visit(const NamedChoice<E>& c) {
    for (const auto& [name, value] : c.names) {
      if (value == *c.value) out_->insert_or_assign(c.key, name);
    }
  }
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    toml::table sub;
    TableWriter w(&sub);
    SerializeFields(&w, t.value, 0);
    out_->insert_or_assign(t.key, std::move(sub));
  }

 private:
  void Put(const char* key, double v) { out_->insert_or_assign(key, v); }
  void Put(const char* key, bool v) { out_->insert_or_assign(key, v); }
  void Put(const char* key, std::int64_t v) { out_->insert_or_assign(key, v); }
  void Put(const char* key, const std::string& v) { out_->insert_or_assign(key, v); }
  template <int N>
  void Put(const char* key, const Eigen::Matrix<double, N, 1>& v) {
    toml::array a;
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
    out_->insert_or_assign(key, std::move(a));
  }
  toml::table* out_;
};

/// Reads every field from a table (defaults already merged), keeping the
/// field's default and recording a problem for each bad value.
class TableReader {
 public:
  explicit TableReader(const ConfigReader& in) : in_(in) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    Read(f.key, f.units, f.check, f.value);
  }
  template <typename E>
  void Visit(const NamedChoice<E>& c) {
    std::vector<std::string> allowed;
    std::string current;
    for (const auto& [name, value] : c.names) {
      allowed.push_back(name);
      if (value == *c.value) current = name;
    }
    const std::string got = in_.String(c.key, current, allowed);
    for (const auto& [name, value] : c.names) {
      if (name == got) *c.value = value;
    }
  }
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    TableReader r(in_.Table(t.key));
    SerializeFields(&r, t.value, 0);
  }

 private:
  void Read(const char* key, const std::string& units, const Check& check, double* v) const;
  void Read(const char* key, const std::string&, const Check&, bool* v) const {
    *v = in_.Boolean(key, *v);
  }
  void Read(const char* key, const std::string&, const Check&, std::int64_t* v) const {
    *v = in_.Integer(key, *v);
  }
  void Read(const char* key, const std::string&, const Check&, std::string* v) const {
    *v = in_.String(key, *v, {});
  }
  template <int N>
  void Read(const char* key, const std::string&, const Check&, Eigen::Matrix<double, N, 1>* v) const {
    *v = in_.Vector(key, Eigen::VectorXd(*v));
  }
  // Owned: a sub-table's reader is a temporary of its parent's Visit.
  const ConfigReader in_;
};

/// Lists the dotted path of every field ("simulator.accuracy").
class KeyLister {
 public:
  KeyLister(std::string prefix, std::vector<std::string>* keys)
      : prefix_(std::move(prefix)), keys_(keys) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    keys_->push_back(prefix_ + f.key);
  }
  template <typename E>
  void Visit(const NamedChoice<E>& c) {
    keys_->push_back(prefix_ + c.key);
  }
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    KeyLister sub(prefix_ + t.key + ".", keys_);
    SerializeFields(&sub, t.value, 0);
  }

 private:
  std::string prefix_;
  std::vector<std::string>* keys_;
};

/// The TOML of a config struct's current values (its defaults when `config`
/// is default-constructed).
template <typename Config>
toml::table DefaultsTable(Config config = Config{}) {
  toml::table t;
  TableWriter w(&t);
  SerializeFields(&w, &config, 0);
  return t;
}

/// Reads `Config` from the table `in`; every problem goes to `in`'s list.
template <typename Config>
Config ReadConfig(const ConfigReader& in, Config config = Config{}) {
  TableReader r(in);
  SerializeFields(&r, &config, 0);
  return config;
}

/// The dotted key paths of `Config`, each prefixed by `prefix`.
template <typename Config>
std::vector<std::string> ConfigKeys(const std::string& prefix = "") {
  std::vector<std::string> keys;
  KeyLister l(prefix, &keys);
  Config config{};
  SerializeFields(&l, &config, 0);
  return keys;
}

}  // namespace slung::experiments::schema
