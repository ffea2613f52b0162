#pragma once

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "record_sink.h"

namespace slung {

/// A RecordSink in memory: what a run file would hold, as plain containers.
/// Used for in-process runs (the Python module's run and rollout). Not
/// thread-safe: one record per run, as one Hdf5File per run.
class MemoryRecord final : public RecordSink {
 public:
  using Attribute = std::variant<std::string, std::int64_t, double>;
  /// A dataset: a series (rows × info.shape, row-major in `values`), a scalar
  /// or vector (shape {} or {n}), or text.
  struct Dataset {
    SignalInfo info;        ///< shape of one row for a series; of the whole for others
    bool series = false;    ///< true for a time series (first axis = rows)
    std::string time_path;  ///< a series' time axis
    std::vector<double> values;
    std::string text;       ///< for a text dataset (is_text)
    bool is_text = false;
    std::int64_t rows() const;
  };

  MemoryRecord();
  ~MemoryRecord() override;
  MemoryRecord(const MemoryRecord&) = delete;
  MemoryRecord& operator=(const MemoryRecord&) = delete;

  void SetAttribute(const std::string& name, const std::string& value) override;
  void SetAttribute(const std::string& name, std::int64_t value) override;
  void SetAttribute(const std::string& name, double value) override;
  using RecordSink::SetAttribute;
  void WriteText(const std::string& dataset_path, const std::string& text) override;
  void WriteScalar(const std::string& dataset_path, double value, const std::string& units,
                   const std::string& description) override;
  void WriteVector(const std::string& dataset_path, const std::vector<double>& values,
                   const std::string& units, const std::string& description) override;
  TimeSeriesSink& CreateTimeSeries(const std::string& dataset_path, const SignalInfo& info,
                                   const std::string& time_path) override;
  const std::string& write_error() const override { return no_error_; }

  const std::map<std::string, Attribute>& attributes() const { return attributes_; }
  /// Every dataset by its path; a series holds its rows.
  const std::map<std::string, Dataset>& datasets() const { return datasets_; }
  /// nullptr when `path` was not written.
  const Dataset* Find(const std::string& path) const;

 private:
  class Series;
  Dataset& Put(const std::string& path);
  std::map<std::string, Attribute> attributes_;
  std::map<std::string, Dataset> datasets_;  // std::map: references stay valid on insert
  std::vector<std::unique_ptr<Series>> series_;
  std::string no_error_;
};

}  // namespace slung
