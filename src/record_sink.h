#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "signal_info.h"

namespace slung {

/// One growing series of rows of shape info().shape, written by a logger.
class TimeSeriesSink {
 public:
  virtual ~TimeSeriesSink() = default;
  /// Appends one row of info().size() values.
  virtual void Append(const double* row) = 0;
  void Append(double value) { Append(&value); }
  virtual const SignalInfo& info() const = 0;
  /// Rows appended so far.
  virtual std::int64_t rows() const = 0;
};

/// Where a run records what it produces: root attributes, scalar and vector
/// datasets, time series, addressed by HDF5-style paths ("/plant/t").
///
/// Hdf5File writes them to a crash-safe file; MemoryRecord keeps them in
/// memory, with no HDF5 call, so that many runs can record in parallel
/// threads (Debian's HDF5 serializes every call behind one global lock).
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  /// Root attributes (replaced if present).
  virtual void SetAttribute(const std::string& name, const std::string& value) = 0;
  virtual void SetAttribute(const std::string& name, std::int64_t value) = 0;
  virtual void SetAttribute(const std::string& name, double value) = 0;
  void SetAttribute(const std::string& name, const char* value) {
    SetAttribute(name, std::string(value));
  }
  /// A scalar text dataset (e.g. "/config").
  virtual void WriteText(const std::string& dataset_path, const std::string& text) = 0;
  /// A scalar float64 dataset with units and description (e.g. a /summary metric).
  virtual void WriteScalar(const std::string& dataset_path, double value, const std::string& units,
                           const std::string& description) = 0;
  /// A 1-D float64 dataset with units and description.
  virtual void WriteVector(const std::string& dataset_path, const std::vector<double>& values,
                           const std::string& units, const std::string& description) = 0;
  /// A series of shape (n, *info.shape) whose time axis is `time_path`. The
  /// reference stays valid for the sink's lifetime.
  virtual TimeSeriesSink& CreateTimeSeries(const std::string& dataset_path, const SignalInfo& info,
                                           const std::string& time_path) = 0;
  /// Makes what was recorded durable now (no-op in memory).
  virtual void Flush() {}
  /// Flush() when the sink's own interval has passed (no-op in memory).
  virtual void MaybeFlush() {}
  /// The first write failure seen ("" when none).
  virtual const std::string& write_error() const = 0;
};

}  // namespace slung
