#pragma once

// A struct lists each of its fields once, in a `Serialize` member next to the
// fields (as Drake's DRAKE_NVP name-value pairs):
//
//   struct SimulatorConfig {
//     double accuracy = 1e-8;
//     template <typename Archive>
//     void Serialize(Archive* a) {
//       a->Visit(schema::Field("accuracy", &accuracy, "(relative)", schema::Positive()));
//     }
//   };
//
// This header holds the pieces of such a list and knows no file format: a
// field's key, value, units and check; optional keys (no sentinel value);
// choices among named values; sub-tables, arrays of tables and groups of
// fields. Archives visit the list: the TOML archive of experiments/config
// reads and writes configuration files through it, KeyLister lists the keys,
// and CheckFields runs the checks on values built in code (a constructor's
// validation), so a key, its default and its check are written once.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "number_format.h"

namespace slung::schema {

/// The check of one numeric field. A value that fails it is reported with the
/// key, the value, the units and the fix (a reading archive then keeps the
/// field's default). On a vector, kPositive and kNonNegative check each element.
struct Check {
  enum class Kind { kFinite, kPositive, kNonNegative, kPeriod, kInterval, kRange, kBound };
  Kind kind = Kind::kFinite;
  double low = -std::numeric_limits<double>::infinity();  ///< kInterval: value > low; kRange: >=
  double high = std::numeric_limits<double>::infinity();  ///< kInterval: value < high; kRange: <=
  /// kInterval: the message after "= v units; "; kRange: after "[low, high] "; kBound: after "> 0; ".
  std::string fix;
  /// Checked by the struct's own Validate() (whose messages name the key in
  /// the struct's words), not by an archive while it reads.
  bool in_validate = false;
  Check InValidate() const {
    Check c = *this;
    c.in_validate = true;
    return c;
  }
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
/// An integer in [low, high], else "= value must be in [low, high] fix".
inline Check InRange(double low, double high, std::string fix) {
  return {Check::Kind::kRange, low, high, std::move(fix)};
}
/// An upper bound: > 0, where +inf (TOML `inf`) is the absent bound, else
/// "= value units; it must be > 0; fix" (e.g. "use inf for no cap").
inline Check Bound(std::string fix) {
  return {Check::Kind::kBound, 0.0, std::numeric_limits<double>::infinity(), std::move(fix)};
}

/// A named field: its key, a pointer to its value, its units (printed in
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

/// A key without a default: absent means absent (no sentinel value). The
/// defaults table omits it while unset; a value that fails its check leaves
/// it unset and names the fix. `unset` says what absence means ("no thrust
/// limit"); `slung config` prints it on the key's commented line.
template <typename T>
struct OptionalValue {
  const char* key;
  std::optional<T>* value;
  const char* units;
  Check check;
  const char* unset;
};
template <typename T>
OptionalValue<T> Optional(const char* key, std::optional<T>* value, const char* units = "",
                          Check check = {}, const char* unset = "") {
  return {key, value, units, std::move(check), unset};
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

/// An array of tables `[[key]]`, each element a `T`. A file replaces the
/// array whole, so a missing key of an element takes T{}'s value, and the
/// element's unknown keys are refused by the reader (from T's field list).
template <typename T>
struct NamedTableArray {
  const char* key;
  std::vector<T>* value;
};
template <typename T>
NamedTableArray<T> ArrayOfTables(const char* key, std::vector<T>* value) {
  return {key, value};
}

/// Fields given by a callable `f(archive)`: a table made of fields of other
/// structs (e.g. `enabled` plus a sensor's config) without a struct of its own.
template <typename F>
struct FieldGroup {
  F fields;
  template <typename Archive>
  void Serialize(Archive* a) {
    fields(a);
  }
};
template <typename F>
FieldGroup<F> Group(F fields) {
  return {std::move(fields)};
}

/// Calls `value->Serialize(a)`, or the free `Serialize(a, value)` (found by
/// argument-dependent lookup in T's namespace) for a struct that cannot hold one.
template <typename Archive, typename T>
auto SerializeFields(Archive* a, T* value, int) -> decltype(value->Serialize(a), void()) {
  value->Serialize(a);
}
template <typename Archive, typename T>
void SerializeFields(Archive* a, T* value, long) {
  Serialize(a, value);
}

/// Lists the dotted path of every field ("simulator.accuracy"), optional keys
/// included; an array of tables is one key ("quadrotor"), replaced whole.
class KeyLister {
 public:
  KeyLister(std::string prefix, std::vector<std::string>* keys)
      : prefix_(std::move(prefix)), keys_(keys) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    keys_->push_back(prefix_ + f.key);
  }
  template <typename T>
  void Visit(const OptionalValue<T>& f) {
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
  template <typename T>
  void Visit(const NamedTableArray<T>& t) {
    keys_->push_back(prefix_ + t.key);
  }

 private:
  std::string prefix_;
  std::vector<std::string>* keys_;
};

/// The dotted key paths of `Config`, each prefixed by `prefix`.
template <typename Config>
std::vector<std::string> ConfigKeys(const std::string& prefix = "") {
  std::vector<std::string> keys;
  KeyLister l(prefix, &keys);
  Config config{};
  SerializeFields(&l, &config, 0);
  return keys;
}

/// Lists the dotted path of every field whose check is a Bound (where +inf
/// is a value); arrays of tables are not entered.
class BoundKeyLister {
 public:
  BoundKeyLister(std::string prefix, std::vector<std::string>* keys) : prefix_(std::move(prefix)), keys_(keys) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    if (f.check.kind == Check::Kind::kBound) keys_->push_back(prefix_ + f.key);
  }
  template <typename T>
  void Visit(const OptionalValue<T>& f) {
    if (f.check.kind == Check::Kind::kBound) keys_->push_back(prefix_ + f.key);
  }
  template <typename E>
  void Visit(const NamedChoice<E>&) {}
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    BoundKeyLister sub(prefix_ + t.key + ".", keys_);
    SerializeFields(&sub, t.value, 0);
  }
  template <typename T>
  void Visit(const NamedTableArray<T>&) {}

