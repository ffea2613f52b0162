#include "config_reader.h"
#include "message_text.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace slung::experiments {

namespace {
const toml::table& EmptyTable() {
  static const toml::table empty;
  return empty;
}

std::string TypeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

bool ToDouble(const toml::node& node, double* out) {
  if (auto v = node.as_floating_point()) {
    *out = v->get();
    return true;
  }
  if (auto v = node.as_integer()) {
    *out = static_cast<double>(v->get());
    return true;
  }
  return false;
}
}  // namespace

namespace {

// A user's string quoted in a message: control bytes (C0, DEL, C1) as \xNN,
// never raw to a terminal, and at most 40 characters, with the length when cut.
std::string Excerpt(const std::string& text) {
  std::size_t cut = 0;
  for (int shown = 0; cut < text.size() && shown < 40; ++shown) {
    ++cut;  // one code point: its lead byte, then its continuation bytes
    while (cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) ++cut;
  }
  std::string out = EscapeControlBytes(text.substr(0, cut));
  if (cut < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace

void ConfigReader::Problem(const std::string& key, const std::string& message) const {
  problems_->push_back(EscapeControlBytes(Path(key) + ": " + message));  // a key is echoed as given
}

void ConfigReader::CheckKnownKeys(const std::vector<std::string>& allowed) const {
  for (auto&& [key, value] : table_) {
    const std::string k(key.str());
    bool known = false;
    for (const auto& a : allowed) known = known || a == k;
    if (known) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Problem(k, "unknown key; valid keys here: " + list);
  }
}

double ConfigReader::Number(const std::string& key, double fallback, bool allow_infinity) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  double v = 0.0;
  if (!ToDouble(*node, &v)) {
    Problem(key, "expected a number, got " + TypeName(*node));
    return fallback;
  }
  if (!std::isfinite(v) && !(allow_infinity && v > 0.0)) {
    Problem(key, "= " + FormatNumber(v) + " is not finite; give a finite number");
    return fallback;
  }
  return v;
}

std::int64_t ConfigReader::Integer(const std::string& key, std::int64_t fallback) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  if (auto v = node->as_integer()) return v->get();
  Problem(key, "expected an integer, got " + TypeName(*node));
  return fallback;
}

bool ConfigReader::Boolean(const std::string& key, bool fallback) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  if (auto v = node->as_boolean()) return v->get();
  Problem(key, "expected true or false, got " + TypeName(*node));
  return fallback;
}

std::string ConfigReader::String(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const auto* s = node->as_string();
  if (!s) {
    Problem(key, "expected a string, got " + TypeName(*node));
    return fallback;
  }
  if (allowed.empty()) return s->get();
  for (const auto& a : allowed) {
    if (a == s->get()) return a;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  Problem(key, "= \"" + Excerpt(s->get()) + "\" is not one of " + list);
  return fallback;
}

Eigen::VectorXd ConfigReader::Vector(const std::string& key, const Eigen::VectorXd& fallback) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const toml::array* arr = node->as_array();
  if (!arr || static_cast<Eigen::Index>(arr->size()) != fallback.size()) {
    Problem(key, "expected an array of " + std::to_string(fallback.size()) + " numbers");
    return fallback;
  }
  Eigen::VectorXd v(fallback.size());
  for (size_t i = 0; i < arr->size(); ++i) {
    double x = 0.0;
    if (!ToDouble(*arr->get(i), &x)) {
      Problem(key, "element " + std::to_string(i + 1) + " is not a number");
      return fallback;
    }
    if (!std::isfinite(x)) {
      Problem(key, "element " + std::to_string(i + 1) + " = " + FormatNumber(x) +
                       " is not finite; give finite numbers");
      return fallback;
    }
    v(static_cast<Eigen::Index>(i)) = x;
  }
  return v;
}

bool ConfigReader::ForEachElement(
    const std::string& key, const std::function<void(const ConfigReader&, const std::string&)>& read) const {
  const toml::node* node = table_.get(key);
  if (!node) return false;
  const toml::array* arr = node->as_array();
  if (!arr) {
    Problem(key, "expected an array, got " + TypeName(*node));
    return false;
  }
  const std::size_t before = problems_->size();
  for (size_t i = 0; i < arr->size(); ++i) {
    const std::string element = key + "[" + std::to_string(i + 1) + "]";
    toml::table holder;
    holder.insert(element, *arr->get(i));
    read(ConfigReader(holder, prefix_, problems_), element);
  }
  return problems_->size() == before;
}

Eigen::Matrix3d ConfigReader::Inertia(const std::string& key, const Eigen::Matrix3d& fallback) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const toml::array* arr = node->as_array();
  if (arr && arr->size() == 3 && arr->get(0)->is_array()) {
    Eigen::Matrix3d J;
    for (int r = 0; r < 3; ++r) {
      const toml::array* a = arr->get(r)->as_array();
      if (!a || a->size() != 3) {
        Problem(key, "expected 3 numbers (diagonal) or 3 rows of 3 numbers");
        return fallback;
      }
      for (int c = 0; c < 3; ++c) {
        double x = 0.0;
        if (!ToDouble(*a->get(c), &x) || !std::isfinite(x)) {
          Problem(key, "row " + std::to_string(r) + " has a non-finite or non-number entry");
          return fallback;
        }
        J(r, c) = x;
      }
    }
    return J;
  }
  const Eigen::Vector3d d = Vector(key, Eigen::VectorXd(fallback.diagonal()));
  return d.asDiagonal();
}

ConfigReader ConfigReader::Table(const std::string& key) const {
  const toml::node* node = table_.get(key);
  if (node && !node->is_table()) Problem(key, "expected a table, got " + TypeName(*node));
  const toml::table* t = node ? node->as_table() : nullptr;
  return ConfigReader(t ? *t : EmptyTable(), Path(key), problems_);
}

std::vector<ConfigReader> ConfigReader::TableArray(const std::string& key) const {
  std::vector<ConfigReader> out;
  const toml::node* node = table_.get(key);
  if (!node) return out;
  const toml::array* arr = node->as_array();
  if (!arr || !arr->is_array_of_tables()) {
    Problem(key, "expected an array of tables ([[" + key + "]])");
    return out;
  }
  for (size_t i = 0; i < arr->size(); ++i) {
    out.emplace_back(*arr->get(i)->as_table(), Path(key) + "[" + std::to_string(i + 1) + "]",
                     problems_);
  }
  return out;
}

}  // namespace slung::experiments
