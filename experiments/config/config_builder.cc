#include "config_builder.h"
#include "message_text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include "simulator_config.h"
#include "toml_bounds.h"

namespace slung::experiments {

namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// "FILE:LINE" for values read from a file, else the source name.
std::string Where(const std::string& source, const toml::node& node, bool lines) {
  const auto& begin = node.source().begin;
  if (!lines || begin.line == 0) return source;
  return source + ":" + std::to_string(begin.line);
}

// A value quoted in a message: long values are cut, so one bad --set cannot
// produce a message of megabytes.
std::string Short(const std::string& text) {
  constexpr std::size_t kMax = 120;
  return text.size() <= kMax ? text : text.substr(0, kMax) + " ... (" + std::to_string(text.size()) + " characters)";
}

std::string Article(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

// Does `value` fit where the default is `like`? Integers fit floats.
bool Compatible(const toml::node& like, const toml::node& value) {
  if (like.type() == value.type()) return true;
  if (like.is_floating_point() && value.is_integer()) return true;
  // An element of a float array may be a row of numbers: matrix form (e.g. a
  // full 3x3 inertia where the default gives its diagonal). The experiment's
  // Validate checks the shape.
  if (const auto* row = value.as_array(); row != nullptr && like.is_floating_point() && !row->empty()) {
    for (const auto& x : *row) {
      if (!x.is_number()) return false;
    }
    return true;
  }
  return false;
}

// The keys where +inf is a value, not a mistake: the upper bounds of
// `[simulator]` (SimulatorConfig's max_step_size: inf is no cap).
bool IsBoundKey(const std::string& path) {
  static const std::vector<std::string> keys = slung::schema::BoundKeys<SimulatorConfig>("simulator.");
  return std::find(keys.begin(), keys.end(), path) != keys.end();
}

void CollectNonFinite(const toml::node& node, const std::string& path,
                      std::vector<std::string>* errors) {
  if (const auto* t = node.as_table()) {
    for (auto&& [k, v] : *t) {
      CollectNonFinite(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()),
                       errors);
    }
  } else if (const auto* f = node.as_floating_point(); f != nullptr && f->get() > 0.0 && IsBoundKey(path)) {
    return;  // +inf: no bound (the field's check refuses 0, negatives and nan)
  } else if (const auto* a = node.as_array()) {
    for (size_t i = 0; i < a->size(); ++i) {
      CollectNonFinite(*a->get(i), path + "[" + std::to_string(i + 1) + "]", errors);
    }
  } else if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) {
      errors->push_back("key '" + path + "' = " + TomlValueText(node) +
                        " is not a finite number; use a finite value");
    }
  }
}

// `array` with each element checked against `like`'s first element (an
// integer becomes a float where `like` holds floats); nullopt, with the
// errors appended, when an element has the wrong type.
std::optional<toml::array> ConvertArray(const toml::array& array, const toml::array& like,
                                        const std::string& path, const std::string& where,
                                        std::vector<std::string>* errors) {
  bool ok = true;
  int reported = 0;
  for (size_t i = 0; i < array.size(); ++i) {
    if (!Compatible(*like.get(0), *array.get(i)) && ++reported > 3) {
      errors->push_back(where + ": key '" + path + "': more elements of the wrong type follow");
      return std::nullopt;
    }
    if (!Compatible(*like.get(0), *array.get(i))) {
      errors->push_back(where + ": key '" + path + "[" + std::to_string(i + 1) + "]' = " +
                        Short(TomlValueText(*array.get(i))) + " is " +
                        Article(TomlTypeName(array.get(i)->type())) + "; expected " +
                        Article(TomlTypeName(like.get(0)->type())));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  toml::array converted;
  for (size_t i = 0; i < array.size(); ++i) {
    const toml::node& element = *array.get(i);
    if (like.get(0)->is_floating_point() && element.is_integer()) {
      converted.push_back(static_cast<double>(element.as_integer()->get()));
    } else {
      element.visit([&](auto&& n) { converted.push_back(n); });
    }
  }
  return converted;
}

}  // namespace

std::string TomlTypeName(toml::node_type type) {
  switch (type) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    default: return "none";
  }
}

// Basic (double-quoted) strings: the form users type on a command line.
constexpr toml::format_flags kFormat =
    toml::toml_formatter::default_flags & ~toml::format_flags::allow_literal_strings;

std::string TomlValueText(const toml::node& node) {
  std::ostringstream out;
  if (const auto* table = node.as_table()) {
    out << "[table with keys " << Join(LeafKeyPaths(*table)) << "]";
  } else {
    out << toml::toml_formatter(node, kFormat);
  }
  return out.str();
}

