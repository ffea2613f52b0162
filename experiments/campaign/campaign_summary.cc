#include "campaign_summary.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "campaign_sampler.h"
#include "hdf5_file.h"
#include "hdf5_reader.h"

namespace slung::experiments::campaign {

namespace {

const char* StateName(RunStatus::State s) {
  switch (s) {
    case RunStatus::State::kOk: return "ok";
    case RunStatus::State::kFailed: return "failed";
    case RunStatus::State::kInvalid: return "invalid";
    case RunStatus::State::kMissing: return "missing";
  }
  return "missing";
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

std::string Number(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

bool ParseNumber(const std::string& text, double* v) {
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

struct Table {
  std::vector<std::string> names;            // column order
  std::map<std::string, std::string> units;  // metric units
  std::map<std::string, std::vector<std::string>> cells;
  std::size_t rows = 0;
  void Set(const std::string& name, std::size_t row, const std::string& value) {
    auto it = cells.find(name);
    if (it == cells.end()) {
      names.push_back(name);
      it = cells.emplace(name, std::vector<std::string>()).first;
    }
    if (it->second.size() <= row) it->second.resize(row + 1, "nan");
    it->second[row] = value;
  }
  const std::string& Get(const std::string& name, std::size_t row) const {
    static const std::string kNan = "nan";
    const auto& c = cells.at(name);
    return row < c.size() ? c[row] : kNan;
  }
};

void ReadMetrics(const Layout& layout, std::int64_t run, std::size_t row, Table* table) {
  try {
    const Hdf5Reader reader(layout.H5(run));
    for (const auto& object : reader.ListObjects()) {
      if (!object.is_dataset || object.path.rfind("/summary/", 0) != 0) continue;
      const std::string name = object.path.substr(9);
      const std::vector<double> v = reader.ReadDoubles(object.path);
      table->Set(name, row, Number(v.empty() ? std::numeric_limits<double>::quiet_NaN() : v[0]));
      table->units[name] = reader.Attribute(object.path, "units").value_or("");
    }
  } catch (const std::exception&) {
    // An unreadable file has no metrics; its status says so.
  }
}

}  // namespace

StatusCounts CountStatuses(const Layout& layout, std::int64_t runs) {
  StatusCounts counts;
  for (std::int64_t run = 0; run < runs; ++run) {
    switch (ReadRunStatus(layout, run).state) {
      case RunStatus::State::kOk: ++counts.ok; break;
      case RunStatus::State::kFailed: ++counts.failed; break;
      case RunStatus::State::kInvalid: ++counts.invalid; break;
      case RunStatus::State::kMissing: ++counts.missing; break;
    }
  }
  return counts;
}

namespace {

// summary.h5: one dataset per column (numeric ones as float64 with units).
void WriteSummaryH5(const CampaignSpec& spec, const Table& table, const std::string& path) {
  Hdf5File file(path, /*overwrite=*/true);
  file.SetAttribute("experiment", spec.experiment);
  file.SetAttribute("runs", static_cast<std::int64_t>(table.rows));
  for (const std::string& name : table.names) {
    std::vector<double> values(table.rows);
    bool numeric = name != "status" && name != "message";
    for (std::size_t row = 0; numeric && row < table.rows; ++row) {
      numeric = ParseNumber(table.Get(name, row), &values[row]) || table.Get(name, row) == "nan";
      if (table.Get(name, row) == "nan") values[row] = std::numeric_limits<double>::quiet_NaN();
    }
    if (numeric) {
      const auto u = table.units.find(name);
      file.WriteVector("/" + name, values, u == table.units.end() ? "" : u->second, "one value per run");
    } else {
      std::string text;
      for (std::size_t row = 0; row < table.rows; ++row) text += table.Get(name, row) + "\n";
      file.WriteText("/" + name, text);
    }
  }
  file.Close("ok");
}

}  // namespace

StatusCounts WriteCampaignSummary(const CampaignSpec& spec, const Layout& layout) {
  StatusCounts counts;
  Table table;
  const std::int64_t runs = spec.total_runs();
  table.rows = static_cast<std::size_t>(runs);
  for (std::int64_t run = 0; run < runs; ++run) {
    const auto row = static_cast<std::size_t>(run);
    const RunStatus status = ReadRunStatus(layout, run);
    switch (status.state) {
      case RunStatus::State::kOk: ++counts.ok; break;
      case RunStatus::State::kFailed: ++counts.failed; break;
      case RunStatus::State::kInvalid: ++counts.invalid; break;
      case RunStatus::State::kMissing: ++counts.missing; break;
    }
    table.Set("run", row, std::to_string(run));
    table.Set("status", row, StateName(status.state));
    table.Set("message", row, status.state == RunStatus::State::kOk ? "" : status.text);
    for (const Column& c : SampleRun(spec, run).columns) table.Set(c.name, row, c.text);
    if (status.state == RunStatus::State::kOk || status.state == RunStatus::State::kFailed) {
      ReadMetrics(layout, run, row, &table);
    }
  }
  std::ostringstream csv;
  for (std::size_t i = 0; i < table.names.size(); ++i) csv << (i ? "," : "") << CsvField(table.names[i]);
  csv << "\n";
  for (std::size_t row = 0; row < table.rows; ++row) {
    for (std::size_t i = 0; i < table.names.size(); ++i) {
      csv << (i ? "," : "") << CsvField(table.Get(table.names[i], row));
    }
    csv << "\n";
  }
  WriteFileAtomically(layout.dir + "/summary.csv", csv.str());
  const std::string h5 = layout.dir + "/summary.h5";
  try {
    WriteSummaryH5(spec, table, h5);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(Hdf5File::PartialPathFor(h5), ec);  // the old summary.h5 stays whole
    throw CampaignIoError("cannot write '" + h5 + "': " + e.what());
  }
  return counts;
}

}  // namespace slung::experiments::campaign