#include "config_text.h"

#include <algorithm>
#include <sstream>

#include "closed_loop_config.h"
#include "config_builder.h"
#include "lab_config.h"

namespace slung::experiments {

std::vector<OptionalKeyDoc> ExperimentOptionalKeyDocs() {
  std::vector<OptionalKeyDoc> docs = schema::OptionalKeyDocs<ClosedLoopConfig>();
  for (OptionalKeyDoc& d : schema::OptionalKeyDocs<LabConfig>()) docs.push_back(std::move(d));
  return docs;
}

namespace {

std::string Unquote(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '"'), s.end());
  return s;
}

// "[a.b]" or "[[a.b]]": the table's dotted path; false for any other line.
bool ParseHeader(const std::string& line, std::string* path, bool* array) {
  if (line.empty() || line[0] != '[') return false;
  *array = line.rfind("[[", 0) == 0;
  const std::size_t open = *array ? 2 : 1, close = line.find(']');
  *path = Unquote(line.substr(open, close - open));
  return true;
}

// The key of a "key = value" line of the current table, "" for other lines.
std::string LineKey(const std::string& line) {
  const std::size_t eq = line.find(" = ");
  if (line.empty() || line[0] == ' ' || line[0] == '#' || eq == std::string::npos) return "";
  return Unquote(line.substr(0, eq));
}

class Commenter {
 public:
  Commenter(const toml::table& optional, const std::vector<OptionalKeyDoc>& docs)
      : optional_(optional), docs_(docs) {}

  // The commented lines of the table `path` whose keys are `seen`.
  std::vector<std::string> Lines(const std::string& path, bool array, const std::vector<std::string>& seen) {
    std::vector<std::string> lines;
    auto unset = [&](const std::string& key) { return std::find(seen.begin(), seen.end(), key) == seen.end(); };
    if (!array) {
      commented_.push_back(path);
      const toml::table* t = path.empty() ? &optional_ : optional_.at_path(path).as_table();
      if (t == nullptr) return lines;
      for (auto&& [k, v] : *t) {
        const std::string key(k.str());
        if (!v.is_table() && unset(key)) lines.push_back(Line(Find(path, key, false), key, v.is_array()));
      }
      return lines;
    }
    for (const OptionalKeyDoc& d : docs_) {
      if (d.in_array && d.table == path && unset(d.key)) lines.push_back(Line(&d, d.key, false));
    }
    return lines;
  }

  // The optional tables without a header in the text, each as "# [path]" and its lines.
  std::vector<std::string> Unprinted(const toml::table& table, const std::string& prefix) {
    std::vector<std::string> lines;
    for (auto&& [k, v] : table) {
      const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const toml::table* sub = v.as_table();
      if (sub == nullptr) continue;
      if (std::find(commented_.begin(), commented_.end(), path) == commented_.end()) {
        const std::vector<std::string> mine = Lines(path, false, {});
        if (!mine.empty()) lines.push_back("# [" + path + "]");
        lines.insert(lines.end(), mine.begin(), mine.end());
      }
      const std::vector<std::string> deeper = Unprinted(*sub, path);
      lines.insert(lines.end(), deeper.begin(), deeper.end());
    }
    return lines;
  }

 private:
  const OptionalKeyDoc* Find(const std::string& table, const std::string& key, bool array) const {
    for (const OptionalKeyDoc& d : docs_) {
      if (d.table == table && d.key == key && d.in_array == array) return &d;
    }
    return nullptr;
  }
  static std::string Line(const OptionalKeyDoc* d, const std::string& key, bool is_array) {
    const std::string what = d != nullptr && !d->units.empty() ? d->units : (is_array ? "array" : "value");
    const std::string unset = d != nullptr && !d->unset.empty() ? "; unset: " + d->unset : "";
    return "# " + key + " = <" + what + ">  (optional" + unset + ")";
  }

  const toml::table& optional_;
  const std::vector<OptionalKeyDoc>& docs_;
  std::vector<std::string> commented_;  // the table paths already given their lines
};

}  // namespace

std::string ConfigText(const toml::table& config, const toml::table& optional,
                       const std::vector<OptionalKeyDoc>& docs) {
  Commenter commenter(optional, docs);
  std::vector<std::string> out;
  std::string path;
  bool array = false;
  std::vector<std::string> seen;
  // Puts the table's commented lines after its last line (before the blank
  // line that separates it from the next header).
  auto flush = [&] {
    const std::vector<std::string> lines = commenter.Lines(path, array, seen);
    auto at = out.end();
    while (at != out.begin() && (at - 1)->empty()) --at;
    out.insert(at, lines.begin(), lines.end());
  };
  std::istringstream text(ToTomlText(config));
  for (std::string line; std::getline(text, line);) {
    std::string next_path;
    bool next_array = false;
    if (ParseHeader(line, &next_path, &next_array)) {
      flush();
      path = next_path;
      array = next_array;
      seen.clear();
    } else if (const std::string key = LineKey(line); !key.empty()) {
      seen.push_back(key);
    }
    out.push_back(line);
  }
  flush();
  const std::vector<std::string> rest = commenter.Unprinted(optional, "");
  if (!rest.empty()) out.push_back("");
  out.insert(out.end(), rest.begin(), rest.end());
  std::string result;
  for (const std::string& line : out) result += line + "\n";
  return result;
}

std::string ConfigText(const toml::table& config, const toml::table& optional) {
  return ConfigText(config, optional, ExperimentOptionalKeyDocs());
}

}  // namespace slung::experiments
