#include "simulator.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "leaf_system.h"
#include "ode_integrator.h"
#include "text_format.h"

namespace slung {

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

struct Simulator::Impl {
  struct Leaf {
    const LeafSystem* system;
    Context* context;
    int offset;  // into the flat continuous state
    int size;
    Eigen::VectorXd xdot;  // derivative scratch, allocated once
  };
  struct EventRef {
    int leaf;
    const PeriodicEvent* event;
    long next_k;
    double next_time() const { return event->offset_s + next_k * event->period_s; }
  };
  struct WitnessRef {
    int leaf;
    const WitnessFunction* witness;
  };

  std::vector<Leaf> leaves;
  std::vector<EventRef> events;
  std::vector<WitnessRef> witnesses;
  int num_states = 0;
  bool has_projection = false;
  sundials::Method method = sundials::Method::kCvodeBdf;
  std::unique_ptr<sundials::OdeIntegrator> integrator;
  bool needs_reset = true;
  Eigen::VectorXd x;
  long own_projections = 0;  // projections the Simulator applied itself
  std::string rhs_error;  // last recoverable RHS failure (e.g. invalid state)
};

namespace {
constexpr double kTimeEps = 1e-12;


double Slack(double t) { return kTimeEps * std::max(1.0, std::abs(t)); }

}  // namespace

Simulator::Simulator(const System& system, std::unique_ptr<Context> context,
                     SimulatorConfig config)
    : system_(system), context_(std::move(context)), config_(std::move(config)),
      impl_(std::make_unique<Impl>()) {
  if (!context_) throw std::invalid_argument("Simulator: null context");
  if (&context_->system() != &system_) {
    throw std::invalid_argument("Simulator: the context belongs to system '" +
                                context_->system().name() + "', not '" + system_.name() + "'");
  }
  if (!(config_.accuracy > 0.0) || !std::isfinite(config_.accuracy)) {
    throw std::invalid_argument("simulator.accuracy = " + FormatNumber(config_.accuracy) +
                                "; it must be finite and > 0 (e.g. 1e-8)");
  }
  if (!(config_.max_step_size >= 0.0) || !std::isfinite(config_.max_step_size)) {
    throw std::invalid_argument("simulator.max_step_size = " +
                                FormatNumber(config_.max_step_size) +
                                " s; it must be finite and >= 0 (0 = unlimited)");
  }
  if (!config_.use_error_control && !(config_.max_step_size > 0.0)) {
    throw std::invalid_argument(
        "simulator.use_error_control = false needs simulator.max_step_size > 0 (the fixed step)");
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

SimulatorStatus Simulator::AdvanceTo(double boundary_time_s) {
  Impl& m = *impl_;
  const auto wall_start = std::chrono::steady_clock::now();
  const double wall_before = stats_.wall_time_s;
  auto finish = [&](SimulatorStatus status) {
    status.time_s = context_->get_time();
    if (m.integrator) {
      // The wrapper's counters are cumulative over restarts.
      const sundials::Statistics s = m.integrator->statistics();
      stats_.steps = s.steps;
      stats_.rhs_evaluations = s.rhs_evaluations;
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
        wall_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return status;
  };
  if (!std::isfinite(boundary_time_s) || boundary_time_s < context_->get_time()) {
    throw std::invalid_argument("Simulator::AdvanceTo(" + FormatNumber(boundary_time_s) +
                                "): the time must be finite and >= the current time " +
                                FormatNumber(context_->get_time()) + " s");
  }

  if (m.leaves.empty()) {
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

  auto gather = [&]() {
    for (const auto& leaf : m.leaves) {
      if (leaf.size > 0) m.x.segment(leaf.offset, leaf.size) = leaf.context->get_continuous_state();
    }
  };
  auto scatter = [&](double t, const double* x) {
    context_->SetTime(t);
    for (const auto& leaf : m.leaves) {
      if (leaf.size > 0) {
        leaf.context->get_mutable_continuous_state() =
            Eigen::Map<const Eigen::VectorXd>(x + leaf.offset, leaf.size);
      }
    }
  };
  auto project_all = [&](Eigen::VectorXd* error) -> bool {
    bool ok = true;
    for (const auto& leaf : m.leaves) {
      if (leaf.size == 0 || !leaf.system->has_state_projection()) continue;
      Eigen::VectorXd err;
      if (error) err = error->segment(leaf.offset, leaf.size);
      ok = leaf.system->ProjectState(leaf.context, config_.projection_tolerance,
                                     error ? &err : nullptr) && ok;
      if (error) error->segment(leaf.offset, leaf.size) = err;
    }
    ++m.own_projections;
    return ok;
  };

  // Guards that jump across a discontinuity (a discrete update or a handler
  // changing an input) are invisible to the integrator's root finding, which
  // only sees sign changes inside a step. Compare the guards just before and
  // just after every discontinuity and run the handlers of those that crossed.
  auto eval_guards = [&]() {
    std::vector<double> g(m.witnesses.size());
    for (size_t i = 0; i < g.size(); ++i) {
      g[i] = m.witnesses[i].witness->guard(*m.leaves[m.witnesses[i].leaf].context);
    }
    return g;
  };
  auto crossed = [](WitnessDirection direction, double before, double after) {
    const bool down = before > 0.0 && after <= 0.0;
    const bool up = before < 0.0 && after >= 0.0;
    switch (direction) {
      case WitnessDirection::kPositiveThenNonPositive: return down;
      case WitnessDirection::kNegativeThenNonNegative: return up;
      case WitnessDirection::kCrossesZero: return down || up;
    }
    return false;
  };
  auto fire_jump_crossings = [&](const std::vector<double>& before, const std::vector<bool>& skip) {
    const std::vector<double> after = eval_guards();
    for (size_t i = 0; i < after.size(); ++i) {
      if (skip[i] || !crossed(m.witnesses[i].witness->direction, before[i], after[i])) continue;
      m.witnesses[i].witness->handler(m.leaves[m.witnesses[i].leaf].context);
      ++stats_.witness_triggers;
      m.needs_reset = true;
    }
  };

  sundials::Problem problem;
  problem.num_states = m.num_states;
  problem.rhs = [&](double t, const double* x, double* xdot) -> int {
    try {
      scatter(t, x);
      for (auto& leaf : m.leaves) {
        if (leaf.size == 0) continue;
        Eigen::VectorXd& d = leaf.xdot;
        leaf.system->CalcTimeDerivatives(*leaf.context, &d);
        if (!d.allFinite()) {
          m.rhs_error = "non-finite derivative of system '" + leaf.system->name() + "'";
          return 1;
        }
        Eigen::Map<Eigen::VectorXd>(xdot + leaf.offset, leaf.size) = d;
      }
      return 0;
    } catch (const std::domain_error& e) {
      // An invalid trial state (e.g. a cable tip beyond its length): let the
      // integrator retry with a smaller step; report it if it cannot.
      m.rhs_error = e.what();
      return 1;
    }
  };
  problem.num_roots = static_cast<int>(m.witnesses.size());
  if (problem.num_roots > 0) {
    problem.roots = [&](double t, const double* x, double* g) -> int {
      scatter(t, x);
      for (int i = 0; i < problem.num_roots; ++i) {
        const auto& w = m.witnesses[i];
        g[i] = w.witness->guard(*m.leaves[w.leaf].context);
      }
      return 0;
    };
  }
  const bool cvode_projects = m.has_projection && m.method == sundials::Method::kCvodeBdf;
  if (cvode_projects) {
    problem.projection = [&](double t, double* x, double* err) -> int {
      scatter(t, x);
      Eigen::VectorXd e;
      if (err) e = Eigen::Map<Eigen::VectorXd>(err, m.num_states);
      if (!project_all(err ? &e : nullptr)) return 1;
      gather();
      Eigen::Map<Eigen::VectorXd>(x, m.num_states) = m.x;
      if (err) Eigen::Map<Eigen::VectorXd>(err, m.num_states) = e;
      return 0;
    };
  }

  bool problem_installed = false;
  double t_good = context_->get_time();
  Eigen::VectorXd x_good;
  auto restart = [&]() {
    gather();
    if (!m.integrator) {
      sundials::Options options;
      options.method = m.method;
      options.relative_tolerance = config_.accuracy;
      options.absolute_tolerance = config_.accuracy * 1e-2;
      options.max_step_size_s = config_.max_step_size;
      options.use_error_control = config_.use_error_control;
      m.integrator = sundials::OdeIntegrator::Create(options);
    }
    // The problem's callbacks capture this call's locals: hand them over once
    // per AdvanceTo, then restart cheaply.
    if (!problem_installed) {
      m.integrator->Reset(problem, context_->get_time(), m.x.data());
      problem_installed = true;
    } else {
      m.integrator->Reinitialize(context_->get_time(), m.x.data());
    }
    ++stats_.integrator_restarts;
    m.needs_reset = false;
  };

  auto process_events = [&](double t) {
    bool any_update = false;
    std::vector<std::pair<int, DiscreteValues>> updates;
    std::vector<const Impl::EventRef*> publishes;
    for (auto& e : m.events) {
      if (e.next_time() > t + Slack(t)) continue;
      if (e.event->kind == PeriodicEvent::Kind::kDiscreteUpdate) {
        DiscreteValues next = m.leaves[e.leaf].context->get_discrete_state_groups();
        e.event->update(*m.leaves[e.leaf].context, &next);
        updates.emplace_back(e.leaf, std::move(next));
      } else {
        publishes.push_back(&e);
      }
    }
    for (auto& [leaf, values] : updates) {
      m.leaves[leaf].context->SetDiscreteStateGroups(values);
      ++stats_.discrete_updates;
      any_update = true;
    }
    for (const auto* e : publishes) {
      e->event->publish(*m.leaves[e->leaf].context);
      ++stats_.publishes;
    }
    for (auto& e : m.events) {
      // Jump straight to the first event time after t (a loop would spin for
      // absurdly short periods), then correct for rounding.
      if (e.next_time() <= t + Slack(t)) {
        e.next_k = std::max(e.next_k + 1,
                            static_cast<long>(std::floor((t + Slack(t) - e.event->offset_s) /
                                                         e.event->period_s)));
        while (e.next_time() <= t + Slack(t)) ++e.next_k;
      }
    }
    if (any_update) m.needs_reset = true;
  };

  auto check_after_step = [&](SimulatorStatus* status) -> bool {
    if (stop_flag_ && stop_flag_->load()) {
      status->outcome = SimulatorStatus::Outcome::kStopRequested;
      status->message = "stop requested";
      return false;
    }
    for (const auto& leaf : m.leaves) {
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
          wall_before +
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const double ahead = context_->get_time() / config_.target_realtime_rate - wall;
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    return true;
  };

  SimulatorStatus status;
  try {
    while (true) {
      const double t = context_->get_time();
      double t_event = std::numeric_limits<double>::infinity();
      for (const auto& e : m.events) t_event = std::min(t_event, e.next_time());
      if (t_event <= t + Slack(t)) {
        if (m.has_projection && m.method == sundials::Method::kCvodeAdams) {
          project_all(nullptr);
          m.needs_reset = true;
        }
        const std::vector<double> before = eval_guards();
        process_events(t);
        if (m.needs_reset) fire_jump_crossings(before, std::vector<bool>(before.size(), false));
        if (!check_after_step(&status)) return finish(status);
        continue;
      }
      if (t >= boundary_time_s) break;
      const double t_stop = std::min(boundary_time_s, t_event);
      if (m.num_states == 0) {
        context_->SetTime(t_stop);
        continue;
      }
      if (m.needs_reset || !problem_installed) restart();
      gather();
      x_good = m.x;
      t_good = t;
      double t_reached = t;
      m.rhs_error.clear();
      const sundials::StepOutcome outcome =
          m.integrator->Advance(t_stop, /*one_step=*/true, &t_reached, m.x.data());
      if (outcome == sundials::StepOutcome::kFailure) {
        const sundials::ErrorInfo& err = m.integrator->last_error();
        status.outcome = SimulatorStatus::Outcome::kFailed;
        status.flag_name = err.flag_name;
        status.message = err.message;
        if (!m.rhs_error.empty()) status.message += " (" + m.rhs_error + ")";
        // Trial states were scattered during the failed step: restore the last good one.
        scatter(t_good, x_good.data());
        return finish(status);
      }
      if (outcome == sundials::StepOutcome::kReachedStopTime) t_reached = t_stop;
      scatter(t_reached, m.x.data());
      if (outcome == sundials::StepOutcome::kRootFound) {
        const std::vector<int> found = m.integrator->roots_found();
        const std::vector<double> before = eval_guards();
        std::vector<bool> handled(found.size(), false);
        for (size_t i = 0; i < found.size(); ++i) {
          if (found[i] == 0) continue;
          const WitnessFunction& w = *m.witnesses[i].witness;
          const bool match = w.direction == WitnessDirection::kCrossesZero ||
                             (w.direction == WitnessDirection::kPositiveThenNonPositive && found[i] < 0) ||
                             (w.direction == WitnessDirection::kNegativeThenNonNegative && found[i] > 0);
          if (!match) continue;
          w.handler(m.leaves[m.witnesses[i].leaf].context);
          ++stats_.witness_triggers;
          handled[i] = true;
        }
        fire_jump_crossings(before, handled);
        // Restart also after a crossing in the other direction: a guard left
        // at zero would otherwise make CVODE report a root "at and very near t".
        m.needs_reset = true;
      } else if (m.has_projection && m.method == sundials::Method::kArkodeErk) {
        // ERKStep has no projection hook: project after every step and restart.
        project_all(nullptr);
        gather();
        m.integrator->Reinitialize(context_->get_time(), m.x.data());
      }
      if (!check_after_step(&status)) return finish(status);
    }
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is not a numerical failure: the caller reports it
  } catch (const std::exception& e) {
    status.outcome = SimulatorStatus::Outcome::kFailed;
    status.flag_name = "EXCEPTION";
    status.message = e.what();
    return finish(status);
  }
  status.outcome = SimulatorStatus::Outcome::kReachedBoundaryTime;
  return finish(status);
}

}  // namespace slung
