#include "campaign_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "campaign_engines.h"
#include "campaign_layout.h"
#include "campaign_plan.h"
#include "campaign_sampler.h"
#include "campaign_spec.h"
#include "campaign_summary.h"
#include "campaign_worker.h"
#include "config_builder.h"
#include "exit_codes.h"
#include "message_text.h"
#include "toml_bounds.h"

namespace slung::experiments::campaign {

namespace {

constexpr long long kMaxJobs = 10000;

std::atomic<int> g_campaign_signal{0};
extern "C" void HandleCampaignSignal(int signal) { g_campaign_signal.store(signal); }

// SIGINT/SIGTERM/SIGHUP set the stop signal and interrupt waitpid (no SA_RESTART).
class CampaignSignalScope {
 public:
  CampaignSignalScope() {
    struct sigaction action {};
    action.sa_handler = HandleCampaignSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    sigaction(SIGHUP, &action, &old_hup_);
  }
  ~CampaignSignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGHUP, &old_hup_, nullptr);
  }
  CampaignSignalScope(const CampaignSignalScope&) = delete;
  CampaignSignalScope& operator=(const CampaignSignalScope&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_hup_ {};
};

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// Reads and validates a spec (`allow_fifo`: the spec given to `run` may be a
// FIFO such as <(…); DIR/spec.toml may not); prints the problems.
int LoadSpec(const std::string& path, std::string* text, CampaignSpec* spec, bool allow_fifo = false) {
  if (!ReadFile(path, text, allow_fifo, kMaxConfigBytes + 1)) {
    std::cerr << "slung campaign: spec '" << path << "' does not exist, cannot be read, or is not a regular file"
              << (allow_fifo ? " or a FIFO" : "") << "\n";
    return exit_code::kNoInput;
  }
  std::vector<std::string> problems;
  *spec = ParseCampaignSpec(*text, path, &problems);
  if (problems.empty()) return exit_code::kOk;
  for (const auto& p : problems) std::cerr << "slung campaign: spec error: " << EscapeControlBytes(p) << "\n";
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

std::string CheckMaxRuns(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() && *end == '\0' && errno == 0 && n >= 1 && n <= kMaxMaxRuns) return "";
  return "--max-runs " + text.substr(0, 40) + ": give the largest number of runs to plan, a whole number from 1 to " +
         std::to_string(kMaxMaxRuns) + " (default: " + std::to_string(kDefaultMaxRuns) + ")";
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

// Whether DIR holds anything but a lock file and a spec.toml.tmp (what a
// driver killed before it wrote spec.toml leaves).
bool HoldsOtherFiles(const Layout& layout) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::directory_iterator it(layout.dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name != "lock" && name != "spec.toml.tmp") return true;
  }
  return false;
}

// Prepares DIR for `spec`: refuses another campaign's DIR (unless force) and
// a DIR another driver holds (*lock), and writes spec.toml.
// With `check_only` (--dry-run) it only refuses, and creates nothing.
int PrepareDirectory(const std::string& text, bool force, bool check_only, const Layout& layout,
                     DirectoryLock* lock) {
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
  if (check_only) return exit_code::kOk;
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
  // spec.toml first: a driver killed before it leaves only what HoldsOtherFiles ignores.
  if (old != text) WriteFileAtomically(layout.Spec(), text);
  fs::create_directories(layout.Runs(), ec);
  if (ec) {
    std::cerr << "slung campaign: cannot create '" << layout.Runs() << "': " << ec.message() << "\n";
    return exit_code::kIoError;
  }
  return exit_code::kOk;
}

// Refuses (exit 74) a plan the file system of DIR has no room for.
int CheckSpace(const CampaignSpec& spec, const Layout& layout, bool skip) {
  if (skip) return exit_code::kOk;
  std::vector<std::string> problems;
  const std::string config = RunConfigText(spec, spec.BaseConfig(), 0, &problems);
  const std::string problem = CheckFreeSpace(layout, EstimatePlan(spec, layout, config.size()), spec.total_runs());
  if (problem.empty()) return exit_code::kOk;
  std::cerr << "slung campaign: " << problem << "\n";
  return exit_code::kIoError;
}

// --dry-run prints the commands (slurm: the script); --plan-only has written
// the configs and writes the slurm script.
int Preview(const Layout& layout, const Plan& plan, const EngineOptions& engine, bool plan_only) {
  if (engine.engine == "slurm") {
    if (!plan_only) {
      std::cout << SlurmScript(layout, plan.pending.size(), engine);
      return exit_code::kOk;
    }
    EngineOptions no_submit = engine;
    no_submit.dry_run = true;
    return RunSlurm(layout, plan.pending, no_submit);
  }
  if (plan_only) {
    std::cerr << "slung campaign: wrote the configs of " << layout.Runs() << "; nothing run (--plan-only)\n";
    return exit_code::kOk;
  }
  for (std::int64_t run : plan.pending) {
    for (const auto& a : RunCommand(layout, engine, run)) std::cout << a << " ";
    std::cout << "\n";
  }
  std::cerr << "slung campaign: dry run: nothing written (" << plan.invalid << " invalid)\n";
  return exit_code::kOk;
}

