#include "campaign_spec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "config_builder.h"
#include "experiment_registry.h"
#include "toml_bounds.h"

namespace slung::experiments::campaign {

namespace {

const std::vector<std::string> kTopLevelKeys = {"experiment", "runs", "seed", "base", "vary", "fleet"};
const std::vector<std::string> kVaryKeys = {"key",   "uniform", "normal", "scale",
                                            "direction", "choice", "grid"};
const std::vector<std::string> kDistributions = {"uniform", "normal", "scale", "direction", "choice", "grid"};

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The node at a dotted key path, or null.
const toml::node* AtPath(const toml::table& table, const std::string& path) {
  return table.at_path(path).node();
}

// Numbers of a scalar or (nested) array node, flattened; false when any
// element is not a number.
bool Numbers(const toml::node& node, std::vector<double>* out, bool clear = true) {
  if (clear) out->clear();
  if (const auto* a = node.as_array()) {
    for (const auto& e : *a) {
      if (!Numbers(e, out, false)) return false;
    }
    return !a->empty();
  }
  if (node.is_boolean() || node.is_string()) return false;
  if (const auto v = node.value<double>()) {
    out->push_back(*v);
    return true;
  }
  return false;
}

struct VaryChecker {
  std::string where;  // "vary[k] (KEY)"
  std::vector<std::string>* problems;
  void Problem(const std::string& field, const std::string& message) const {
    problems->push_back(where + (field.empty() ? "" : "." + field) + ": " + message);
  }
};

// Number of elements the key's value has (1 for a scalar), or 0 when it is
// not numeric (a string, a bool, an array of tables).
int NumericSize(const toml::node& value) {
  std::vector<double> v;
  if (value.is_boolean() || value.is_string()) return 0;
  return Numbers(value, &v) ? static_cast<int>(v.size()) : 0;
}

// Reads a [low, high] pair or a pair of arrays of `size` elements.
bool Range(const toml::node& node, int size, const std::string& field, const VaryChecker& check,
           std::vector<double>* low, std::vector<double>* high) {
  const toml::array* pair = node.as_array();
  if (pair == nullptr || pair->size() != 2 || !Numbers((*pair)[0], low) || !Numbers((*pair)[1], high)) {
    check.Problem(field, "= " + TomlValueText(node) + " is not [low, high]; give two numbers" +
                             (size > 1 ? " or two arrays of " + std::to_string(size) + " numbers" : ""));
    return false;
  }
  if (low->size() != high->size() || (low->size() != 1 && static_cast<int>(low->size()) != size)) {
    check.Problem(field, "has " + std::to_string(low->size()) + " and " + std::to_string(high->size()) +
                             " elements; the key has " + std::to_string(size) +
                             ": give scalars or arrays of that length");
    return false;
  }
  for (std::size_t i = 0; i < low->size(); ++i) {
    if (!((*low)[i] <= (*high)[i])) {
      check.Problem(field, "low " + TomlValueText((*pair)[0]) + " > high " + TomlValueText((*pair)[1]) +
                               "; give low <= high");
      return false;
    }
  }
  return true;
}

void ParseNormal(const toml::node& node, int size, const std::string& name, const VaryChecker& check, Vary* v) {
  v->kind = Vary::Kind::kNormal;
  const toml::table* t = node.as_table();
  if (t == nullptr || !t->contains("mean") || !t->contains("std") || t->size() != 2) {
    check.Problem(name, "= " + TomlValueText(node) + " is not { mean = m, std = s }");
    return;
  }
  if (!Numbers(*t->get("mean"), &v->mean) || !Numbers(*t->get("std"), &v->std)) {
    check.Problem(name, "mean and std must be numbers or arrays of numbers");
    return;
  }
  for (const auto* field : {"mean", "std"}) {
    const auto& x = std::string(field) == "mean" ? v->mean : v->std;
    if (x.size() != 1 && static_cast<int>(x.size()) != size) {
      check.Problem(name + "." + field, "has " + std::to_string(x.size()) + " elements; the key has " +
                                            std::to_string(size));
      return;
    }
  }
  for (double s : v->std) {
    if (!(s >= 0.0)) {
      check.Problem(name + ".std", "= " + TomlValueText(*t->get("std")) + "; a standard deviation must be >= 0");
      return;
    }
  }
}

void ParseDirection(const toml::node& node, int size, const std::string& name, const VaryChecker& check,
                    Vary* v) {
  v->kind = Vary::Kind::kDirection;
  const toml::table* t = node.as_table();
  if (size % 3 != 0) {
    check.Problem(name, "needs a 3-vector key or an array of 3-vectors; the key has " +
                            std::to_string(size) + " elements");
    return;
  }
  if (t == nullptr || (t->contains("scale") == t->contains("norm"))) {
    check.Problem(name, "= " + TomlValueText(node) + "; give { scale = [lo, hi] } or { norm = [lo, hi] }");
    return;
  }
  for (auto&& [k, value] : *t) {
    const std::string key(k.str());
    if (key != "scale" && key != "norm" && key != "horizontal") {
      check.Problem(name + "." + key, "is not a direction field; fields: scale, norm, horizontal");
    }
  }
  v->relative = t->contains("scale");
  v->horizontal = (*t)["horizontal"].value<bool>().value_or(false);
  const std::string field = v->relative ? "scale" : "norm";
  if (Range(*t->get(field), 1, name + "." + field, check, &v->low, &v->high) &&
      (v->low.size() != 1 || v->low[0] < 0.0)) {
    check.Problem(name + "." + field, "must be two numbers 0 <= low <= high");
  }
}

void ParseDistribution(const toml::table& entry, const std::string& name, const toml::node& base_value,
                       const VaryChecker& check, Vary* v) {
  const toml::node& node = *entry.get(name);
  const int size = NumericSize(base_value);
  const bool numeric_kind = name != "choice" && name != "grid";
  if (numeric_kind && size == 0) {
    check.Problem(name, "needs a numeric key, but the key is a " + TomlTypeName(base_value.type()) +
                            "; use choice or grid");
    return;
  }
  if (name == "uniform") {
    v->kind = Vary::Kind::kUniform;
    Range(node, size, name, check, &v->low, &v->high);
  } else if (name == "scale") {
    v->kind = Vary::Kind::kScale;
    if (Range(node, 1, name, check, &v->low, &v->high) && v->low.size() != 1) {
      check.Problem(name, "must be two numbers [low, high]");
    }
  } else if (name == "normal") {
    ParseNormal(node, size, name, check, v);
  } else if (name == "direction") {
    ParseDirection(node, size, name, check, v);
  } else {
    v->kind = name == "choice" ? Vary::Kind::kChoice : Vary::Kind::kGrid;
    const toml::array* values = node.as_array();
    if (values == nullptr || values->empty()) {
      check.Problem(name, "= " + TomlValueText(node) + "; give a non-empty array of values");
      return;
    }
    v->values = *values;
    // Each value must be accepted where the key's default is.
    for (std::size_t i = 0; i < values->size(); ++i) {
      const toml::node& value = *values->get(i);
      const bool same = value.type() == base_value.type() ||
                        (base_value.is_floating_point() && value.is_integer());
      const bool same_length = !base_value.is_array() || (value.is_array() && value.as_array()->size() ==
                                                                                  base_value.as_array()->size());
      if (!same || !same_length) {
        check.Problem(name + "[" + std::to_string(i + 1) + "]",
                      "= " + TomlValueText(value) + " does not match the key's value " +
                          TomlValueText(base_value) + " (" + TomlTypeName(base_value.type()) + ")");
      }
    }
  }
}

void ParseVary(const toml::array& entries, const toml::table& base_config, CampaignSpec* spec,
               std::vector<std::string>* problems) {
  const std::vector<std::string> keys = LeafKeyPaths(base_config);
  std::set<std::string> seen;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const toml::table* entry = entries.get(k)->as_table();
    VaryChecker check{"vary[" + std::to_string(k + 1) + "]", problems};
    if (entry == nullptr) {
      check.Problem("", "is not a table; write [[vary]] entries");
      continue;
    }
    const auto key = (*entry)["key"].value<std::string>();
    if (!key) {
      check.Problem("key", "is missing; give the config key to vary, e.g. key = \"payload.mass_kg\"");
      continue;
    }
    check.where += " (" + *key + ")";
    if (std::find(keys.begin(), keys.end(), *key) == keys.end()) {
      const std::vector<std::string> optional = LeafKeyPaths(spec->model->OptionalConfig());
      if (std::find(optional.begin(), optional.end(), *key) != optional.end()) {
        check.Problem("key", "'" + *key + "' has no default; set it in [base] to vary it");
      } else {
        check.Problem("key", "'" + *key + "' is not a key of experiment '" + spec->experiment +
                                 "'; see `slung config " + spec->experiment + "` for every key");
      }
      continue;
    }
    if (!seen.insert(*key).second) {
      check.Problem("key", "'" + *key + "' is varied twice; merge the entries");
      continue;
    }
    std::vector<std::string> given;
    for (auto&& [field, value] : *entry) {
      const std::string f(field.str());
      if (std::find(kVaryKeys.begin(), kVaryKeys.end(), f) == kVaryKeys.end()) {
        check.Problem(f, "is not a [[vary]] field; fields: " + Join(kVaryKeys));
      } else if (f != "key") {
        given.push_back(f);
      }
    }
    if (given.size() != 1) {
      check.Problem("", given.empty() ? "has no distribution; give one of " + Join(kDistributions)
                                      : "has " + std::to_string(given.size()) + " distributions (" +
                                            Join(given) + "); give exactly one");
      continue;
    }
    Vary v;
    v.key = *key;
    const toml::node& base_value = *AtPath(base_config, *key);
    v.base_value.push_back(base_value);
    v.integer = base_value.is_integer();
    ParseDistribution(*entry, given[0], base_value, check, &v);
    if (spec->fleet) {
      CheckVaryAgainstFleet(v.key, given[0], std::max({v.low.size(), v.mean.size(), v.std.size()}), check.where,
                            problems);
    }
    if (v.kind == Vary::Kind::kGrid) {
      spec->grid_points =
          CampaignSpec::SaturatingProduct(spec->grid_points, static_cast<std::int64_t>(v.values.size()));
    }
    spec->vary.push_back(std::move(v));
  }
}

}  // namespace

