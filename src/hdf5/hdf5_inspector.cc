#include "hdf5_inspector.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "hdf5_reader.h"

namespace slung {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string ShapeString(const std::vector<std::uint64_t>& shape) {
  std::ostringstream out;
  out << "(";
  for (size_t i = 0; i < shape.size(); ++i) out << (i ? ", " : "") << shape[i];
  if (shape.size() == 1) out << ",";
  out << ")";
  return out.str();
}

// Text from the file as it may be shown on a terminal: control characters
// (C0, DEL and UTF-8-encoded C1, which terminals obey as escape sequences)
// become \xNN, so a crafted file cannot move the cursor or retitle the window.
std::string P(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() &&
                    static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[i + 1]) <= 0x9F;
    if (c < 0x20 || c == 0x7F || c1) {
      const unsigned value = c1 ? static_cast<unsigned char>(text[++i]) : c;
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02X", value);
      out += hex;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string ParentGroup(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Hdf5Inspector::Hdf5Inspector(std::string path) : path_(std::move(path)) {
  Hdf5Reader reader(path_);
  complete_ = !EndsWith(path_, ".partial") && reader.Attribute("/", "status").has_value();
}

void Hdf5Inspector::Print(std::ostream& out) const {
  Hdf5Reader reader(path_);
  out << "file: " << P(path_) << "\n";
  const auto status = reader.Attribute("/", "status");
  out << "status: " << (status ? P(*status) : "<none: the run never finished>") << "\n";
  if (!complete_) {
    out << "INCOMPLETE RUN: this file was never closed (the run crashed, was killed, or is "
           "still running); it holds the data flushed to disk before that.\n";
  }
  out << "attributes:\n";
  for (const std::string& name : reader.AttributeNames("/")) {
    if (name == "status") continue;
    out << "  " << P(name) << ": " << P(reader.Attribute("/", name).value_or("")) << "\n";
  }

  // Rows per group (minimum over its datasets), used for the recovery summary.
  std::map<std::string, std::uint64_t> group_rows;
  for (const auto& object : reader.ListObjects()) {
    if (!object.is_dataset) {
      out << P(object.path) << "/\n";
      continue;
    }
    const auto shape = reader.Shape(object.path);
    const std::string type = reader.TypeName(object.path);
    if (shape.empty() && type == "string") {
      const std::string text = reader.ReadText(object.path);
      out << P(object.path) << ": text, " << std::count(text.begin(), text.end(), '\n')
          << " lines\n";
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);) out << "    | " << P(line) << "\n";
      continue;
    }
    out << P(object.path) << ": " << type << " " << ShapeString(shape);
    const auto units = reader.Attribute(object.path, "units");
    const auto frame = reader.Attribute(object.path, "frame");
    const auto description = reader.Attribute(object.path, "description");
    const auto time = reader.Attribute(object.path, "time");
    if (units) out << "  units: " << (units->empty() ? "-" : P(*units));
    if (frame && !frame->empty()) out << "  frame: " << P(*frame);
    if (time && *time != object.path) out << "  time: " << P(*time);
    out << "\n";
    if (description && !description->empty()) out << "    " << P(*description) << "\n";
    if (!shape.empty()) {
      const std::string group = ParentGroup(object.path);
      auto it = group_rows.find(group);
      group_rows[group] = it == group_rows.end() ? shape[0] : std::min(it->second, shape[0]);
    }
  }

  if (!complete_) {
    out << "recoverable:\n";
    if (group_rows.empty()) out << "  nothing (no time series was flushed)\n";
    for (const auto& [group, rows] : group_rows) {
      out << "  " << P(group) << ": " << rows << " complete rows";
      const std::string t_path = (group == "/" ? "" : group) + "/t";
      if (rows > 0 && reader.IsDataset(t_path)) {
        const std::vector<double> t = reader.ReadDoubles(t_path);
        out << ", t = " << t.front() << " .. " << t[rows - 1] << " s";
      }
      out << "\n";
    }
  }
}

}  // namespace slung
