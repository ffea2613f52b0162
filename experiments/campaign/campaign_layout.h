#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace slung::experiments::campaign {

/// The files of a campaign directory DIR:
///   DIR/spec.toml          the spec as given
///   DIR/runs/NNNNN.toml    run NNNNN's full effective config (5 digits, from 00000)
///   DIR/runs/NNNNN.h5      its file (NNNNN.h5.partial while it runs)
///   DIR/runs/NNNNN.log     its stdout and stderr
///   DIR/runs/NNNNN.invalid its config's validation problems, one a line
///   DIR/summary.csv, DIR/summary.h5, DIR/joblog (parallel), DIR/slurm/ (slurm)
///   DIR/lock               locked (flock) by the running driver, naming it
struct Layout {
  std::string dir;

  std::string Stem(std::int64_t run) const;  ///< DIR/runs/NNNNN
  std::string Toml(std::int64_t run) const { return Stem(run) + ".toml"; }
  std::string H5(std::int64_t run) const { return Stem(run) + ".h5"; }
  std::string Log(std::int64_t run) const { return Stem(run) + ".log"; }
  std::string Invalid(std::int64_t run) const { return Stem(run) + ".invalid"; }
  std::string Runs() const { return dir + "/runs"; }
  std::string Spec() const { return dir + "/spec.toml"; }
  std::string Pending() const { return dir + "/pending.txt"; }
  std::string Lock() const { return dir + "/lock"; }
};

/// The one `campaign run` driver of a directory: an exclusive flock(2) on
/// DIR/lock (DIR must exist), held until this object or the process ends (a
/// killed driver frees it). The file names its holder: "pid N on HOST since
/// TIME". Not inherited by children (close-on-exec).
class DirectoryLock {
 public:
  DirectoryLock() = default;
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  enum class Result { kTaken, kBusy, kError };
  /// Takes the lock. kBusy: another process holds it (*text gets what the
  /// file names); kError: the file cannot be opened or locked (*text says why).
  Result Acquire(const Layout& layout, std::string* text);

 private:
  int fd_ = -1;
};

/// "00042".
std::string RunName(std::int64_t run);

/// A run's state as read from its files. A file's root `status` attribute
/// decides: "ok" → kOk, "failed: …" → kFailed; a .invalid file → kInvalid;
/// anything else (no file, a .partial, status "interrupted" or "failed: I/O
/// error: …", a file whose object headers or /summary values cannot be read,
/// a FIFO or other non-regular file) → kMissing, which is run (again).
struct RunStatus {
  enum class State { kOk, kFailed, kInvalid, kMissing };
  State state = State::kMissing;
  std::string text;  ///< the status attribute, the validation problems, or "missing"/"interrupted"
};

RunStatus ReadRunStatus(const Layout& layout, std::int64_t run);

/// A campaign file that cannot be written (a full disk, no permission).
class CampaignIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a whole regular file (and a FIFO when `allow_fifo`), at most
/// `max_bytes` of it; false when it cannot be read or is another kind of file
/// (a directory, a device, a FIFO that might never be written: no read blocks).
bool ReadFile(const std::string& path, std::string* text, bool allow_fifo = false,
              std::size_t max_bytes = static_cast<std::size_t>(-1));
/// Writes a whole file via a temporary and a rename; throws CampaignIoError
/// (naming the file and the errno, the temporary removed) on failure.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace slung::experiments::campaign
