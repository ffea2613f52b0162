#include "campaign_engines.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "campaign_progress.h"
#include "exit_codes.h"
#include "text_format.h"

namespace slung::experiments::campaign {

namespace {

int StopSignal(const EngineOptions& options) {
  return options.stop_signal != nullptr ? options.stop_signal->load() : 0;
}

// Forks and execs argv with stdout+stderr to `log` ("" = inherited). The
// child leads its own process group (a terminal's Ctrl-C reaches only the
// driver, which forwards it once) and gets SIGTERM when the driver dies.
pid_t Spawn(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(143);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  if (!log.empty()) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
  }
  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execvp(args[0], args.data());
  std::fprintf(stderr, "slung campaign: cannot run '%s': %s\n", args[0], std::strerror(errno));
  _exit(127);
}

// Runs one child to its end, forwarding the stop signal; returns its exit
// code, 128 + signal when it was signalled, or -1 when it could not start.
int RunChild(const std::vector<std::string>& argv, const EngineOptions& options) {
  const pid_t pid = Spawn(argv, "");
  if (pid < 0) return -1;
  bool forwarded = false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
    if (!forwarded && StopSignal(options) != 0) {
      kill(pid, SIGTERM);
      forwarded = true;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

void WritePending(const std::string& path, const std::vector<std::int64_t>& pending) {
  std::ostringstream text;
  for (std::int64_t run : pending) text << RunName(run) << "\n";
  WriteFileAtomically(path, text.str());
}

}  // namespace

bool RunSupportsMaxWall(const std::string& slung) {
  static int cached = -1;
  if (cached >= 0) return cached == 1;
  const std::string command = ShellQuote(slung) + " run --help 2>&1";
  std::string help;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) help.append(buffer, n);
    pclose(pipe);
  }
  cached = help.find("--max-wall-s") != std::string::npos ? 1 : 0;
  return cached == 1;
}

std::vector<std::string> RunCommand(const Layout& layout, const EngineOptions& options, std::int64_t run) {
  std::vector<std::string> argv = {options.slung, "run", options.experiment, "--config", layout.Toml(run),
                                   "--out", layout.H5(run)};
  if (options.time_limit_min > 0.0 && RunSupportsMaxWall(options.slung)) {
    argv.push_back("--max-wall-s");
    argv.push_back(std::to_string(options.time_limit_min * 60.0));
  }
  return argv;
}

int RunLocal(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options,
             std::int64_t already_done) {
  const std::size_t jobs = static_cast<std::size_t>(
      options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency()));
  Progress progress(already_done, pending.size());
  std::map<pid_t, std::int64_t> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (true) {
    const int stop = StopSignal(options);
    if (stop != 0 && !forwarded) {
      for (const auto& [pid, run] : running) kill(pid, SIGINT);
      forwarded = true;
    }
    while (stop == 0 && running.size() < jobs && next < pending.size()) {
      const std::int64_t run = pending[next++];
      const pid_t pid = Spawn(RunCommand(layout, options, run), layout.Log(run));
      if (pid < 0) {
        std::cerr << "slung campaign: cannot fork: " << std::strerror(errno) << "\n";
        ++progress.failed;
        continue;
      }
      running[pid] = run;
    }
    progress.Report(running.size(), false);
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (running.erase(pid) == 0) continue;
    progress.Count(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  }
  progress.Report(0, true);
  const int stop = StopSignal(options);
  return stop != 0 ? 128 + stop : 0;
}

