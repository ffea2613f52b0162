#pragma once

// The TOML archive of the field lists of name_value.h: a struct's one
// `Serialize` member (see name_value.h) gives what the configuration pipeline
// needs: the defaults table (DefaultsTable), the prototypes of the optional
// keys (OptionalTable) and the reader that collects every problem
// (ReadConfig); name_value.h's ConfigKeys gives the dotted key list. Rules
// that involve more than one field live in the struct's Validate(), or, for a
// table read from a file, in its `CheckRules(const ConfigReader&)`, which the
// reader calls after reading the table's fields.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "config_reader.h"
#include "name_value.h"
#include "toml_config.h"

namespace slung::experiments {
/// A TOML array of the vector's components.
toml::array TomlArray(const Eigen::VectorXd& v);
}  // namespace slung::experiments

namespace slung::experiments::schema {

// The field lists' pieces (Field, Check, Optional, Table, KeyLister, ...):
// experiments code names them schema::Field as the library structs do.
using namespace slung::schema;  // NOLINT(build/namespaces)

/// Calls `value.CheckRules(in)` when T has it.
template <typename T>
auto RunCheckRules(const T& v, const ConfigReader& in, int) -> decltype(v.CheckRules(in), void()) { v.CheckRules(in); }
template <typename T>
void RunCheckRules(const T&, const ConfigReader&, long) {}

/// Fields given by a callable `fields(archive)` (as schema::Group), with the
/// rules between them, `rules(in)`, which the reader runs after reading them
/// as it runs a table's CheckRules.
template <typename F, typename R>
struct CheckedFieldGroup {
  F fields;
  R rules;
  template <typename Archive>
  void Serialize(Archive* a) {
    fields(a);
  }
  void CheckRules(const ConfigReader& in) const { rules(in); }
};
template <typename F, typename R>
CheckedFieldGroup<F, R> CheckedGroup(F fields, R rules) {
  return {std::move(fields), std::move(rules)};
}

/// Puts `sub` at `key` of `out`, adding its entries to a table already there.
void Merge(toml::table* out, const char* key, toml::table sub);

/// Writes every field's current value into a TOML table (unset optional keys
/// are left out).
class TableWriter {
 public:
  explicit TableWriter(toml::table* out) : out_(out) {}
  template <typename T>
  void Visit(const NameValue<T>& f) {
    Put(f.key, *f.value);
  }
  template <typename T>
  void Visit(const OptionalValue<T>& f) {
    if (f.value->has_value()) Put(f.key, **f.value);
  }
  template <typename E>
  void Visit(const NamedChoice<E>& c) {
    for (const auto& [name, value] : c.names) {
      if (value == *c.value) out_->insert_or_assign(c.key, name);
    }
  }
  // A second visit of the same table adds its fields.
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    Merge(out_, t.key, Write(t.value));
  }
  template <typename T>
  void Visit(const NamedTableArray<T>& t) {
    toml::array elements;
    for (T& element : *t.value) elements.push_back(Write(&element));
    out_->insert_or_assign(t.key, std::move(elements));
  }