std::string ToTomlText(const toml::table& table) {
  std::ostringstream out;
  out << toml::toml_formatter(table, kFormat) << "\n";
  return out.str();
}

std::vector<std::string> LeafKeyPaths(const toml::table& table, const std::string& prefix) {
  std::vector<std::string> paths;
  for (auto&& [k, v] : table) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      const auto inner = LeafKeyPaths(*sub, path);
      paths.insert(paths.end(), inner.begin(), inner.end());
    } else {
      paths.push_back(path);
    }
  }
  return paths;
}

ConfigBuilder::ConfigBuilder(toml::table defaults, toml::table optional)
    : config_(std::move(defaults)), optional_(std::move(optional)) {}

bool ConfigBuilder::AddOptional(toml::table& target, const std::string& key, const std::string& path) {
  const toml::node* like = optional_.at_path(path).node();
  if (like == nullptr || target.contains(key)) return false;
  if (like->is_table()) {
    target.insert(key, toml::table{});
  } else {
    like->visit([&](auto&& n) { target.insert(key, n); });
  }
  return true;
}

void ConfigBuilder::MergeFile(const std::string& path) {
  // stat, not lstat: a symbolic link or /dev/fd/N (process substitution) names its target.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw ConfigFileNotFound("config file '" + path + "' does not exist; check the --config path");
  }
  if (S_ISDIR(st.st_mode)) {
    throw ConfigFileNotFound("config file '" + path + "' is a directory; give a TOML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigFileNotFound("config file '" + path + "' cannot be read (" +
                             (::access(path.c_str(), R_OK) != 0 ? "permission denied" : "open failed") +
                             "); check its permissions");
  }
  // Read at most one byte past the limit (a FIFO or a device may never end),
  // in blocks, so a small file does not cost a zeroed buffer of the limit.
  std::string text;
  char block[4096];
  while (text.size() <= kMaxConfigBytes && in) {
    const std::size_t want = std::min(sizeof(block), kMaxConfigBytes + 1 - text.size());
    in.read(block, static_cast<std::streamsize>(want));
    text.append(block, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {  // a read error (EIO): never go on with what came before it
    throw ConfigFileNotFound("config file '" + path + "' could not be read (an I/O error after " +
                             std::to_string(text.size()) + " bytes); check the file and its disk");
  }
  MergeText(text, path);
}

void ConfigBuilder::MergeText(const std::string& text, const std::string& source) {
  if (const std::string problem = CheckTomlBounds(text); !problem.empty()) {
    errors_.push_back(source + ":" + problem);
    return;
  }
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte != 0 && byte < 0x80) continue;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(i), '\n');
    const auto line_start = text.rfind('\n', i);
    const auto column = i - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    std::ostringstream hex;
    hex << "0x" << std::hex << static_cast<int>(byte);
    errors_.push_back(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                      ": byte " + hex.str() + " is not allowed; Slung config files are ASCII text");
    return;
  }
  try {
    const toml::table overrides = toml::parse(text, source);
    MergeInto(config_, overrides, "", source, true);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    errors_.push_back(source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                      ": TOML syntax error: " + std::string(e.description()));
  }
}

void ConfigBuilder::MergeTable(const toml::table& overrides, const std::string& source) {
  MergeInto(config_, overrides, "", source, false);
}