std::int64_t CampaignSpec::SaturatingProduct(std::int64_t a, std::int64_t b) {
  std::int64_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) return std::numeric_limits<std::int64_t>::max();
  return product;
}

toml::table CampaignSpec::BaseConfig() const {
  ConfigBuilder builder(model->DefaultConfig(), model->OptionalConfig());
  if (builder.config().contains("log")) {
    builder.MergeTable(toml::table{{"log", toml::table{{"keep", toml::array{"plant/payload_position"}},
                                                       {"period_s", 0.1}}}},
                       "campaign default");
  }
  builder.MergeTable(base, "[base]");
  return builder.config();
}

namespace {
// The spec text as TOML, or nullopt with the problem appended: a byte that
// is not ASCII, a nesting beyond the bounds or a syntax error.
std::optional<toml::table> ParseSpecToml(const std::string& text, const std::string& source,
                                         std::vector<std::string>* problems) {
  for (unsigned char byte : text) {
    if (byte == 0 || byte >= 0x80) {
      problems->push_back(source + ": a byte is not ASCII; spec files are ASCII text");
      return std::nullopt;
    }
  }
  if (const std::string bound = CheckTomlBounds(text); !bound.empty()) {
    problems->push_back(source + ":" + bound);  // toml++ would overflow the stack
    return std::nullopt;
  }
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    problems->push_back(source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                        ": TOML syntax error: " + std::string(e.description()));
    return std::nullopt;
  }
}
}  // namespace

