#pragma once

#include <string>

namespace slung::experiments {

/// Process exit codes of `slung` (BSD sysexits where one applies).
namespace exit_code {
constexpr int kOk = 0;
constexpr int kToleranceExceeded = 1;  ///< `slung compare`: a --tol-* bound was exceeded.
constexpr int kNumericalFailure = 3;  ///< the simulation failed; file status "failed: …".
constexpr int kUsage = 64;            ///< EX_USAGE: bad command line.
constexpr int kDataError = 65;        ///< EX_DATAERR: bad configuration value or key.
constexpr int kNoInput = 66;          ///< EX_NOINPUT: a --config or inspected file is missing.
constexpr int kUnavailable = 69;      ///< EX_UNAVAILABLE: a campaign engine (GNU parallel, sbatch) is missing.
constexpr int kSoftware = 70;         ///< EX_SOFTWARE: internal error (a bug).
constexpr int kOutOfMemory = 71;      ///< EX_OSERR: out of memory; status "failed: OUT_OF_MEMORY".
constexpr int kCannotCreate = 73;     ///< EX_CANTCREAT: the output exists (use --force).
constexpr int kIoError = 74;          ///< EX_IOERR: the output cannot be written.
/// EX_TEMPFAIL: a campaign ended with runs still pending (an engine or a
/// worker failed); the same command resumes it.
constexpr int kIncomplete = 75;
constexpr int kSigHup = 129;          ///< 128 + SIGHUP.
constexpr int kSigInt = 130;          ///< 128 + SIGINT.
constexpr int kSigTerm = 143;         ///< 128 + SIGTERM.

/// Every code with its meaning, for `slung --help`.
struct Meaning {
  int code;
  const char* text;
};
inline constexpr Meaning kMeanings[] = {
    {kOk, "ok"},
    {kToleranceExceeded, "compare tolerance exceeded or check-gains condition failed"},
    {kNumericalFailure, "numerical failure"},
    {kUsage, "usage"},
    {kDataError, "bad configuration"},
    {kNoInput, "missing input file"},
    {kUnavailable, "campaign engine not installed"},
    {kSoftware, "internal error"},
    {kOutOfMemory, "out of memory"},
    {kCannotCreate, "output exists (use --force)"},
    {kIoError, "I/O error"},
    {kIncomplete, "campaign incomplete: run the same command again to resume"},
    {kSigHup, "interrupted by SIGHUP"},
    {kSigInt, "interrupted by SIGINT"},
    {kSigTerm, "interrupted by SIGTERM"},
};

/// "Exit codes: 0 ok, 1 ..., 143 interrupted by SIGTERM."
inline std::string Footer() {
  std::string out = "Exit codes:";
  for (const Meaning& m : kMeanings) {
    out += (out.back() == ':' ? " " : ", ") + std::to_string(m.code) + " " + m.text;
  }
  return out + ".";
}
}  // namespace exit_code

}  // namespace slung::experiments