void ConfigBuilder::MergeInto(toml::table& target, const toml::table& overrides,
                              const std::string& prefix, const std::string& source, bool lines) {
  for (auto&& [key, value] : overrides) {
    const std::string k(key.str());
    const std::string path = prefix.empty() ? k : prefix + "." + k;
    // An optional key is added with its type's value, merged like any other
    // key, and removed again when the merge refused the value.
    const std::size_t errors_before = errors_.size();
    if (AddOptional(target, k, path)) {
      toml::table one;
      value.visit([&](auto&& n) { one.insert(k, n); });
      MergeInto(target, one, prefix, source, lines);
      if (errors_.size() > errors_before) target.erase(k);
      continue;
    }
    toml::node* existing = target.get(k);
    if (existing == nullptr) {
      std::vector<std::string> valid = LeafKeyPaths(target, prefix);
      if (const toml::table* more = optional_.at_path(prefix).as_table(); more || prefix.empty()) {
        for (const auto& key_path : LeafKeyPaths(prefix.empty() ? optional_ : *more, prefix)) {
          if (std::find(valid.begin(), valid.end(), key_path) == valid.end()) valid.push_back(key_path);
        }
      }
      errors_.push_back(Where(source, value, lines) + ": unknown key '" + path + "'; valid keys" +
                        (prefix.empty() ? "" : " in [" + prefix + "]") + ": " + Join(valid));
      continue;
    }
    // A scalar key takes no array (the matrix-row rule is for array elements).
    if (!Compatible(*existing, value) || (value.is_array() && !existing->is_array())) {
      errors_.push_back(Where(source, value, lines) + ": key '" + path + "' = " + Short(TomlValueText(value)) +
                        " is " + Article(TomlTypeName(value.type())) + "; expected " +
                        Article(TomlTypeName(existing->type())) + " like the default " + path + " = " +
                        Short(TomlValueText(*existing)));
      continue;
    }
    if (auto* sub = existing->as_table()) {
      MergeInto(*sub, *value.as_table(), path, source, lines);
      continue;
    }
    if (const auto* array = value.as_array(); array != nullptr && !existing->as_array()->empty()) {
      std::optional<toml::array> converted =
          ConvertArray(*array, *existing->as_array(), path, Where(source, value, lines), &errors_);
      if (converted) target.insert_or_assign(k, std::move(*converted));
      continue;
    }
    if (existing->is_floating_point() && value.is_integer()) {
      target.insert_or_assign(k, static_cast<double>(value.as_integer()->get()));
    } else {
      value.visit([&](auto&& n) { target.insert_or_assign(k, n); });
    }
  }
}

void ConfigBuilder::SetNode(const std::string& key_path, const toml::node& value,
                            const std::string& source) {
  // Build {a = {b = {c = value}}} and merge it, so --set shares the file's checks.
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key_path);
  while (std::getline(in, part, '.')) parts.push_back(part);
  for (const auto& p : parts) {
    if (p.empty()) {
      throw std::invalid_argument(source + ": key '" + key_path +
                                  "' has an empty component; write key.path=value");
    }
  }
  toml::table overrides;
  toml::table* level = &overrides;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    level = level->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
  }
  value.visit([&](auto&& n) { level->insert_or_assign(parts.back(), n); });
  MergeTable(overrides, source);
}

void ConfigBuilder::Set(const std::string& assignment, const std::string& source) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument(source + " '" + assignment +
                                "' is not an assignment; write key.path=value (e.g. "
                                "pendulum.length_m=2.0)");
  }
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string key = trim(assignment.substr(0, eq));
  const std::string text = trim(assignment.substr(eq + 1));
  if (key.empty()) {
    throw std::invalid_argument(source + " '" + assignment + "' has an empty key; write key.path=value");
  }
  const std::string where = source + " " + key;
  for (const char c : assignment) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == 0 || byte >= 0x80) {
      errors_.push_back(where + ": non-ASCII text is not allowed in --set; use ASCII");
      return;
    }
  }
  if (const std::string problem = CheckTomlBounds(assignment); !problem.empty()) {
    errors_.push_back(where + ": " + problem.substr(problem.find(' ') + 1));
    return;
  }
  const std::string digits = text.substr(text[0] == '-' || text[0] == '+' ? 1 : 0);
  if (!digits.empty() && digits.size() < 40 && digits.find_first_not_of("0123456789_") == std::string::npos) {
    try {
      (void)toml::parse("value = " + text);
    } catch (const toml::parse_error&) {
      errors_.push_back(where + ": " + text + " is outside the 64-bit integer range (at most " +
                        "9223372036854775807); give a smaller integer");
      return;
    }
  }
  toml::table parsed;
  bool is_toml = true;
  try {
    parsed = toml::parse("value = " + text);
  } catch (const toml::parse_error&) {
    is_toml = false;
  }
  if (is_toml && parsed.size() == 1 && parsed.contains("value")) {
    SetNode(key, *parsed.get("value"), where);
  } else {
    SetNode(key, toml::value<std::string>(text), where);
  }
}

void ConfigBuilder::SetNumber(const std::string& key_path, double value, const std::string& source) {
  SetNode(key_path, toml::value<double>(value), source);
}

void ConfigBuilder::SetInteger(const std::string& key_path, std::int64_t value,
                               const std::string& source) {
  SetNode(key_path, toml::value<std::int64_t>(value), source);
}

std::vector<std::string> ConfigBuilder::Errors() const {
  std::vector<std::string> errors = errors_;
  CollectNonFinite(config_, "", &errors);
  for (std::string& e : errors) e = EscapeControlBytes(e);  // key names are echoed as given
  return errors;
}

}  // namespace slung::experiments
