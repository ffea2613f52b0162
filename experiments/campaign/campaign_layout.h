#pragma once

#include <cstdint>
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
};

/// "00042".
std::string RunName(std::int64_t run);

/// A run's state as read from its files. A file's root `status` attribute
/// decides: "ok" → kOk, "failed: …" → kFailed; a .invalid file → kInvalid;
/// anything else (no file, a .partial, status "interrupted", an unreadable
/// file) → kMissing, which is run (again).
struct RunStatus {
  enum class State { kOk, kFailed, kInvalid, kMissing };
  State state = State::kMissing;
  std::string text;  ///< the status attribute, the validation problems, or "missing"/"interrupted"
};

RunStatus ReadRunStatus(const Layout& layout, std::int64_t run);

/// Reads a whole file; false when it cannot be read.
bool ReadFile(const std::string& path, std::string* text);
/// Writes a whole file via a temporary and a rename; throws on failure.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace slung::experiments::campaign
