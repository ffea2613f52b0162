#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <hdf5.h>

#include "hdf5_handle.h"
#include "record_sink.h"
#include "signal_info.h"

namespace slung {

/// One extendible HDF5 dataset of shape (n, *info.shape) that grows by one
/// row per Append: float64, chunked along time (about 32 KiB per chunk),
/// shuffle + deflate level 4. Attributes: `units`, `frame`, `description`
/// (from the SignalInfo) and `time` (path of the 1-D dataset holding the
/// time of each row). No dimension scales: Debian's PyTables/pandas readers
/// crash on them.
///
/// Rows are buffered in memory and written a chunk at a time, or when
/// Flush() is called (Hdf5File flushes all series periodically), so an
/// interrupted run loses at most the rows since the last flush.
/// Created only by Hdf5File.
class Hdf5TimeSeries final : public TimeSeriesSink {
 public:
  Hdf5TimeSeries(hid_t file, std::string path, SignalInfo info, std::string time_path);
  Hdf5TimeSeries(const Hdf5TimeSeries&) = delete;
  Hdf5TimeSeries& operator=(const Hdf5TimeSeries&) = delete;

  const std::string& path() const { return path_; }
  const SignalInfo& info() const override { return info_; }
  /// Rows appended so far (written or buffered).
  std::int64_t rows() const override { return written_rows_ + buffered_rows(); }
  int chunk_rows() const { return chunk_rows_; }

  /// Appends one row of info().size() values. Throws std::logic_error after
  /// the file was closed.
  void Append(const double* row) override;
  using TimeSeriesSink::Append;

  /// Writes buffered rows to the file (not an H5Fflush).
  void Flush();

  /// Called with the failing operation and errno when a write inside Append
  /// fails (before the Hdf5Error propagates), so the owning file learns of it.
  /// Called with the raw bytes about to be written before every write, so
  /// the owning file can refuse (throw) a write that would not fit.
  /// Drops the buffered rows and closes the dataset without writing (after a
  /// write failure).
  void Discard() {
    buffer_.clear();
    dataset_.reset();
  }

  void set_write_guard(std::function<void(std::size_t)> guard) { guard_ = std::move(guard); }
  /// Bytes buffered and not yet written.
  std::size_t buffered_bytes() const { return buffer_.size() * sizeof(double); }

  void set_write_error_handler(std::function<void(const std::string&, int)> handler) {
    on_write_error_ = std::move(handler);
  }
  /// Flushes and releases the dataset; later Appends throw.
  void Close();

 private:
  std::function<void(const std::string&, int)> on_write_error_;
  std::function<void(std::size_t)> guard_;
  std::int64_t buffered_rows() const {
    return static_cast<std::int64_t>(buffer_.size()) / row_size_;
  }

  std::string path_;
  SignalInfo info_;
  std::int64_t row_size_;
  int chunk_rows_;
  Hdf5Handle dataset_;
  std::vector<double> buffer_;
  std::int64_t written_rows_ = 0;
};

}  // namespace slung
