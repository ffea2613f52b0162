#include "view_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "hdf5_reader.h"
#include "toml_config.h"

namespace slung::experiments {

namespace {

// The first `rows` rows of a dataset, flattened; `width` numbers per row.
struct Rows {
  std::vector<double> values;
  std::size_t width = 1;
  double at(std::size_t row, std::size_t k) const { return values[row * width + k]; }
};

std::string FileLabel(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

Rows ReadRows(const Hdf5Reader& reader, const std::string& path, const std::string& dataset,
              std::size_t rows) {
  if (!reader.IsDataset(dataset)) {
    throw ViewInputError("'" + path + "' has no dataset " + dataset +
                         ", which a slung-load run file has; is it a Slung run file?");
  }
  const std::vector<std::uint64_t> shape = reader.Shape(dataset);
  Rows out;
  for (std::size_t d = 1; d < shape.size(); ++d) out.width *= static_cast<std::size_t>(shape[d]);
  out.values = reader.ReadDoubles(dataset);
  out.values.resize(std::min(out.values.size(), rows * out.width));
  return out;
}

std::size_t RowCount(const Hdf5Reader& reader, const std::string& group,
                     const std::vector<std::string>& names) {
  std::size_t rows = std::numeric_limits<std::size_t>::max();
  for (const std::string& name : names) {
    const std::string dataset = group + "/" + name;
    if (!reader.IsDataset(dataset)) continue;  // ReadRows reports it.
    const std::vector<std::uint64_t> shape = reader.Shape(dataset);
    rows = std::min(rows, shape.empty() ? std::size_t{0} : static_cast<std::size_t>(shape[0]));
  }
  return rows == std::numeric_limits<std::size_t>::max() ? 0 : rows;
}

std::vector<double> Pick(const Rows& rows, const std::vector<std::size_t>& index) {
  std::vector<double> out;
  out.reserve(index.size() * rows.width);
  for (std::size_t i : index) {
    out.insert(out.end(), rows.values.begin() + i * rows.width,
               rows.values.begin() + (i + 1) * rows.width);
  }
  return out;
}

// Per frame k and column, the minimum (or maximum) over the samples
// (index[k−1], index[k]] the frame stands for.
std::vector<double> PickExtreme(const Rows& rows, const std::vector<std::size_t>& index,
                                bool minimum) {
  std::vector<double> out;
  out.reserve(index.size() * rows.width);
  for (std::size_t k = 0; k < index.size(); ++k) {
    const std::size_t from = k == 0 ? 0 : index[k - 1] + 1;
    for (std::size_t c = 0; c < rows.width; ++c) {
      double v = rows.at(index[k], c);
      for (std::size_t i = from; i <= index[k]; ++i) {
        v = minimum ? std::min(v, rows.at(i, c)) : std::max(v, rows.at(i, c));
      }
      out.push_back(v);
    }
  }
  return out;
}

// Linear interpolation of the 3-vectors x (rows of `x`) at times `t_query`.
std::vector<double> Interpolate3(const std::vector<double>& t, const Rows& x, double t_query) {
  auto it = std::upper_bound(t.begin(), t.end(), t_query);
  std::size_t hi = std::min<std::size_t>(it - t.begin(), t.size() - 1);
  std::size_t lo = hi == 0 ? 0 : hi - 1;
  const double span = t[hi] - t[lo];
  const double f = span > 0 ? std::clamp((t_query - t[lo]) / span, 0.0, 1.0) : 0.0;
  return {x.at(lo, 0) + f * (x.at(hi, 0) - x.at(lo, 0)), x.at(lo, 1) + f * (x.at(hi, 1) - x.at(lo, 1)),
          x.at(lo, 2) + f * (x.at(hi, 2) - x.at(lo, 2))};
}

std::vector<std::vector<double>> Anchors(const Hdf5Reader& reader, const std::string& path) {
  if (!reader.IsDataset("/config")) {
    throw ViewInputError("'" + path + "' has no /config, so it is not a Slung run file");
  }
  toml::table config;
  try {
    config = toml::parse(reader.ReadText("/config"));
  } catch (const toml::parse_error& e) {
    throw ViewInputError("'" + path + "': /config is not valid TOML: " + std::string(e.description()));
  }
  std::vector<std::vector<double>> anchors;
  if (const toml::array* quads = config["quadrotor"].as_array()) {
    for (const toml::node& q : *quads) {
      std::vector<double> a;
      if (const toml::array* v = q.as_table() ? (*q.as_table())["anchor_m"].as_array() : nullptr) {
        for (const toml::node& x : *v) a.push_back(x.value<double>().value_or(0.0));
      }
      if (a.size() != 3) {
        throw ViewInputError("'" + path + "': /config quadrotor[" +
                             std::to_string(anchors.size() + 1) + "].anchor_m is not a 3-vector");
      }
      anchors.push_back(a);
    }
  }
  return anchors;
}

// The plant-group prefixes of a file: "" for /plant, else "/simbody", "/kane", ….
std::vector<std::string> TrackPrefixes(const Hdf5Reader& reader) {
  std::vector<std::string> prefixes;
  for (const auto& object : reader.ListObjects()) {
    const std::string suffix = "/plant/t";
    const std::string& p = object.path;
    if (object.is_dataset && p.size() >= suffix.size() &&
        p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0) {
      prefixes.push_back(p.substr(0, p.size() - suffix.size()));
    }
  }
  auto rank = [](const std::string& p) { return p.empty() ? 0 : p == "/simbody" ? 1 : p == "/kane" ? 2 : 3; };
  std::stable_sort(prefixes.begin(), prefixes.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return prefixes;
}

void WriteController(const Hdf5Reader& reader, const std::string& path, const std::string& prefix,
                     const std::vector<double>& t_p, const Rows& x_p, std::size_t max_frames,
                     JsonWriter* json) {
  const std::string group = prefix + "/controller";
  if (!reader.IsDataset(group + "/position_error") || !reader.IsDataset(group + "/t") || t_p.empty()) {
    return;
  }
  const std::size_t rows = RowCount(reader, group, {"t", "position_error"});
  if (rows == 0) return;
  const Rows t = ReadRows(reader, path, group + "/t", rows);
  const Rows e_p = ReadRows(reader, path, group + "/position_error", rows);
  Rows reference{{}, 3}, norm{{}, 1};
  for (std::size_t i = 0; i < rows; ++i) {
    const std::vector<double> x = Interpolate3(t_p, x_p, t.values[i]);
    for (int k = 0; k < 3; ++k) reference.values.push_back(x[k] - e_p.at(i, k));
    norm.values.push_back(std::hypot(e_p.at(i, 0), e_p.at(i, 1), e_p.at(i, 2)));
  }
  const std::vector<std::size_t> index = DecimationIndices(rows, max_frames);
  json->Key("path").Numbers(Pick(reference, index));
  json->Key("path_error_norm").BeginObject();
  json->Key("t").Numbers(Pick(t, index), 9);
  json->Key("v").Numbers(PickExtreme(norm, index, /*minimum=*/false));
  json->EndObject();
}

// The plant signals a track replays, in the order WriteTrack reads them.
const std::vector<std::string>& TrackNames() {
  static const std::vector<std::string> names = {"t", "payload_position", "payload_quaternion",
                                                 "quad_position", "quad_quaternion", "cable_vector",
                                                 "cable_tension", "cable_taut"};
  return names;
}

// Names the first missing signal; a campaign run keeps only the payload path.
void CheckTrackDatasets(const Hdf5Reader& reader, const std::string& path, const std::string& prefix) {
  std::vector<std::string> missing;
  for (const std::string& name : TrackNames()) {
    if (!reader.IsDataset(prefix + "/plant/" + name)) missing.push_back(prefix + "/plant/" + name);
  }
  if (missing.empty()) return;
  const std::string more = missing.size() > 1 ? " (and " + std::to_string(missing.size() - 1) + " more)" : "";
  const bool payload_only = reader.IsDataset(prefix + "/plant/payload_position");
  throw ViewInputError(
      "'" + path + "' has no " + missing.front() + more +
      (payload_only ? ": it keeps only the payload path, as a campaign's runs do (log.keep); view the campaign "
                      "directory, or rerun the run with every signal: slung run EXPERIMENT --config "
                      "DIR/runs/NNNNN.toml --set 'log.keep=[\"*\"]' --out FULL.h5"
                    : "; slung view replays the payload, quadrotor and cable signals of slung-load runs"));
}

void WriteTrack(const Hdf5Reader& reader, const std::string& path, const std::string& prefix,
                std::size_t max_frames, JsonWriter* json) {
  const std::string group = prefix + "/plant";
  const std::vector<std::string>& names = TrackNames();
  const std::size_t rows = RowCount(reader, group, names);
  if (rows == 0) throw ViewInputError("'" + path + "': " + group + " has no complete row yet");
  std::vector<Rows> data;
  for (const std::string& name : names) data.push_back(ReadRows(reader, path, group + "/" + name, rows));
  const std::vector<std::size_t> index = DecimationIndices(rows, max_frames);
  json->BeginObject();
  json->Key("label").String(prefix.empty() ? "plant" : prefix.substr(1));
  json->Key("t").Numbers(Pick(data[0], index), 9);
  for (std::size_t k = 1; k + 1 < names.size(); ++k) json->Key(names[k]).Numbers(Pick(data[k], index));
  json->Key("cable_taut").Numbers(PickExtreme(data.back(), index, /*minimum=*/true));
  WriteController(reader, path, prefix, data[0].values, data[1], max_frames, json);
  json->EndObject();
}

}  // namespace

std::vector<std::size_t> DecimationIndices(std::size_t n, std::size_t max_frames) {
  const std::size_t m = std::min(n, std::max<std::size_t>(max_frames, 2));
  std::vector<std::size_t> index;
  if (m == 1) return {0};
  for (std::size_t k = 0; k < m; ++k) {
    index.push_back(static_cast<std::size_t>(
        std::llround(static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(m - 1))));
  }
  return index;
}

void WriteRunData(const std::string& path, std::size_t max_frames, JsonWriter* json) {
  std::optional<Hdf5Reader> opened;
  try {
    opened.emplace(path);
  } catch (const std::exception& e) {
    throw ViewInputError("'" + path + "' is not a Slung run file (not readable as HDF5): " + e.what());
  }
  const Hdf5Reader& reader = *opened;
  const std::vector<std::string> prefixes = TrackPrefixes(reader);
  if (prefixes.empty()) {
    const auto experiment = reader.Attribute("/", "experiment");
    throw ViewInputError("'" + path + "' has no /plant group" +
                         (experiment ? " (experiment '" + *experiment + "')" : std::string()) +
                         "; slung view replays slung-load runs (slung run or slung compare files)");
  }
  for (const std::string& prefix : prefixes) CheckTrackDatasets(reader, path, prefix);
  const std::vector<std::vector<double>> anchors = Anchors(reader, path);
  const std::vector<std::uint64_t> quad_shape = reader.Shape(prefixes[0] + "/plant/quad_position");
  const std::size_t n_quads = quad_shape.size() == 3 ? static_cast<std::size_t>(quad_shape[1]) : 0;
  if (n_quads == 0 || anchors.size() != n_quads) {
    throw ViewInputError("'" + path + "': /config lists " + std::to_string(anchors.size()) +
                         " quadrotors but the plant logs " + std::to_string(n_quads));
  }
  const auto status = reader.Attribute("/", "status");
  const bool partial = path.size() > 8 && path.compare(path.size() - 8, 8, ".partial") == 0;
  const auto experiment = reader.Attribute("/", "experiment");
  json->BeginObject();
  json->Key("kind").String("run");
  json->Key("title").String(FileLabel(path) + (experiment ? " (" + *experiment + ")" : ""));
  json->Key("status").String(status && !partial ? *status : "incomplete (never closed)");
  json->Key("n_quads").Number(static_cast<double>(n_quads));
  json->Key("anchors_P_m").BeginArray();
  for (const auto& a : anchors) json->Numbers(a, 9);
  json->EndArray();
  json->Key("tracks").BeginArray();
  for (const std::string& prefix : prefixes) WriteTrack(reader, path, prefix, max_frames, json);
  json->EndArray();
  json->EndObject();
}

}  // namespace slung::experiments
