#include "campaign_worker.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>

#include "campaign_progress.h"
#include "exit_codes.h"
#include "stop_signals.h"

namespace slung::experiments::campaign {

namespace {

int StopSignal(const EngineOptions& options) {
  return options.stop_signal != nullptr ? options.stop_signal->load() : 0;
}

// One worker child as the driver sees it.
struct Worker {
  pid_t pid = -1;
  int to = -1;            // its stdin (run indices)
  int from = -1;          // its report pipe
  std::int64_t run = -1;  // the run it holds, -1 when idle
  std::string buffer;     // report bytes not yet ending in '\n'
};

void CloseFd(int* fd) {
  if (*fd >= 0) close(*fd);
  *fd = -1;
}

// Forks and execs the worker with its stdin and fd 3 on two new pipes; every
// pipe end is close-on-exec, so no worker holds another's pipes (each sees
// end of input when the driver closes its queue or dies).
bool SpawnWorker(const std::vector<std::string>& argv, Worker* w) {
  int in[2], report[2];
  if (pipe2(in, O_CLOEXEC) != 0) return false;
  if (pipe2(report, O_CLOEXEC) != 0) {
    close(in[0]);
    close(in[1]);
    return false;
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(143);
    for (int s : {SIGINT, SIGTERM, SIGPIPE}) signal(s, SIG_DFL);
    dup2(in[0], STDIN_FILENO);
    dup2(report[1], 3);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, STDOUT_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::fprintf(stderr, "slung campaign: cannot run '%s': %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  close(in[0]);
  close(report[1]);
  if (pid < 0) {
    close(in[1]);
    close(report[0]);
    return false;
  }
  *w = Worker{pid, in[1], report[0], -1, ""};
  return true;
}

// Gives `w` the next pending run, or closes its queue when none is left or
// the campaign stops. A write to a dead worker fails with EPIPE (SIGPIPE is
// ignored meanwhile); its report pipe then ends and the driver reaps it.
void Dispatch(Worker* w, const std::vector<std::int64_t>& pending, std::size_t* next, bool stopping) {
  if (w->to < 0) return;
  if (stopping || *next >= pending.size()) {
    CloseFd(&w->to);
    return;
  }
  w->run = pending[(*next)++];
  const std::string line = std::to_string(w->run) + "\n";
  if (write(w->to, line.data(), line.size()) != static_cast<ssize_t>(line.size())) CloseFd(&w->to);
}

// Reads what `w` reported; counts each finished run and dispatches the next.
// Returns false when the report pipe has ended.
bool ReadReports(Worker* w, Progress* progress, const std::vector<std::int64_t>& pending, std::size_t* next,
                 bool stopping) {
  char chunk[256];
  const ssize_t n = read(w->from, chunk, sizeof(chunk));
  if (n < 0) return errno == EINTR || errno == EAGAIN;
  if (n == 0) return false;
  w->buffer.append(chunk, static_cast<std::size_t>(n));
  for (std::size_t eol; (eol = w->buffer.find('\n')) != std::string::npos;) {
    long long run = -1;
    int code = 0;
    if (std::sscanf(w->buffer.substr(0, eol).c_str(), "%lld %d", &run, &code) == 2 && run == w->run) {
      progress->Count(code);
      w->run = -1;
      Dispatch(w, pending, next, stopping);
    }
    w->buffer.erase(0, eol + 1);
  }
  return true;
}

// Restores the previous SIGPIPE disposition on scope exit.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() { old_ = signal(SIGPIPE, SIG_IGN); }
  ~IgnoreSigpipe() { signal(SIGPIPE, old_); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  void (*old_)(int) = SIG_DFL;
};

}  // namespace

std::vector<std::string> WorkerCommand(const Layout& layout, const EngineOptions& options) {
  std::vector<std::string> argv = {options.slung, "campaign", "worker", layout.dir, "--experiment",
                                   options.experiment, "--report-fd", "3"};
  if (options.time_limit_min > 0.0) {
    argv.push_back("--time-limit");
    argv.push_back(std::to_string(options.time_limit_min));
  }
  return argv;
}

int RunLocalWorkers(const Layout& layout, const std::vector<std::int64_t>& pending, const EngineOptions& options,
                    std::int64_t already_done) {
  const std::size_t jobs = std::min(
      pending.size(),
      static_cast<std::size_t>(options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency())));
  const IgnoreSigpipe sigpipe;
  Progress progress(already_done, pending.size());
  std::vector<Worker> workers(jobs);
  std::size_t next = 0;
  bool forwarded = false;
  auto start = [&](Worker* w) {
    if (!SpawnWorker(WorkerCommand(layout, options), w)) {
      std::cerr << "slung campaign: cannot start a worker: " << std::strerror(errno) << "\n";
      return;
    }
    Dispatch(w, pending, &next, false);
  };
  for (Worker& w : workers) start(&w);
  while (true) {
    const bool stopping = StopSignal(options) != 0;
    if (stopping && !forwarded) {
      for (Worker& w : workers) {
        if (w.run >= 0) kill(w.pid, SIGINT);
        CloseFd(&w.to);
      }
      forwarded = true;
    }
    std::vector<pollfd> fds;
    std::vector<Worker*> owners;
    for (Worker& w : workers) {
      if (w.from < 0) continue;
      fds.push_back(pollfd{w.from, POLLIN, 0});
      owners.push_back(&w);
    }
    const std::size_t busy = static_cast<std::size_t>(
        std::count_if(workers.begin(), workers.end(), [](const Worker& w) { return w.run >= 0; }));
    progress.Report(busy, false);
    if (fds.empty()) break;
    if (poll(fds.data(), fds.size(), 1000) < 0) continue;  // EINTR: a signal; look at the stop flag
    for (std::size_t i = 0; i < fds.size(); ++i) {
      Worker* w = owners[i];
      if (fds[i].revents == 0 || ReadReports(w, &progress, pending, &next, stopping)) continue;
      CloseFd(&w->from);
      CloseFd(&w->to);
      int status = 0;
      while (waitpid(w->pid, &status, 0) < 0 && errno == EINTR) {
      }
      if (w->run >= 0 && !stopping) {
        std::cerr << "slung campaign: the worker of run " << RunName(w->run)
                  << " ended during the run; it stays pending (run the campaign again to resume it)\n";
      }
      w->run = -1;
      if (!stopping && next < pending.size()) start(w);
    }
  }
  progress.Report(0, true);
  const int stop = StopSignal(options);
  return stop != 0 ? 128 + stop : 0;
}

int RunWorker(const Layout& layout, const EngineOptions& options, int report_fd, const RunMain& run_main) {
  StopSignals::Install();
  const int own_out = dup(STDOUT_FILENO), own_err = dup(STDERR_FILENO);
  std::string line;
  while (!StopSignals::requested() && std::getline(std::cin, line)) {
    std::int64_t run = -1;
    try {
      run = std::stoll(line);
    } catch (const std::exception&) {
      std::cerr << "slung campaign worker: not a run index: '" << line << "'\n";
      return exit_code::kUsage;
    }
    std::vector<std::string> argv = RunCommand(layout, options, run);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    std::fflush(nullptr);
    std::cout.flush();
    const int log = open(layout.Log(run).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log >= 0) {
      dup2(log, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
      close(log);
    }
    const int code = run_main(static_cast<int>(argv.size()), args.data());
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    dup2(own_out, STDOUT_FILENO);
    dup2(own_err, STDERR_FILENO);
    const std::string report = std::to_string(run) + " " + std::to_string(code) + "\n";
    if (write(report_fd, report.data(), report.size()) != static_cast<ssize_t>(report.size())) break;
  }
  return StopSignals::ExitCode();
}

}  // namespace slung::experiments::campaign