 private:
  template <typename T>
  static toml::table Write(T* value) {
    toml::table sub;
    TableWriter w(&sub);
    SerializeFields(&w, value, 0);
    return sub;
  }
  // double, bool, std::int64_t, std::string (std::uint64_t and int above).
  template <typename T>
  void Put(const char* key, const T& v) {
    out_->insert_or_assign(key, v);
  }
  void Put(const char* key, int v) { out_->insert_or_assign(key, static_cast<std::int64_t>(v)); }
  void Put(const char* key, std::uint64_t v) { out_->insert_or_assign(key, static_cast<std::int64_t>(v)); }
  void Put(const char* key, const std::vector<double>& v);
  void Put(const char* key, const std::vector<std::string>& v);
  void Put(const char* key, const std::vector<Eigen::Vector3d>& v);
  /// An inertia as its diagonal (the reader also takes a full 3x3 matrix).
  void Put(const char* key, const Eigen::Matrix3d& v) { Put(key, Eigen::Vector3d(v.diagonal())); }
  template <int N>
  void Put(const char* key, const Eigen::Matrix<double, N, 1>& v) {
    out_->insert_or_assign(key, TomlArray(v));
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
  template <typename T>
  void Visit(const OptionalValue<T>& f) {
    if (!in_.Has(f.key)) return;
    T v = f.value->value_or(T{});
    const std::size_t before = in_.problem_count();
    Read(f.key, f.units, f.check, &v);
    if (in_.problem_count() == before) *f.value = std::move(v);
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
    ReadTable(in_.Table(t.key), t.value);
  }
  template <typename T>
  void Visit(const NamedTableArray<T>& t) {
    const std::vector<ConfigReader> elements = in_.TableArray(t.key);
    if (elements.empty()) in_.Problem(t.key, "no [[" + in_.Path(t.key) + "]] tables; give at least one");
    const std::vector<std::string> keys = ConfigKeys<T>();
    t.value->clear();
    for (const ConfigReader& e : elements) {
      e.CheckKnownKeys(keys);
      t.value->emplace_back();
      ReadTable(e, &t.value->back());
    }
  }

  /// Reads `value`'s fields from `in`, then its CheckRules.
  template <typename T>
  static void ReadTable(const ConfigReader& in, T* value) {
    TableReader r(in);
    SerializeFields(&r, value, 0);
    RunCheckRules(*value, in, 0);
  }

 private:
  void Read(const char* key, const std::string& units, const Check& check, double* v) const;
  void Read(const char* key, const std::string&, const Check& check, int* v) const;
  using Units = const std::string&;
  void Read(const char* key, Units, const Check&, bool* v) const { *v = in_.Boolean(key, *v); }
  void Read(const char* key, Units, const Check&, std::int64_t* v) const { *v = in_.Integer(key, *v); }
  /// An integer >= 0 (a seed).
  void Read(const char* key, Units, const Check&, std::uint64_t* v) const;
  void Read(const char* key, Units, const Check&, std::string* v) const { *v = in_.String(key, *v, {}); }
  void Read(const char* key, Units, const Check&, std::vector<double>* v) const {
    *v = in_.Each(key, *v, [](const ConfigReader& r, const std::string& k) { return r.Number(k, 0.0); });
  }
  void Read(const char* key, Units, const Check&, std::vector<std::string>* v) const {
    *v = in_.Each(key, *v, [](const ConfigReader& r, const std::string& k) { return r.String(k, "", {}); });
  }
  void Read(const char* key, Units, const Check&, std::vector<Eigen::Vector3d>* v) const {
    *v = in_.Each(key, *v, [](const ConfigReader& r, const std::string& k) {
      return Eigen::Vector3d(r.Vector(k, Eigen::VectorXd::Zero(3)));
    });
  }
  void Read(const char* key, Units, const Check&, Eigen::Matrix3d* v) const { *v = in_.Inertia(key, *v); }
  template <int N>
  void Read(const char* key, const std::string&, const Check& check, Eigen::Matrix<double, N, 1>* v) const {
    const Eigen::VectorXd x = in_.Vector(key, Eigen::VectorXd(*v));
    CheckElements(key, check, x);
    *v = x;
  }
  // Reports each element that fails a kPositive or kNonNegative check.
  void CheckElements(const char* key, const Check& check, const Eigen::VectorXd& x) const;
  // Owned: a sub-table's reader is a temporary of its parent's Visit.
  const ConfigReader in_;
};

/// Writes one value of each optional key's type (an empty array: any array):
/// ConfigBuilder's `optional` prototypes.
class OptionalWriter {
 public:
  explicit OptionalWriter(toml::table* out) : out_(out) {}
  template <typename T>
  void Visit(const NameValue<T>&) {}
  template <typename E>
  void Visit(const NamedChoice<E>&) {}
  template <typename T>
  void Visit(const NamedTableArray<T>&) {}
  void Visit(const OptionalValue<double>& f) { out_->insert_or_assign(f.key, 1.0); }
  void Visit(const OptionalValue<std::vector<double>>& f) { out_->insert_or_assign(f.key, toml::array{}); }
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    toml::table sub;
    OptionalWriter w(&sub);
    SerializeFields(&w, t.value, 0);
    if (!sub.empty()) Merge(out_, t.key, std::move(sub));
  }

 private:
  toml::table* out_;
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

/// The prototypes of `Config`'s optional keys (see OptionalWriter).
template <typename Config>
toml::table OptionalTable() {
  toml::table t;
  OptionalWriter w(&t);
  Config config{};
  SerializeFields(&w, &config, 0);
  return t;
}

/// Reads `Config` from the table `in`; every problem goes to `in`'s list.
template <typename Config>
Config ReadConfig(const ConfigReader& in, Config config = Config{}) {
  TableReader::ReadTable(in, &config);
  return config;
}

}  // namespace slung::experiments::schema