int Execute(const Layout& layout, const Plan& plan, const EngineOptions& engine, std::int64_t done) {
  if (engine.engine == "slurm") return RunSlurm(layout, plan.pending, engine);
  if (engine.engine == "parallel") return RunParallel(layout, plan.pending, engine);
  if (engine.process_per_run) return RunLocal(layout, plan.pending, engine, done);
  return RunLocalWorkers(layout, plan.pending, engine, done);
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
  bool force = false, retry_failed = false, plan_only = false, no_space_check = false;
  std::int64_t max_runs = kDefaultMaxRuns;
  EngineOptions engine;
};

CampaignCommand::CampaignCommand(RunMain run_main)
    : options_(std::make_unique<Options>()), run_main_(std::move(run_main)) {}

CampaignCommand::~CampaignCommand() = default;

void CampaignCommand::Add(CLI::App* app) {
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
  CLI::Option* dry = o.run->add_flag("--dry-run", o.engine.dry_run,
                                     "Plan and print what would run (the slurm script on stdout); write nothing");
  o.run->add_flag("--plan-only", o.plan_only, "Write the run configs (and the slurm script) but run nothing")
      ->excludes(dry);
  o.run->add_option("--max-runs", o.max_runs, "Refuse a plan of more runs (runs x grid points; default 1000000)")
      ->check(CLI::Validator(CheckMaxRuns, "INT in [1, 1e12]"));
  o.run->add_flag("--no-space-check", o.no_space_check,
                  "Skip the check that DIR's file system has room for the plan (statvfs)");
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

int CampaignCommand::Run() {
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
    return RunWorker(Layout{Absolute(o.dir)}, engine, o.report_fd, run_main_);
  }
  if (!o.run->parsed()) {
    Layout layout{Absolute(o.dir)};
    if (int code = LoadSpec(layout.Spec(), &text, &spec); code != exit_code::kOk) return code;
    if (const std::string problem = CheckRunCount(spec, kMaxMaxRuns); !problem.empty()) {
      std::cerr << "slung campaign: " << layout.Spec() << ": " << problem << "\n";  // a spec edited by hand
      return exit_code::kDataError;
    }
    if (o.status->parsed()) {
      PrintCounts(CountStatuses(layout, spec.total_runs()), spec.total_runs());
      return exit_code::kOk;
    }
    PrintCounts(WriteCampaignSummary(spec, layout), spec.total_runs());
    std::cerr << "slung campaign: wrote " << layout.dir << "/summary.csv and summary.h5\n";
    return exit_code::kOk;
  }
  if (int code = LoadSpec(o.spec_path, &text, &spec, true); code != exit_code::kOk) return code;
  if (const std::string problem = CheckRunCount(spec, o.max_runs); !problem.empty()) {
    std::cerr << "slung campaign: " << problem << "\n";
    return exit_code::kDataError;
  }
  const Layout layout{Absolute(o.out)};
  g_campaign_signal.store(0);
  const CampaignSignalScope signals;  // planning too hears the stop signals
  DirectoryLock lock;
  const bool dry_run = o.engine.dry_run;
  if (int code = CheckSpace(spec, layout, o.no_space_check); code != exit_code::kOk) return code;
  if (int code = PrepareDirectory(text, o.force, dry_run, layout, &lock); code != exit_code::kOk) return code;
  EngineOptions engine = o.engine;
  engine.experiment = spec.experiment;
  engine.slung = Absolute(std::filesystem::read_symlink("/proc/self/exe").string());
  engine.stop_signal = &g_campaign_signal;
  const Plan plan = PlanRuns(spec, layout, o.retry_failed, !dry_run, !dry_run && !o.plan_only, &g_campaign_signal);
  if (plan.stop_signal != 0) {
    std::cerr << "slung campaign: interrupted while planning (signal " << plan.stop_signal
              << "); every file written is whole: run the same command again to resume\n";
    return 128 + plan.stop_signal;
  }
  const std::int64_t done = spec.total_runs() - static_cast<std::int64_t>(plan.pending.size());
  std::cerr << "slung campaign: " << spec.total_runs() << " runs, " << done << " done, " << plan.pending.size()
            << " to run (engine " << engine.engine << ")\n";
  if (dry_run || o.plan_only) return Preview(layout, plan, engine, o.plan_only);
  const int code = Execute(layout, plan, engine, done);
  const StatusCounts counts = WriteCampaignSummary(spec, layout);
  PrintCounts(counts, spec.total_runs());
  std::cerr << "slung campaign: wrote " << layout.dir << "/summary.csv and summary.h5"
            << (code >= 128 ? "; interrupted: run the same command again to resume" : "") << "\n";
  if (code == exit_code::kOk && g_campaign_signal.load() != 0) return 128 + g_campaign_signal.load();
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