int RunParallel(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options) {
  if (pending.empty()) return 0;
  WritePending(layout.Pending(), pending);
  std::string command = ShellQuote(options.slung) + " run " + ShellQuote(options.experiment) + " --config " +
                        ShellQuote(layout.Runs()) + "/{}.toml --out " + ShellQuote(layout.Runs()) + "/{}.h5";
  if (options.time_limit_min > 0.0 && RunSupportsMaxWall(options.slung)) {
    command += " --max-wall-s " + std::to_string(options.time_limit_min * 60.0);
  }
  command += " > " + ShellQuote(layout.Runs()) + "/{}.log 2>&1";
  std::vector<std::string> argv = {"parallel", "--will-cite", "--halt", "never", "--joblog",
                                   layout.dir + "/joblog"};
  if (options.jobs > 0) {
    argv.push_back("-j");
    argv.push_back(std::to_string(options.jobs));
  }
  if (!options.sshloginfile.empty()) {
    argv.push_back("--sshloginfile");
    argv.push_back(options.sshloginfile);
  }
  argv.push_back(command);
  argv.push_back("::::");
  argv.push_back(layout.Pending());
  const int code = RunChild(argv, options);
  if (code < 0 || code == 127) {
    std::cerr << "slung campaign: GNU parallel did not run (exit " << code
              << "); install the Debian package 'parallel'\n";
    return exit_code::kUnavailable;
  }
  const int stop = StopSignal(options);
  if (stop != 0) return 128 + stop;
  if (code == 255) {
    std::cerr << "slung campaign: GNU parallel failed (exit 255; see its message above)\n";
  } else if (code != 0) {
    std::cerr << "slung campaign: GNU parallel counts " << code << " job(s) that ended non-zero (failed runs, "
              << "or exit 255 in " << layout.dir << "/joblog: a host it could not reach)\n";
  }
  return 0;  // the runs' files, not parallel's code, tell whether the campaign is complete
}

std::string SlurmScript(const Layout& layout, std::size_t tasks, const EngineOptions& options) {
  const int max = options.jobs > 0 ? options.jobs : 100;
  const std::string slurm = layout.dir + "/slurm";
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# One `slung run` per array task; task i runs line i + 1 of pending.txt.\n"
    << "#SBATCH --job-name=slung-campaign\n"
    << "#SBATCH --array=0-" << (tasks == 0 ? 0 : tasks - 1) << "%" << max << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << slurm << "/task-%a.log\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (options.time_limit_min > 0.0) {
    const long seconds = std::lround(std::ceil(options.time_limit_min * 60.0));
    s << "#SBATCH --time=" << seconds / 60 << ":" << (seconds % 60 < 10 ? "0" : "") << seconds % 60 << "\n";
  }
  std::string max_wall;
  if (options.time_limit_min > 0.0 && RunSupportsMaxWall(options.slung)) {
    max_wall = " --max-wall-s " + std::to_string(options.time_limit_min * 60.0);
  }
  s << "run=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << ShellQuote(slurm + "/pending.txt") << ")\n"
    << "exec " << ShellQuote(options.slung) << " run " << ShellQuote(options.experiment) << " --config "
    << ShellQuote(layout.Runs()) << "/\"$run\".toml --out " << ShellQuote(layout.Runs()) << "/\"$run\".h5" << max_wall
    << "\n";
  return s.str();
}

int RunSlurm(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options) {
  const std::string slurm = layout.dir + "/slurm";
  std::filesystem::create_directories(slurm);
  WritePending(slurm + "/pending.txt", pending);
  const std::string script = slurm + "/array.sbatch";
  WriteFileAtomically(script, SlurmScript(layout, pending.size(), options));
  std::cerr << "slung campaign: wrote " << script << " (" << pending.size() << " tasks)\n";
  if (options.dry_run || pending.empty()) return 0;
  const int code = RunChild({"sbatch", "--wait", script}, options);
  if (code < 0 || code == 127) {
    std::cerr << "slung campaign: sbatch did not run; install slurm-client or submit " << script << " by hand\n";
    return exit_code::kUnavailable;
  }
  const int stop = StopSignal(options);
  if (stop != 0) return 128 + stop;
  if (code != 0) {
    std::cerr << "slung campaign: sbatch exited " << code << " (the submission failed, or a task did: see "
              << slurm << "/task-*.log)\n";
  }
  return 0;  // the runs' files, not sbatch's code, tell whether the campaign is complete
}

}  // namespace slung::experiments::campaign
