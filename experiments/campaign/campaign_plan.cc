#include "campaign_plan.h"

#include <sys/statvfs.h>

#include <filesystem>

#include "campaign_sampler.h"
#include "config_builder.h"

namespace slung::experiments::campaign {

namespace {

std::string Mib(std::uint64_t bytes) {
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024.0);
  char text[64];
  std::snprintf(text, sizeof(text), mib < 10.0 ? "%.2f MiB" : "%.0f MiB", mib);
  return text;
}

// The nearest existing directory at or above `dir` (statvfs needs one).
std::string ExistingParent(const std::string& dir) {
  std::filesystem::path p(dir);
  std::error_code ec;
  while (!p.empty() && !std::filesystem::is_directory(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  return p.empty() ? "." : p.string();
}

std::uint64_t Product(std::uint64_t a, std::uint64_t b) {
  std::uint64_t out = 0;
  return __builtin_mul_overflow(a, b, &out) ? UINT64_MAX : out;
}

}  // namespace

std::string CheckRunCount(const CampaignSpec& spec, std::int64_t max_runs) {
  const std::int64_t total = spec.total_runs();
  if (total <= max_runs) return "";
  const std::string count = total == INT64_MAX ? "9223372036854775807 or more" : std::to_string(total);
  return "the spec plans " + count + " runs (runs = " + std::to_string(spec.runs) + " x " +
         std::to_string(spec.grid_points) + " grid point" + (spec.grid_points == 1 ? "" : "s") +
         "), more than the limit of " + std::to_string(max_runs) +
         "; lower `runs` or the grid, or raise the limit with --max-runs N (at most " +
         std::to_string(kMaxMaxRuns) + ")";
}

SpaceNeed EstimatePlan(const CampaignSpec& spec, const Layout& layout, std::uint64_t config_bytes) {
  std::uint64_t tomls = 0, files = 0;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(layout.Runs(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string ext = it->path().extension().string();
    tomls += ext == ".toml" ? 1 : 0;
    files += ext == ".h5" ? 1 : 0;
  }
  const auto total = static_cast<std::uint64_t>(spec.total_runs());
  const std::uint64_t new_tomls = total > tomls ? total - tomls : 0;
  const std::uint64_t new_files = total > files ? total - files : 0;
  SpaceNeed need;
  const std::uint64_t config_part = Product(new_tomls, config_bytes);
  const std::uint64_t file_part = Product(new_files, kMinRunFileBytes);
  need.bytes = config_part > UINT64_MAX - file_part ? UINT64_MAX : config_part + file_part;
  need.files = Product(new_tomls, 1) + Product(new_files, 2);
  return need;
}

std::string CheckFreeSpace(const Layout& layout, const SpaceNeed& need, std::int64_t runs) {
  struct statvfs fs {};
  const std::string where = ExistingParent(layout.dir);
  if (::statvfs(where.c_str(), &fs) != 0) return "";  // nothing to check against; the writes will tell
  const std::uint64_t free_bytes = Product(fs.f_bavail, fs.f_frsize);
  // f_files == 0: a file system without an inode limit (e.g. btrfs reports 0).
  const bool inodes_short = fs.f_files != 0 && need.files > fs.f_favail;
  if (need.bytes <= free_bytes && !inodes_short) return "";
  return "the plan of " + std::to_string(runs) + " runs needs at least " + Mib(need.bytes) + " and " +
         std::to_string(need.files) + " files in '" + layout.dir + "', but its file system ('" + where +
         "') has " + Mib(free_bytes) + " and " + std::to_string(fs.f_favail) +
         " files free; free space, choose another --out, lower `runs`, or pass --no-space-check";
}

std::string RunConfigText(const CampaignSpec& spec, const toml::table& base, std::int64_t run,
                          std::vector<std::string>* problems) {
  return ToTomlText(RunConfig(spec, base, SampleRun(spec, run), problems));
}

Plan PlanRuns(const CampaignSpec& spec, const Layout& layout, bool retry_failed, bool write, bool clean,
              const std::atomic<int>* stop) {
  Plan plan;
  const toml::table base = spec.BaseConfig();
  for (std::int64_t run = 0; run < spec.total_runs(); ++run) {
    if (stop != nullptr && (plan.stop_signal = stop->load()) != 0) return plan;
    std::vector<std::string> problems;
    const std::string config = RunConfigText(spec, base, run, &problems);
    std::string existing;
    if (write && (!ReadFile(layout.Toml(run), &existing) || existing != config)) {
      WriteFileAtomically(layout.Toml(run), config);
    }
    if (!problems.empty()) {
      std::string lines;
      for (const auto& p : problems) lines += p + "\n";
      if (write && (!ReadFile(layout.Invalid(run), &existing) || existing != lines)) {
        WriteFileAtomically(layout.Invalid(run), lines);
      }
      ++plan.invalid;
      continue;
    }
    const RunStatus status = ReadRunStatus(layout, run);
    if (status.state == RunStatus::State::kOk) continue;
    if (status.state == RunStatus::State::kFailed && !retry_failed) continue;
    if (clean) {  // a stale file of a run to run again; a special file stays (the run refuses it)
      std::error_code ec;
      for (const std::string& p : {layout.H5(run), layout.H5(run) + ".partial"}) {
        if (std::filesystem::is_regular_file(std::filesystem::symlink_status(p, ec))) std::filesystem::remove(p, ec);
      }
    }
    plan.pending.push_back(run);
  }
  return plan;
}

}  // namespace slung::experiments::campaign
