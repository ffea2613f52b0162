#include "run_context.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "exit_codes.h"
#include "hdf5_error.h"
#include "text_format.h"

namespace slung::experiments {

RunContext::RunContext(std::shared_ptr<RecordSink> file, Options options)
    : file_(std::move(file)),
      hdf5_(dynamic_cast<Hdf5File*>(file_.get())),
      options_(options),
      start_(std::chrono::steady_clock::now()) {}

double RunContext::ElapsedWallTime() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RunContext::ReportProgress(double time_s, double t_final_s) {
  if (options_.progress == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  if (wall_s < 2.0) return;
  if (reported_ && std::chrono::duration<double>(now - last_report_).count() < 1.0) return;
  reported_ = true;
  last_report_ = now;
  char line[160];
  // %g beyond 1e9 s: a fixed-point t_final_s = 1e308 would print 309 digits.
  const char* format = t_final_s < 1e9 ? "[slung] t = %.3f / %.3f s (%5.1f %%), wall %.1f s\n"
                                       : "[slung] t = %.6g / %.6g s (%5.1f %%), wall %.1f s\n";
  std::snprintf(line, sizeof(line), format, time_s, t_final_s,
                t_final_s > 0 ? 100.0 * time_s / t_final_s : 100.0, wall_s);
  *options_.progress << line << std::flush;
}

int RunContext::RunGuarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const std::bad_alloc&) {
    status_ = "failed: OUT_OF_MEMORY";
    return exit_code::kOutOfMemory;
  } catch (const Hdf5Error& e) {
    const bool write = file_ && !file_->write_error().empty();
    status_ = "failed: I/O error: " + (write ? file_->write_error() : std::string(e.what()));
    return exit_code::kIoError;
  } catch (const std::invalid_argument& e) {
    status_ = std::string("failed: ") + e.what();
    return exit_code::kDataError;
  } catch (const std::exception& e) {
    status_ = std::string("failed: internal error: ") + e.what();
    return exit_code::kSoftware;
  }
}

int RunContext::Simulate(Simulator* simulator, double t_final_s) {
  if (stop_requested()) {
    status_ = "interrupted";
    const int signal = options_.stop_signal != nullptr ? options_.stop_signal->load() : 0;
    return signal > 0 ? 128 + signal : exit_code::kSigInt;
  }
  if (file_) file_->Flush();  // the skeleton: a readable file before the first step
  ApplyFlushIntervalFromEnvironment();
  hold_ = TestHold::FromEnvironment();
  pending_status_.clear();
  simulator->set_stop_flag(options_.stop_flag);
  InstallMonitor(simulator, t_final_s);
  const SimulatorStatus result = simulator->AdvanceTo(t_final_s);
  simulator->set_monitor(nullptr);
  const int code = SetStatusFrom(result);
  if (options_.timing && options_.report != nullptr) WriteTiming(*simulator, result);
  return code;
}

void RunContext::ApplyFlushIntervalFromEnvironment() {
  const char* env = std::getenv("SLUNG_FLUSH_INTERVAL_S");
  if (env == nullptr || hdf5_ == nullptr) return;
  // For instruction counts (scripts/bench --callgrind): a wall-clock flush
  // under a 50x slower profiler would make the count depend on the machine.
  char* end = nullptr;
  const double seconds = std::strtod(env, &end);
  if (end == env || *end != '\0' || !(seconds > 0.0)) {
    throw std::invalid_argument(std::string("SLUNG_FLUSH_INTERVAL_S = '") + env +
                                "' is not a positive number of seconds; unset it (default 1 s) "
                                "or give e.g. 1e9 to flush only at the end");
  }
  hdf5_->set_flush_interval_s(seconds);
}

void RunContext::InstallMonitor(Simulator* simulator, double t_final_s) {
  simulator->set_monitor([this, t_final_s](const Context& context, std::string* reason) {
    ReportProgress(context.get_time(), t_final_s);
    try {
      if (file_) file_->MaybeFlush();
      hold_.MaybeHold(context.get_time(), hdf5_ ? hdf5_->path() : std::string(), options_.stop_flag,
                      options_.progress, [this] {
                        if (file_) file_->Flush();
                      });
    } catch (const Hdf5Error& e) {
      pending_status_ = std::string("failed: I/O error: ") + e.what();
      pending_code_ = exit_code::kIoError;
      *reason = e.what();
      return false;
    }
    if (options_.max_wall_s > 0.0 && ElapsedWallTime() > options_.max_wall_s) {
      pending_status_ = "failed: WALL_LIMIT";
      pending_code_ = exit_code::kNumericalFailure;
      *reason = "the wall-time limit --max-wall-s " + FormatNumber(options_.max_wall_s) +
                " s was reached at t = " + FormatNumber(context.get_time()) + " s";
      return false;
    }
    for (auto& monitor : monitors_) {
      if (!monitor(context, reason)) return false;
    }
    return true;
  });
}

std::string RunStatusOf(const SimulatorStatus& result) {
  if (result.outcome == SimulatorStatus::Outcome::kFailed && result.flag_name == "MONITOR" &&
      result.message.rfind("DIVERGED: ", 0) == 0) {
    return "failed: " + result.message;
  }
  return result.ToString();
}

int RunContext::SetStatusFrom(const SimulatorStatus& result) {
  switch (result.outcome) {
    case SimulatorStatus::Outcome::kReachedBoundaryTime:
      status_ = "ok";
      return exit_code::kOk;
    case SimulatorStatus::Outcome::kStopRequested: {
      status_ = "interrupted";
      const int signal = options_.stop_signal != nullptr ? options_.stop_signal->load() : 0;
      return signal > 0 ? 128 + signal : exit_code::kSigInt;
    }
    case SimulatorStatus::Outcome::kFailed:
      break;
  }
  status_ = RunStatusOf(result);
  int code = exit_code::kNumericalFailure;
  if (!pending_status_.empty()) {
    status_ = pending_status_;
    code = pending_code_;
    if (options_.progress != nullptr) *options_.progress << "slung: " << result.message << "\n";
  } else if (file_ && !file_->write_error().empty()) {
    status_ = "failed: I/O error: " + file_->write_error();
    code = exit_code::kIoError;
  } else if (const std::string reason = options_.failure_reason ? options_.failure_reason() : ""; !reason.empty()) {
    status_ = "failed: " + reason;
  }
  return code;
}

void RunContext::WriteTiming(const Simulator& simulator, const SimulatorStatus& result) const {
  const SimulatorStatistics& s = simulator.statistics();
  std::ostream& out = *options_.report;
  out << "sim_time_s: " << result.time_s << "\n"
      << "steps: " << s.steps << "\n"
      << "rhs_evaluations: " << s.rhs_evaluations << "\n"
      << "jacobian_evaluations: " << s.jacobian_evaluations << "\n"
      << "error_test_failures: " << s.error_test_failures << "\n"
      << "discrete_updates: " << s.discrete_updates << "\n"
      << "publishes: " << s.publishes << "\n"
      << "witness_triggers: " << s.witness_triggers << "\n"
      << "projections: " << s.projections << "\n"
      << "integrator_restarts: " << s.integrator_restarts << "\n"
      << "wall_time_s: " << s.wall_time_s << "\n"
      << "realtime_factor: " << (s.wall_time_s > 0 ? result.time_s / s.wall_time_s : 0.0) << "\n"
      << std::flush;
}

}  // namespace slung::experiments
