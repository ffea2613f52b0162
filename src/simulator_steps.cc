// The named steps of Simulator::AdvanceTo: gather/scatter, projection, the
// integrator problem, events, witness crossings, and one integrator step.

#include <stdexcept>

#include "simulator_impl.h"

namespace slung {

using simulator_internal::Slack;

namespace {

bool Crossed(WitnessDirection direction, double before, double after) {
  const bool down = before > 0.0 && after <= 0.0;
  const bool up = before < 0.0 && after >= 0.0;
  switch (direction) {
    case WitnessDirection::kPositiveThenNonPositive: return down;
    case WitnessDirection::kNegativeThenNonNegative: return up;
    case WitnessDirection::kCrossesZero: return down || up;
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------
// Gather / scatter / project

void Simulator::GatherState() {
  Impl& m = *impl_;
  for (const auto& leaf : m.leaves) {
    if (leaf.size > 0) m.x.segment(leaf.offset, leaf.size) = leaf.context->get_continuous_state();
  }
}

void Simulator::ScatterState(double t, const double* x) {
  context_->SetTime(t);
  for (const auto& leaf : impl_->leaves) {
    if (leaf.size > 0) {
      leaf.context->get_mutable_continuous_state() =
          Eigen::Map<const Eigen::VectorXd>(x + leaf.offset, leaf.size);
    }
  }
}

bool Simulator::ProjectAll(Eigen::VectorXd* error) {
  Impl& m = *impl_;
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
}

// ---------------------------------------------------------------------------
// The integrator problem

void Simulator::BuildProblem() {
  Impl& m = *impl_;
  sundials::Problem& problem = m.problem;
  problem = sundials::Problem{};
  problem.num_states = m.num_states;
  problem.rhs = [this](double t, const double* x, double* xdot) -> int {
    Impl& im = *impl_;
    try {
      ScatterState(t, x);
      for (auto& leaf : im.leaves) {
        if (leaf.size == 0) continue;
        Eigen::VectorXd& d = leaf.xdot;
        leaf.system->CalcTimeDerivatives(*leaf.context, &d);
        if (!d.allFinite()) {
          im.rhs_error = "non-finite derivative of system '" + leaf.system->name() + "'";
          return 1;
        }
        Eigen::Map<Eigen::VectorXd>(xdot + leaf.offset, leaf.size) = d;
      }
      return 0;
    } catch (const std::domain_error& e) {
      // An invalid trial state (e.g. a cable tip beyond its length): let the
      // integrator retry with a smaller step; report it if it cannot.
      im.rhs_error = e.what();
      return 1;
    }
  };
  problem.num_roots = static_cast<int>(m.witnesses.size());
  if (problem.num_roots > 0) {
    problem.roots = [this](double t, const double* x, double* g) -> int {
      ScatterState(t, x);
      const Impl& im = *impl_;
      for (size_t i = 0; i < im.witnesses.size(); ++i) {
        const auto& w = im.witnesses[i];
        g[i] = w.witness->guard(*im.leaves[w.leaf].context);
      }
      return 0;
    };
  }
  if (m.has_projection && m.method == sundials::Method::kCvodeBdf) {
    problem.projection = [this](double t, double* x, double* err) -> int {
      const int n = impl_->num_states;
      ScatterState(t, x);
      Eigen::VectorXd e;
      if (err) e = Eigen::Map<Eigen::VectorXd>(err, n);
      if (!ProjectAll(err ? &e : nullptr)) return 1;
      GatherState();
      Eigen::Map<Eigen::VectorXd>(x, n) = impl_->x;
      if (err) Eigen::Map<Eigen::VectorXd>(err, n) = e;
      return 0;
    };
  }
  if (m.method == sundials::Method::kArkodeErk) {
    problem.restarts_after_step = [this](double t) { return RestartsAfterStepAt(t); };
  }
  // Hand the problem to the integrator once per AdvanceTo, then restart cheaply.
  m.problem_installed = false;
}

void Simulator::RestartIntegrator() {
  Impl& m = *impl_;
  GatherState();
  if (!m.integrator) {
    sundials::Options options;
    options.method = m.method;
    options.relative_tolerance = config_.accuracy;
    options.absolute_tolerance = config_.accuracy * 1e-2;
    options.max_step_size_s = config_.max_step_size;
    options.use_error_control = config_.use_error_control;
    m.integrator = sundials::OdeIntegrator::Create(options);
  }
  if (!m.problem_installed) {
    m.integrator->Reset(m.problem, context_->get_time(), m.x.data());
    m.problem_installed = true;
  } else {
    m.integrator->Reinitialize(context_->get_time(), m.x.data());
  }
  ++stats_.integrator_restarts;
  m.needs_reset = false;
}

// ---------------------------------------------------------------------------
// Events and witness crossings

void Simulator::HandleEventsAt(double t) {
  Impl& m = *impl_;
  if (m.has_projection && m.method == sundials::Method::kCvodeAdams) {
    ProjectAll(nullptr);
    m.needs_reset = true;
  }
  const std::vector<double> before = EvalGuards();
  ProcessEvents(t);
  if (m.needs_reset) FireJumpCrossings(before, std::vector<bool>(before.size(), false));
}

void Simulator::ProcessEvents(double t) {
  Impl& m = *impl_;
  bool any_update = false;
  auto& updates = m.updates;
  auto& publishes = m.publishes;
  updates.clear();
  publishes.clear();
  for (auto& e : m.events) {
    if (e.next_time() > t + Slack(t)) continue;
    if (e.event->kind == PeriodicEvent::Kind::kDiscreteUpdate) {
      DiscreteValues next = m.leaves[e.leaf].context->CopyDiscreteValues();
      e.event->update(*m.leaves[e.leaf].context, &next);
      updates.emplace_back(e.leaf, std::move(next));
    } else {
      publishes.push_back(&e);
    }
  }
  for (auto& [leaf, values] : updates) {
    m.leaves[leaf].context->SetDiscreteValues(std::move(values));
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
}

// Guards that jump across a discontinuity (a discrete update or a handler
// changing an input) are invisible to the integrator's root finding, which
// only sees sign changes inside a step. The guards are compared just before
// and just after every discontinuity, and the handlers of those that crossed
// run.
std::vector<double> Simulator::EvalGuards() const {
  const Impl& m = *impl_;
  std::vector<double> g(m.witnesses.size());
  for (size_t i = 0; i < g.size(); ++i) {
    g[i] = m.witnesses[i].witness->guard(*m.leaves[m.witnesses[i].leaf].context);
  }
  return g;
}

void Simulator::FireJumpCrossings(const std::vector<double>& before,
                                  const std::vector<bool>& skip) {
  Impl& m = *impl_;
  const std::vector<double> after = EvalGuards();
  for (size_t i = 0; i < after.size(); ++i) {
    if (skip[i] || !Crossed(m.witnesses[i].witness->direction, before[i], after[i])) continue;
    m.witnesses[i].witness->handler(m.leaves[m.witnesses[i].leaf].context);
    ++stats_.witness_triggers;
    m.needs_reset = true;
  }
}

void Simulator::HandleRootsFound() {
  Impl& m = *impl_;
  const std::vector<int> found = m.integrator->roots_found();
  const std::vector<double> before = EvalGuards();
  std::vector<bool> handled(found.size(), false);
  for (size_t i = 0; i < found.size(); ++i) {
    if (found[i] == 0) continue;
    const WitnessFunction& w = *m.witnesses[i].witness;
    const bool match =
        w.direction == WitnessDirection::kCrossesZero ||
        (w.direction == WitnessDirection::kPositiveThenNonPositive && found[i] < 0) ||
        (w.direction == WitnessDirection::kNegativeThenNonNegative && found[i] > 0);
    if (!match) continue;
    w.handler(m.leaves[m.witnesses[i].leaf].context);
    ++stats_.witness_triggers;
    handled[i] = true;
  }
  FireJumpCrossings(before, handled);
  // Restart also after a crossing in the other direction: a guard left at
  // zero would otherwise make CVODE report a root "at and very near t".
  m.needs_reset = true;
}

// ---------------------------------------------------------------------------
// One integrator step

bool Simulator::RestartsAfterStepAt(double t) const {
  const Impl& m = *impl_;
  // After an ERK step the state is projected and the integrator restarted
  // (or, at a root, restarted by HandleRootsFound).
  if (m.has_projection) return true;
  // At the boundary the call ends, and the next one installs the problem
  // afresh (BuildProblem), which restarts.
  return t == m.t_stop && m.restart_at_stop;
}

bool Simulator::IntegrateToNextStop(double t_stop, SimulatorStatus* status) {
  Impl& m = *impl_;
  const double t = context_->get_time();
  if (m.needs_reset || !m.problem_installed) {
    RestartIntegrator();
  } else if (m.needs_reinitialize) {
    GatherState();
    m.integrator->Reinitialize(t, m.x.data());
  }
  m.needs_reinitialize = false;
  GatherState();
  m.x_good = m.x;
  m.t_good = t;
  m.t_stop = t_stop;
  m.restart_at_stop = t_stop >= m.boundary_time_s;
  for (const auto& e : m.events) {
    if (e.event->kind == PeriodicEvent::Kind::kDiscreteUpdate &&
        e.next_time() <= t_stop + Slack(t_stop)) {
      m.restart_at_stop = true;  // ProcessEvents restarts after any update
    }
  }
  double t_reached = t;
  m.rhs_error.clear();
  const sundials::StepOutcome outcome =
      m.integrator->Advance(t_stop, /*one_step=*/true, &t_reached, m.x.data());
  if (outcome == sundials::StepOutcome::kFailure) {
    const sundials::ErrorInfo& err = m.integrator->last_error();
    status->outcome = SimulatorStatus::Outcome::kFailed;
    status->flag_name = err.flag_name;
    status->message = err.message;
    if (!m.rhs_error.empty()) status->message += " (" + m.rhs_error + ")";
    // Trial states were scattered during the failed step: restore the last good one.
    ScatterState(m.t_good, m.x_good.data());
    return false;
  }
  if (outcome == sundials::StepOutcome::kReachedStopTime) t_reached = t_stop;
  ScatterState(t_reached, m.x.data());
  if (outcome == sundials::StepOutcome::kRootFound) {
    HandleRootsFound();
  } else if (m.has_projection && m.method == sundials::Method::kArkodeErk) {
    // ERKStep has no projection hook: project after every step and restart
    // (before the next step; see needs_reinitialize).
    ProjectAll(nullptr);
    m.needs_reinitialize = true;
  }
  return true;
}

}  // namespace slung
