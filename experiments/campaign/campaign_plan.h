#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "campaign_layout.h"
#include "campaign_spec.h"

namespace slung::experiments::campaign {

/// The default bound on runs × grid points of one campaign (`--max-runs` raises it).
constexpr std::int64_t kDefaultMaxRuns = 1000000;
/// The largest `--max-runs` (run files are named by index; beyond this a plan
/// would not finish in any useful time).
constexpr std::int64_t kMaxMaxRuns = 1000000000000LL;
/// A lower bound of one run file's size, bytes: the file of a 0.01 s (or a
/// 0.5 s) sec5 Kane run with the campaign's default [log] is 47568 bytes (its
/// skeleton: /config, /summary, the attributes, the first chunks); longer runs
/// and more kept signals add to it, and 40 KiB leaves room for experiments
/// with fewer metrics.
constexpr std::uint64_t kMinRunFileBytes = 40 * 1024;

/// "" when the spec's runs × grid points is within `max_runs`, otherwise the
/// message (naming the count, the limit and the fix).
std::string CheckRunCount(const CampaignSpec& spec, std::int64_t max_runs);

/// What a plan writes into DIR at least: every missing run config (its size
/// `config_bytes`, the size of run 0's), and for every run without a file a
/// run file of kMinRunFileBytes and a log; 3 inodes a run.
struct SpaceNeed {
  std::uint64_t bytes = 0;
  std::uint64_t files = 0;
};
SpaceNeed EstimatePlan(const CampaignSpec& spec, const Layout& layout, std::uint64_t config_bytes);

/// "" when the file system of DIR (or of its nearest existing parent) has
/// room for `need` (statvfs: blocks and inodes free to unprivileged users),
/// otherwise the message naming both and the fixes.
std::string CheckFreeSpace(const Layout& layout, const SpaceNeed& need, std::int64_t runs);

/// The plan of a `campaign run`: the runs still to run (in order), or the
/// stop signal that ended planning.
struct Plan {
  std::vector<std::int64_t> pending;
  std::int64_t invalid = 0;
  int stop_signal = 0;  ///< non-zero: planning stopped at a signal (no file is half-written)
};

/// Decides each run's fate from its files. With `write`, writes each run's
/// config (and .invalid) when it differs, and with `clean`, removes the stale
/// regular files of each run to run again. Checks `stop` before every run.
Plan PlanRuns(const CampaignSpec& spec, const Layout& layout, bool retry_failed, bool write, bool clean,
              const std::atomic<int>* stop);

/// Run `run`'s config as TOML text (and its validation problems).
std::string RunConfigText(const CampaignSpec& spec, const toml::table& base, std::int64_t run,
                          std::vector<std::string>* problems);

}  // namespace slung::experiments::campaign
