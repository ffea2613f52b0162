#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdf5_handle.h"
#include "hdf5_time_series.h"
#include "record_sink.h"
#include "signal_info.h"

namespace slung {

/// Another process is writing the same output (its `.partial` is locked).
class Hdf5FileBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A crash-safe HDF5 trajectory file.
///
/// The file is written as `<path>.partial` (PartialPathFor: a shorter name
/// when that would exceed NAME_MAX) and renamed to `<path>` only by Close(),
/// after the root attribute `status` is written. The `.partial` is created
/// exclusively and held under flock(LOCK_EX) for the file's lifetime, so two
/// runs never write one file; Close() refuses to rename when the `.partial`
/// was removed or replaced meanwhile. Only a regular file (or nothing) is ever
/// replaced: a device, FIFO, directory or symbolic link at `<path>` is refused. A run that crashes
/// or is killed therefore never leaves a file under the final name; whatever
/// was flushed stays readable in the `.partial` file (`slung inspect` reports
/// it). Buffered rows and HDF5 metadata are flushed (H5Fflush) at least every
/// flush_interval_s of wall time (1 s by default) when MaybeFlush() is called,
/// which Hdf5Logger does after every sample.
///
/// Root attributes written at creation: `slung_version`, `git_sha`,
/// `git_dirty` (int 0/1, from the build). Callers add `command_line`,
/// `seed`, `experiment` with SetAttribute; Close() adds `status`
/// ("ok", "failed: …", "interrupted").
///
/// Every HDF5 identifier is owned by an Hdf5Handle (RAII). The file uses the
/// default (earliest) file format, so an unclosed file has no
/// "file already open" consistency flag and stays readable.
class Hdf5File final : public RecordSink {
 public:
  /// Creates `<path>.partial`. Unless `overwrite`, throws std::invalid_argument
  /// when `<path>` or `<path>.partial` exists (nothing on disk is touched).
  /// Throws Hdf5Error when the file cannot be created (e.g. the directory is
  /// missing or not writable).
  /// Throws Hdf5FileBusy when another process holds the `.partial`, and
  /// std::invalid_argument when `<path>` or the `.partial` is not a regular file.
  explicit Hdf5File(std::string path, bool overwrite = false);
  /// Closes handles without renaming: an unclosed file stays `.partial`.
  ~Hdf5File() override;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  /// `<path>.partial`, or, when its file name would exceed NAME_MAX, the
  /// first 200 characters of the name, a hash of the whole name and `.partial`.
  static std::string PartialPathFor(const std::string& path);
  /// "" when `path` is absent or a regular file; otherwise what it is
  /// ("a directory", "a character device", "a FIFO", …).
  static std::string NonRegularKind(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_path_; }
  bool is_open() const { return static_cast<bool>(file_); }

  /// Root attributes (replaced if present).
  void SetAttribute(const std::string& name, const std::string& value) override;
  void SetAttribute(const std::string& name, const char* value) {
    SetAttribute(name, std::string(value));
  }
  void SetAttribute(const std::string& name, std::int64_t value) override;
  void SetAttribute(const std::string& name, double value) override;

  /// Writes a scalar UTF-8 string dataset (e.g. "/config").
  void WriteText(const std::string& dataset_path, const std::string& text) override;
  /// Writes a scalar float64 dataset with `units` and `description` attributes
  /// (e.g. a /summary metric).
  void WriteScalar(const std::string& dataset_path, double value, const std::string& units,
                   const std::string& description) override;
  /// Writes a 1-D float64 dataset with `units` and `description` attributes.
  void WriteVector(const std::string& dataset_path, const std::vector<double>& values,
                   const std::string& units, const std::string& description) override;

  /// Creates an extendible dataset of shape (n, *info.shape) at `dataset_path`
  /// whose `time` attribute is `time_path`. The returned reference stays valid
  /// for the file's lifetime.
  Hdf5TimeSeries& CreateTimeSeries(const std::string& dataset_path, const SignalInfo& info,
                                   const std::string& time_path) override;

  /// Writes all buffered rows and flushes HDF5 to disk. A write failure
  /// throws Hdf5Error naming the file and the errno, and is remembered.
  void Flush() override;
  /// The first write failure seen ("" when none): later failures of the
  /// same file are consequences of it.
  const std::string& write_error() const override { return write_error_; }
  /// Flush() when at least flush_interval_s of wall time passed since the last one.
  void MaybeFlush() override;
  void set_flush_interval_s(double seconds) { flush_interval_s_ = seconds; }
  long num_flushes() const { return num_flushes_; }

  /// Writes `status`, flushes, closes and renames `<path>.partial` → `<path>`.
  /// After a write failure (now or earlier) it keeps what reached the disk,
  /// writes status "failed: I/O error: …" and renames when that still fits
  /// (Flush refuses writes that would not leave room for it), and throws
  /// Hdf5Error naming the file, the errno and where the data are. Other
  /// failures throw with the file left `.partial`. Idempotent.
  void Close(const std::string& status);

 private:
  void CheckOpen(const std::string& what) const;
  void OpenLocked(bool overwrite);
  void Preflight(std::size_t raw_bytes);
  void Abandon();
  void RepairEndOfFile() const;
  bool WriteStatusAfterFailure(const std::string& status);
  [[noreturn]] void CloseAfterWriteFailure();
  void RecordWriteError(const std::string& what, int error_number);
  [[noreturn]] void ThrowWriteError(const std::string& what, int error_number);

  std::string path_;
  std::string partial_path_;
  int lock_fd_ = -1;
  std::string write_error_;
  std::uint64_t unflushed_raw_bytes_ = 0;  ///< raw bytes written since the last flush
  Hdf5Handle file_;
  std::vector<std::unique_ptr<Hdf5TimeSeries>> series_;
  double flush_interval_s_ = 1.0;
  std::chrono::steady_clock::time_point last_flush_;
  long num_flushes_ = 0;
};

}  // namespace slung