 private:
  std::string prefix_;
  std::vector<std::string>* keys_;
};

/// The Bound keys of `Config` (BoundKeyLister), each prefixed by `prefix`.
template <typename Config>
std::vector<std::string> BoundKeys(const std::string& prefix = "") {
  std::vector<std::string> keys;
  BoundKeyLister l(prefix, &keys);
  Config config{};
  SerializeFields(&l, &config, 0);
  return keys;
}

/// The problem with the number `x` of field `key` under `check`, "" when it
/// passes, for a value built in code (so possibly NaN or inf): "key = x units;
/// it must be finite and > 0" for kPositive, the check's fix for an interval.
std::string CheckProblem(const std::string& key, double x, const std::string& units, const Check& check);

/// Runs every field's check (CheckProblem) on a struct's current values, with
/// each key's dotted path: "quadrotor[2].mass_kg" (arrays counted from 1).
class FieldChecker {
 public:
  FieldChecker(std::string prefix, std::vector<std::string>* problems)
      : prefix_(std::move(prefix)), problems_(problems) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    Run(f.key, *f.value, f.units, f.check);
  }
  template <typename T>
  void Visit(const OptionalValue<T>& f) {
    if (f.value->has_value()) Run(f.key, **f.value, f.units, f.check);
  }
  template <typename E>
  void Visit(const NamedChoice<E>&) {}
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    FieldChecker sub(prefix_ + t.key + ".", problems_);
    SerializeFields(&sub, t.value, 0);
  }
  template <typename T>
  void Visit(const NamedTableArray<T>& t) {
    for (std::size_t i = 0; i < t.value->size(); ++i) {
      FieldChecker sub(prefix_ + t.key + "[" + std::to_string(i + 1) + "].", problems_);
      SerializeFields(&sub, &(*t.value)[i], 0);
    }
  }

 private:
  void Run(const std::string& key, double x, const char* units, const Check& check) {
    const std::string p = CheckProblem(prefix_ + key, x, units, check);
    if (!p.empty()) problems_->push_back(p);
  }
  void Run(const std::string& key, int x, const char* units, const Check& check) {
    if (check.kind == Check::Kind::kRange) Run(key, static_cast<double>(x), units, check);
  }
  template <int N>
  void Run(const std::string& key, const Eigen::Matrix<double, N, 1>& x, const char* units, const Check& check) {
    if (check.kind != Check::Kind::kPositive && check.kind != Check::Kind::kNonNegative) return;
    for (Eigen::Index i = 0; i < x.size(); ++i) Run(key + "[" + std::to_string(i + 1) + "]", x(i), units, check);
  }
  // Strings, booleans, 64-bit integers, matrices and arrays carry no numeric check.
  template <typename T>
  void Run(const std::string&, const T&, const char*, const Check&) {}

  std::string prefix_;
  std::vector<std::string>* problems_;
};

/// Every problem of `value`'s field checks (empty when all pass), keys
/// prefixed by `prefix`.
template <typename T>
std::vector<std::string> CheckFields(T value, const std::string& prefix = "") {
  std::vector<std::string> problems;
  FieldChecker c(prefix, &problems);
  SerializeFields(&c, &value, 0);
  return problems;
}

}  // namespace slung::schema
