#include "simulator.h"

#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "simulator_impl.h"
#include "text_format.h"

namespace slung {

using simulator_internal::Slack;

std::string SimulatorStatus::ToString() const {
  switch (outcome) {
    case Outcome::kReachedBoundaryTime:
      return "ok";
    case Outcome::kStopRequested:
      return "interrupted";
    case Outcome::kFailed: {
      std::ostringstream os;
      os.precision(10);
      os << "failed: " << (flag_name.empty() ? "error" : flag_name) << " at t = " << time_s
         << " s: " << message;
      return os.str();
    }
  }
  return "unknown";
}

Simulator::Simulator(const System& system, std::unique_ptr<Context> context,
                     SimulatorConfig config)
    : system_(system), context_(std::move(context)), config_(std::move(config)),
      impl_(std::make_unique<Impl>()) {
  if (!context_) throw std::invalid_argument("Simulator: null context");
  if (&context_->system() != &system_) {
    throw std::invalid_argument("Simulator: the context belongs to system '" +
                                context_->system().name() + "', not '" + system_.name() + "'");
  }
  for (const std::string& p : schema::CheckFields(config_, "simulator.")) throw std::invalid_argument(p);
  if (!config_.use_error_control && !std::isfinite(config_.max_step_size)) {
    throw std::invalid_argument("simulator.use_error_control = false needs a finite simulator.max_step_size "
                                "(the fixed step), not inf; give the step, e.g. 0.002");
  }
  impl_->method = sundials::ParseMethod(config_.integration_scheme);
}

Simulator::Simulator(const System& system, SimulatorConfig config)
    : Simulator(system, system.CreateDefaultContext(), std::move(config)) {}

Simulator::~Simulator() = default;

Context& Simulator::get_mutable_context() {
  impl_->needs_reset = true;
  impl_->leaves.clear();  // re-collect (and re-schedule events) on the next AdvanceTo
  return *context_;
}

SimulatorStatus Simulator::AdvanceTo(double boundary_time_s) { return Advance(boundary_time_s, true); }

SimulatorStatus Simulator::AdvanceToBeforeEvents(double boundary_time_s) {
  return Advance(boundary_time_s, false);
}

SimulatorStatus Simulator::Advance(double boundary_time_s, bool boundary_events) {
  Impl& m = *impl_;
  m.wall_start = std::chrono::steady_clock::now();
  m.wall_before = stats_.wall_time_s;
  if (!std::isfinite(boundary_time_s) || boundary_time_s < context_->get_time()) {
    throw std::invalid_argument("Simulator::AdvanceTo(" + FormatNumber(boundary_time_s) +
                                "): the time must be finite and >= the current time " +
                                FormatNumber(context_->get_time()) + " s");
  }
  if (m.leaves.empty()) CollectLeaves();
  m.boundary_time_s = boundary_time_s;
  BuildProblem();

  SimulatorStatus status;
  try {
    while (true) {
      const double t = context_->get_time();
      const double t_event = NextEventTime();
      if (t_event <= t + Slack(t)) {
        if (!boundary_events && t + Slack(t) >= boundary_time_s) break;
        HandleEventsAt(t);
        if (!CheckAfterStep(&status)) return Finish(status);
        continue;
      }
      if (t >= boundary_time_s) break;
      const double t_stop = std::min(boundary_time_s, t_event);
      if (m.num_states == 0) {
        context_->SetTime(t_stop);
        continue;
      }
      if (!IntegrateToNextStop(t_stop, &status)) return Finish(status);
      if (!CheckAfterStep(&status)) return Finish(status);
    }
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is not a numerical failure: the caller reports it
  } catch (const std::exception& e) {
    status.outcome = SimulatorStatus::Outcome::kFailed;
    status.flag_name = "EXCEPTION";
    status.message = e.what();
    return Finish(status);
  }
  status.outcome = SimulatorStatus::Outcome::kReachedBoundaryTime;
  return Finish(status);
}

void Simulator::CollectLeaves() {
  Impl& m = *impl_;
  std::vector<std::pair<const LeafSystem*, Context*>> leaves;
  system_.GetLeaves(context_.get(), &leaves);
  m.num_states = 0;
  m.events.clear();
  m.witnesses.clear();
  m.has_projection = false;
  const double t0 = context_->get_time();
  for (int i = 0; i < static_cast<int>(leaves.size()); ++i) {
    const auto [sys, ctx] = leaves[i];
    const int n = sys->num_continuous_states();
    m.leaves.push_back({sys, ctx, m.num_states, n, Eigen::VectorXd(n)});
    m.num_states += n;
    if (n > 0 && sys->has_state_projection()) m.has_projection = true;
    for (const auto& e : sys->periodic_events()) {
      long k = static_cast<long>(std::ceil((t0 - e.offset_s) / e.period_s - 1e-9));
      if (k < 0) k = 0;
      m.events.push_back({i, &e, k});
    }
    for (const auto& w : sys->witness_functions()) m.witnesses.push_back({i, &w});
  }
  m.x.resize(m.num_states);
  m.needs_reset = true;
}

double Simulator::NextEventTime() const {
  double t_event = std::numeric_limits<double>::infinity();
  for (const auto& e : impl_->events) t_event = std::min(t_event, e.next_time());
  return t_event;
}

bool Simulator::CheckAfterStep(SimulatorStatus* status) {
  if (stop_flag_ && stop_flag_->load()) {
    status->outcome = SimulatorStatus::Outcome::kStopRequested;
    status->message = "stop requested";
    return false;
  }
  for (const auto& leaf : impl_->leaves) {
    if (leaf.size > 0 && !leaf.context->get_continuous_state().allFinite()) {
      status->outcome = SimulatorStatus::Outcome::kFailed;
      status->flag_name = "NON_FINITE_STATE";
      status->message = "the continuous state of system '" + leaf.system->name() +
                        "' is not finite";
      return false;
    }
  }
  if (monitor_) {
    std::string reason;
    if (!monitor_(*context_, &reason)) {
      status->outcome = SimulatorStatus::Outcome::kFailed;
      status->flag_name = "MONITOR";
      status->message = reason;
      return false;
    }
  }
  if (config_.target_realtime_rate > 0.0) {
    const double wall =
        impl_->wall_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->wall_start).count();
    const double ahead = context_->get_time() / config_.target_realtime_rate - wall;
    if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
  }
  return true;
}

SimulatorStatus Simulator::Finish(SimulatorStatus status) {
  const Impl& m = *impl_;
  status.time_s = context_->get_time();
  if (m.integrator) {
    // The wrapper's counters are cumulative over restarts.
    const sundials::Statistics s = m.integrator->statistics();
    stats_.steps = s.steps;
    stats_.rhs_evaluations = s.rhs_evaluations;
    stats_.rhs_evaluations_skipped = s.rhs_evaluations_skipped;
    stats_.jacobian_evaluations = s.jacobian_evaluations;
    stats_.error_test_failures = s.error_test_failures;
    stats_.root_evaluations = s.root_evaluations;
    stats_.projections = s.projections +
                         // CVODE BDF counts its own calls of the projection callback.
                         (m.has_projection && m.method == sundials::Method::kCvodeBdf
                              ? 0
                              : m.own_projections);
  }
  stats_.wall_time_s =
      m.wall_before +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - m.wall_start).count();
  return status;
}

}  // namespace slung
