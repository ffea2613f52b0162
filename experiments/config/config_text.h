#pragma once

// The text `slung config` prints: the effective configuration as TOML, with
// a commented line for each optional key it leaves unset, so that no key of
// the schema is missing from the listing.

#include <string>
#include <vector>

#include "config_schema.h"
#include "toml_config.h"

namespace slung::experiments {

/// An optional key of a field list (schema::Optional) with what the commented
/// line says of it.
struct OptionalKeyDoc {
  std::string table;  ///< dotted path of its table ("attachment"; "path.segment" in an array of tables)
  std::string key;
  std::string units;  ///< "" when dimensionless
  std::string unset;  ///< what absence means
  bool in_array = false;  ///< a key of each element of the array of tables `table`
};

namespace schema {

/// Collects the OptionalKeyDoc of every optional key, arrays of tables included.
class OptionalDocLister {
 public:
  OptionalDocLister(std::string table, bool in_array, std::vector<OptionalKeyDoc>* docs)
      : table_(std::move(table)), in_array_(in_array), docs_(docs) {}
  template <typename T>
  void Visit(const NameValue<T>&) {}
  template <typename E>
  void Visit(const NamedChoice<E>&) {}
  template <typename T>
  void Visit(const OptionalValue<T>& f) {
    docs_->push_back({table_, f.key, f.units, f.unset, in_array_});
  }
  template <typename T>
  void Visit(const NamedTable<T>& t) {
    OptionalDocLister sub(Join(t.key), false, docs_);
    SerializeFields(&sub, t.value, 0);
  }
  template <typename T>
  void Visit(const NamedTableArray<T>& t) {
    OptionalDocLister sub(Join(t.key), true, docs_);
    T element{};
    SerializeFields(&sub, &element, 0);
  }

 private:
  std::string Join(const char* key) const { return table_.empty() ? key : table_ + "." + key; }
  std::string table_;
  bool in_array_;
  std::vector<OptionalKeyDoc>* docs_;
};

/// The optional keys of `Config`'s field list.
template <typename Config>
std::vector<OptionalKeyDoc> OptionalKeyDocs() {
  std::vector<OptionalKeyDoc> docs;
  OptionalDocLister l("", false, &docs);
  Config config{};
  SerializeFields(&l, &config, 0);
  return docs;
}

}  // namespace schema

/// The optional keys of the experiments' config structs (ClosedLoopConfig
/// and LabConfig), with their units and meaning.
std::vector<OptionalKeyDoc> ExperimentOptionalKeyDocs();

/// `config` as ToTomlText prints it, plus, at the end of each table, a
/// commented line for each optional key of that table that `config` leaves
/// unset:
///
///   # below_cm_m = <m>  (optional; unset: each quad keeps its own attachment_m)
///
/// The keys are those of `optional` (Experiment::OptionalConfig), described
/// by `docs`, and the keys of `docs` inside an array of tables printed in
/// `config` (e.g. each [[path.segment]]'s leave_time_s). Parsing the text
/// gives `config` back: the other lines are ToTomlText's.
std::string ConfigText(const toml::table& config, const toml::table& optional,
                       const std::vector<OptionalKeyDoc>& docs);

}  // namespace slung::experiments
