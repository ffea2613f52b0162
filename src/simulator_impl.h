#pragma once

// Private to the Simulator (simulator.cc, simulator_steps.cc).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "leaf_system.h"
#include "ode_integrator.h"
#include "simulator.h"

namespace slung {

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
  // The state was projected after an ERK step: restart at it before the next
  // step, unless a restart for an event comes first (one restart, not two).
  bool needs_reinitialize = false;
  Eigen::VectorXd x;
  // ProcessEvents' lists, kept to reuse their storage.
  std::vector<std::pair<int, DiscreteValues>> updates;
  std::vector<const EventRef*> publishes;
  long own_projections = 0;  // projections the Simulator applied itself
  std::string rhs_error;  // last recoverable RHS failure (e.g. invalid state)

  // Per AdvanceTo call.
  double boundary_time_s = 0.0;
  // The stop time of the step being taken, and whether the integrator is
  // restarted there (a discrete update is due, or the call ends).
  double t_stop = 0.0;
  bool restart_at_stop = false;
  sundials::Problem problem;
  bool problem_installed = false;  // handed to the integrator in this call
  double t_good = 0.0;             // last accepted (t, x), restored on failure
  Eigen::VectorXd x_good;
  std::chrono::steady_clock::time_point wall_start;
  double wall_before = 0.0;  // stats_.wall_time_s when the call began
};

namespace simulator_internal {

constexpr double kTimeEps = 1e-12;

/// Tolerance of "an event is due at t" comparisons.
inline double Slack(double t) { return kTimeEps * std::max(1.0, std::abs(t)); }

}  // namespace simulator_internal
}  // namespace slung