CampaignSpec ParseCampaignSpec(const std::string& text, const std::string& source,
                               std::vector<std::string>* problems) {
  CampaignSpec spec;
  const std::optional<toml::table> parsed = ParseSpecToml(text, source, problems);
  if (!parsed) return spec;
  const toml::table& root = *parsed;
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end()) {
      problems->push_back(key + ": is not a campaign key; keys: " + Join(kTopLevelKeys));
    }
  }
  const auto experiment = root["experiment"].value<std::string>();
  if (!experiment) {
    problems->push_back("experiment: is missing or not a string; give e.g. experiment = \"sec5\"");
    return spec;
  }
  spec.experiment = *experiment;
  spec.model = ExperimentRegistry::Global().Find(spec.experiment);
  if (spec.model == nullptr) {
    problems->push_back("experiment: '" + spec.experiment + "' is not an experiment; available: " +
                        ExperimentRegistry::Global().Names());
    return spec;
  }
  const toml::node* runs = root.get("runs");
  if (runs == nullptr || !runs->is_integer() || runs->value<std::int64_t>().value_or(0) <= 0) {
    problems->push_back("runs: " + (runs ? "= " + TomlValueText(*runs) + "; " : std::string("is missing; ")) +
                        "give the number of runs (per grid point) as an integer > 0");
  } else {
    spec.runs = *runs->value<std::int64_t>();
  }
  if (const toml::node* seed = root.get("seed")) {
    if (!seed->is_integer() || *seed->value<std::int64_t>() < 0) {
      problems->push_back("seed: = " + TomlValueText(*seed) + "; give an integer >= 0");
    } else {
      spec.seed = static_cast<std::uint64_t>(*seed->value<std::int64_t>());
    }
  }
  if (const toml::node* base = root.get("base")) {
    if (const toml::table* t = base->as_table()) {
      spec.base = *t;
    } else {
      problems->push_back("base: is not a table; write [base] with config keys");
    }
  }
  ConfigBuilder check(spec.model->DefaultConfig(), spec.model->OptionalConfig());
  check.MergeTable(spec.base, "[base]");
  for (const std::string& e : check.Errors()) problems->push_back(e);
  const toml::table base_config = spec.BaseConfig();
  if (const toml::node* fleet = root.get("fleet")) {
    spec.fleet = ParseFleet(*fleet, base_config, spec.model->OptionalConfig(), spec.base, problems);
    if (spec.fleet) spec.grid_points = static_cast<std::int64_t>(spec.fleet->quads.size());
  }
  if (const toml::node* vary = root.get("vary")) {
    if (const toml::array* entries = vary->as_array()) {
      ParseVary(*entries, base_config, &spec, problems);
    } else {
      problems->push_back("vary: is not an array of tables; write [[vary]] entries");
    }
  }
  return spec;
}

std::string CampaignIdentity(const std::string& text) {
  if (!CheckTomlBounds(text).empty()) return text;
  try {
    toml::table t = toml::parse(text);
    t.erase("runs");
    return ToTomlText(t);
  } catch (const toml::parse_error&) {
    return text;
  }
}

}  // namespace slung::experiments::campaign
