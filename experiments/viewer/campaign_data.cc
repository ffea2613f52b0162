#include "campaign_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

#include "hdf5_reader.h"

namespace slung::experiments {

namespace {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// The run file of run `name` (a number), or "" when neither it nor its .partial exists.
std::string RunFile(const std::string& dir, const std::string& name) {
  const std::optional<double> number = ParseNumber(name);
  if (!number || *number < 0 || *number != std::floor(*number)) return "";
  char stem[32];
  std::snprintf(stem, sizeof stem, "%05lld", static_cast<long long>(*number));
  const std::filesystem::path base = std::filesystem::path(dir) / "runs" / (std::string(stem) + ".h5");
  std::error_code ec;
  if (std::filesystem::exists(base, ec)) return base.string();
  if (std::filesystem::exists(base.string() + ".partial", ec)) return base.string() + ".partial";
  return "";
}

void WriteRunPath(const std::string& file, std::size_t frames, JsonWriter* json) {
  const Hdf5Reader reader(file);
  for (const char* name : {"/plant/t", "/plant/payload_position"}) {
    if (!reader.IsDataset(name)) {
      throw ViewInputError("'" + file + "' has no dataset " + name + "; is it a Slung run file?");
    }
  }
  const std::size_t rows = static_cast<std::size_t>(
      std::min(reader.Shape("/plant/t")[0], reader.Shape("/plant/payload_position")[0]));
  const std::vector<double> t = reader.ReadDoubles("/plant/t");
  const std::vector<double> x = reader.ReadDoubles("/plant/payload_position");
  std::vector<double> t_out, x_out;
  for (std::size_t i : rows ? DecimationIndices(rows, frames) : std::vector<std::size_t>{}) {
    t_out.push_back(t[i]);
    x_out.insert(x_out.end(), x.begin() + 3 * i, x.begin() + 3 * i + 3);
  }
  json->Key("t").Numbers(t_out, 9);
  json->Key("payload_position").Numbers(x_out);
}

}  // namespace

int CsvTable::Find(const std::string& column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ViewInputError("cannot read '" + path + "': a campaign directory has a summary.csv");
  CsvTable table;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> fields = SplitCsvLine(line);
    if (table.columns.empty()) {
      table.columns = std::move(fields);
      continue;
    }
    if (fields.size() != table.columns.size()) {
      throw ViewInputError("'" + path + "' line " + std::to_string(line_number) + " has " +
                           std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(table.columns.size()));
    }
    table.rows.push_back(std::move(fields));
  }
  if (table.columns.empty()) throw ViewInputError("'" + path + "' is empty; it needs a header row");
  return table;
}

void WriteCampaignData(const std::string& dir, const std::string& color_by,
                       std::size_t max_frames, JsonWriter* json, std::vector<std::string>* skipped) {
  const CsvTable table = ReadCsv((std::filesystem::path(dir) / "summary.csv").string());
  const int run_column = table.Find("run");
  if (run_column < 0) {
    throw ViewInputError("'" + dir + "/summary.csv' has no 'run' column; its columns: " +
                         Join(table.columns));
  }
  const int value_column = table.Find(color_by);
  if (value_column < 0) {
    throw ViewUsageError("--color-by '" + color_by + "' is not a column of " + dir +
                         "/summary.csv; choose one of: " + Join(table.columns));
  }
  struct Entry { std::string name, file; std::optional<double> value; };
  std::vector<Entry> entries;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : table.rows) {
    Entry e{row[run_column], RunFile(dir, row[run_column]), ParseNumber(row[value_column])};
    if (e.file.empty()) {
      skipped->push_back(e.name);
      continue;
    }
    if (e.value) lo = std::min(lo, *e.value), hi = std::max(hi, *e.value);
    entries.push_back(e);
  }
  if (entries.empty()) {
    throw ViewInputError("no run of '" + dir + "/summary.csv' has a file under " + dir + "/runs/");
  }
  if (!(lo <= hi)) {
    throw ViewUsageError("--color-by '" + color_by + "': column has no numeric value in " + dir +
                         "/summary.csv; choose a numeric column");
  }
  const std::size_t frames = std::max<std::size_t>(
      100, std::min(max_frames, 20 * max_frames / entries.size()));
  json->BeginObject();
  json->Key("kind").String("campaign");
  json->Key("title").String(std::filesystem::path(dir).lexically_normal().string());
  json->Key("color_by").String(color_by);
  json->Key("value_range").BeginArray().Number(lo, 9).Number(hi, 9).EndArray();
  json->Key("runs").BeginArray();
  for (const Entry& e : entries) {
    json->BeginObject();
    json->Key("name").String(e.name);
    if (e.value) json->Key("value").Number(*e.value, 9); else json->Key("value").Null();
    try {
      WriteRunPath(e.file, frames, json);
    } catch (const ViewInputError&) {
      throw;
    } catch (const std::exception& err) {
      throw ViewInputError("cannot read '" + e.file + "': " + err.what());
    }
    json->EndObject();
  }
  json->EndArray();
  json->EndObject();
}

}  // namespace slung::experiments
