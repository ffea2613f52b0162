#include "campaign_command.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "campaign_engines.h"
#include "campaign_layout.h"
#include "campaign_sampler.h"
#include "campaign_spec.h"
#include "campaign_summary.h"
#include "campaign_worker.h"
#include "config_builder.h"
#include "exit_codes.h"
#include "slung_main.h"

namespace slung::experiments::campaign {

namespace {

constexpr long long kMaxJobs = 10000;

std::atomic<int> g_campaign_signal{0};
extern "C" void HandleCampaignSignal(int signal) { g_campaign_signal.store(signal); }

// SIGINT/SIGTERM set the stop signal and interrupt waitpid (no SA_RESTART).
class CampaignSignalScope {
 public:
  CampaignSignalScope() {
    struct sigaction action {};
    action.sa_handler = HandleCampaignSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~CampaignSignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  CampaignSignalScope(const CampaignSignalScope&) = delete;
  CampaignSignalScope& operator=(const CampaignSignalScope&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// Reads and validates a spec; prints the problems.
int LoadSpec(const std::string& path, std::string* text, CampaignSpec* spec) {
  if (!ReadFile(path, text)) {
    std::cerr << "slung campaign: spec '" << path << "' does not exist or cannot be read\n";
    return exit_code::kNoInput;
  }
  std::vector<std::string> problems;
  *spec = ParseCampaignSpec(*text, path, &problems);
  if (problems.empty()) return exit_code::kOk;
  for (const auto& p : problems) std::cerr << "slung campaign: spec error: " << p << "\n";
  std::cerr << "slung campaign: " << problems.size() << " spec problem" << (problems.size() == 1 ? "" : "s")
            << " in " << path << "\n";
  return exit_code::kDataError;
}

// -j and --time-limit (CLI::PositiveNumber would accept nan and print its
// double range, 300 digits, for -j 0).
std::string CheckJobs(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() && *end == '\0' && errno == 0 && n >= 1 && n <= kMaxJobs) return "";
  return "-j " + text.substr(0, 40) + ": give the number of concurrent runs, a whole number from 1 to " +
         std::to_string(kMaxJobs) + " (default: the number of cores)";
}

std::string CheckTimeLimit(const std::string& text) {
  char* end = nullptr;
  const double minutes = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0' && std::isfinite(minutes) && minutes > 0.0 && minutes <= 1e7) return "";
  return "--time-limit " + text.substr(0, 40) + ": give the per-run wall limit in minutes, a number > 0 and <= 1e7";
}

void PrintCounts(const StatusCounts& c, std::int64_t total) {
  std::cout << "ok: " << c.ok << "\nfailed: " << c.failed << "\ninvalid: " << c.invalid
            << "\nmissing: " << c.missing << "\ntotal: " << total << "\n";
}

// Whether DIR holds anything but a lock file (a driver that died before
// writing spec.toml leaves only that).
bool HoldsOtherFiles(const Layout& layout) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::directory_iterator it(layout.dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename() != "lock") return true;
  }
  return false;
}

// Prepares DIR for `spec`: refuses another campaign's DIR (unless force) and
// a DIR another driver holds (*lock), and writes spec.toml.
int PrepareDirectory(const std::string& text, bool force, const Layout& layout, DirectoryLock* lock) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::string old;
  const bool other = ReadFile(layout.Spec(), &old) && CampaignIdentity(old) != CampaignIdentity(text);
  if (other && !force) {
    std::cerr << "slung campaign: '" << layout.dir
              << "' holds a different campaign (its spec.toml differs in more than `runs`); pass "
                 "--force to discard its runs or choose another --out\n";
    return exit_code::kCannotCreate;
  }
  if (old.empty() && fs::exists(layout.dir, ec) && HoldsOtherFiles(layout) && !force) {
    std::cerr << "slung campaign: '" << layout.dir
              << "' exists and is not a campaign directory (no spec.toml); pass --force or choose another --out\n";
    return exit_code::kCannotCreate;
  }
  fs::create_directories(layout.dir, ec);
  std::string holder;
  const DirectoryLock::Result locked = ec ? DirectoryLock::Result::kError : lock->Acquire(layout, &holder);
  if (locked == DirectoryLock::Result::kBusy) {
    std::cerr << "slung campaign: '" << layout.dir << "' is in use by another campaign driver (" << holder
              << "); wait for it to end or stop it, then run this command again\n";
    return exit_code::kCannotCreate;
  }
  if (locked == DirectoryLock::Result::kError) {
    std::cerr << "slung campaign: " << (ec ? "cannot create '" + layout.dir + "': " + ec.message() : holder) << "\n";
    return exit_code::kIoError;
  }
  if (other) {
    for (const char* name : {"runs", "slurm", "summary.csv", "summary.h5", "joblog", "pending.txt"}) {
      fs::remove_all(layout.dir + "/" + name, ec);
    }
  }
  fs::create_directories(layout.Runs(), ec);
  if (ec) {
    std::cerr << "slung campaign: cannot create '" << layout.Runs() << "': " << ec.message() << "\n";
    return exit_code::kIoError;
  }
  if (old != text) WriteFileAtomically(layout.Spec(), text);
  return exit_code::kOk;
}

// Writes each run's config (and .invalid) and returns the runs still to run;
// with `clean`, removes their stale files.
std::vector<std::int64_t> PlanRuns(const CampaignSpec& spec, const Layout& layout, bool retry_failed,
                                   bool clean) {
  std::vector<std::int64_t> pending;
  const toml::table base = spec.BaseConfig();
  for (std::int64_t run = 0; run < spec.total_runs(); ++run) {
    std::vector<std::string> problems;
    const std::string config = ToTomlText(RunConfig(spec, base, SampleRun(spec, run), &problems));
    std::string existing;
    if (!ReadFile(layout.Toml(run), &existing) || existing != config) {
      WriteFileAtomically(layout.Toml(run), config);
    }
    if (!problems.empty()) {
      std::string lines;
      for (const auto& p : problems) lines += p + "\n";
      if (!ReadFile(layout.Invalid(run), &existing) || existing != lines) {
        WriteFileAtomically(layout.Invalid(run), lines);
      }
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
    pending.push_back(run);
  }
  return pending;
}

}  // namespace

struct CampaignCommand::Options {
  CLI::App* campaign = nullptr;
  CLI::App* run = nullptr;
  CLI::App* status = nullptr;
  CLI::App* summarize = nullptr;
  CLI::App* worker = nullptr;
  std::string spec_path, out, dir;
  int report_fd = -1;
  bool force = false, retry_failed = false;
  EngineOptions engine;
};

CampaignCommand::CampaignCommand(CLI::App* app) : options_(std::make_unique<Options>()) {
  Options& o = *options_;
  o.campaign = app->add_subcommand("campaign", "Many seeded runs of one experiment: run, status, summarize");
  o.campaign->require_subcommand(1);
  o.run = o.campaign->add_subcommand("run", "Run (or resume) a campaign into DIR");
  o.run->add_option("spec", o.spec_path, "Campaign spec (TOML: experiment, runs, seed, [base], [[vary]])")
      ->required();
  o.run->add_option("--out,-o", o.out, "Campaign directory (resumed when it holds the same spec)")->required();
  o.run->add_option("--engine", o.engine.engine, "local (default), parallel (GNU parallel) or slurm")
      ->check(CLI::IsMember({"local", "parallel", "slurm"}));
  o.run->add_option("-j,--jobs", o.engine.jobs, "Concurrent runs (default: the number of cores; slurm: %MAX, 100)")
      ->check(CLI::Validator(CheckJobs, "INT in [1, 10000]"));
  o.run->add_flag("--dry-run", o.engine.dry_run, "Write the configs (and the slurm script) but run nothing");
  o.run->add_option("--sshloginfile", o.engine.sshloginfile, "parallel: hosts sharing DIR and the build");
  o.run->add_option("--partition", o.engine.partition, "slurm: partition");
  o.run->add_option("--time-limit", o.engine.time_limit_min,
                    "Per-run wall limit, min (slurm --time; `slung run --max-wall-s` where available)")
      ->check(CLI::Validator(CheckTimeLimit, "MINUTES > 0"));
  o.run->add_flag("--process-per-run", o.engine.process_per_run,
                 "local: one `slung run` process per run (default: each of the -j workers runs a queue of runs)");
  o.run->add_flag("--force", o.force, "Discard a different campaign in DIR");
  o.run->add_flag("--retry-failed", o.retry_failed, "Run failed runs again (they are kept by default)");
  o.status = o.campaign->add_subcommand("status", "Count ok / failed / invalid / missing runs of DIR");
  o.status->add_option("dir", o.dir, "Campaign directory")->required();
  o.summarize = o.campaign->add_subcommand("summarize", "(Re)write DIR/summary.csv and DIR/summary.h5");
  o.summarize->add_option("dir", o.dir, "Campaign directory")->required();
  // The local engine's worker (not for users): runs the run indices it reads on stdin.
  o.worker = o.campaign->add_subcommand("worker", "")->group("");
  o.worker->add_option("dir", o.dir, "Campaign directory")->required();
  o.worker->add_option("--experiment", o.engine.experiment, "Experiment")->required();
  o.worker->add_option("--report-fd", o.report_fd, "File descriptor for the reports")->required();
  o.worker->add_option("--time-limit", o.engine.time_limit_min, "Per-run wall limit, min");
}

CampaignCommand::~CampaignCommand() = default;

bool CampaignCommand::selected() const { return options_->campaign->parsed(); }

int CampaignCommand::Run() const {
  try {
    return RunUnguarded();
  } catch (const CampaignIoError& e) {
    std::cerr << "slung campaign: " << e.what() << "; free space (or fix the permissions), then run the same "
              << "command again: finished runs are kept\n";
    return exit_code::kIoError;
  }
}

int CampaignCommand::RunUnguarded() const {
  const Options& o = *options_;
  std::string text;
  CampaignSpec spec;
  if (o.worker->parsed()) {
    EngineOptions engine = o.engine;
    engine.slung = Absolute(std::filesystem::read_symlink("/proc/self/exe").string());
    return RunWorker(Layout{Absolute(o.dir)}, engine, o.report_fd,
                     [](int argc, char** argv) { return SlungMain(argc, argv); });
  }
  if (!o.run->parsed()) {
    Layout layout{Absolute(o.dir)};
    if (int code = LoadSpec(layout.Spec(), &text, &spec); code != exit_code::kOk) return code;
    if (o.status->parsed()) {
      PrintCounts(CountStatuses(layout, spec.total_runs()), spec.total_runs());
      return exit_code::kOk;
    }
    PrintCounts(WriteCampaignSummary(spec, layout), spec.total_runs());
    std::cerr << "slung campaign: wrote " << layout.dir << "/summary.csv and summary.h5\n";
    return exit_code::kOk;
  }
  if (int code = LoadSpec(o.spec_path, &text, &spec); code != exit_code::kOk) return code;
  const Layout layout{Absolute(o.out)};
  DirectoryLock lock;
  if (int code = PrepareDirectory(text, o.force, layout, &lock); code != exit_code::kOk) return code;
  EngineOptions engine = o.engine;
  engine.experiment = spec.experiment;
  engine.slung = Absolute(std::filesystem::read_symlink("/proc/self/exe").string());
  engine.stop_signal = &g_campaign_signal;
  g_campaign_signal.store(0);
  int code = exit_code::kOk;
  {
    CampaignSignalScope signals;
    const std::vector<std::int64_t> pending = PlanRuns(spec, layout, o.retry_failed, !engine.dry_run);
    const std::int64_t done = spec.total_runs() - static_cast<std::int64_t>(pending.size());
    std::cerr << "slung campaign: " << spec.total_runs() << " runs, " << done << " done, " << pending.size()
              << " to run (engine " << engine.engine << ")\n";
    if (engine.engine == "slurm") {
      code = RunSlurm(layout, pending, engine);
      if (engine.dry_run) return code;
    } else if (engine.dry_run) {
      for (std::int64_t run : pending) {
        for (const auto& a : RunCommand(layout, engine, run)) std::cout << a << " ";
        std::cout << "\n";
      }
      return exit_code::kOk;
    } else if (engine.engine == "parallel") {
      code = RunParallel(layout, pending, engine);
    } else if (engine.process_per_run) {
      code = RunLocal(layout, pending, engine, done);
    } else {
      code = RunLocalWorkers(layout, pending, engine, done);
    }
  }
  const StatusCounts counts = WriteCampaignSummary(spec, layout);
  PrintCounts(counts, spec.total_runs());
  std::cerr << "slung campaign: wrote " << layout.dir << "/summary.csv and summary.h5"
            << (code >= 128 ? "; interrupted: run the same command again to resume" : "") << "\n";
  if (code == exit_code::kOk && counts.missing > 0) {
    // An engine or a worker failed: the campaign is not done, whatever the engine said.
    std::cerr << "slung campaign: incomplete: " << counts.missing << " of " << spec.total_runs()
              << " runs have no result (see the messages above and " << layout.Runs()
              << "/*.log); run the same command again to resume\n";
    return exit_code::kIncomplete;
  }
  return code;
}

}  // namespace slung::experiments::campaign
