#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "diagram.h"
#include "monitor_limits.h"
#include "simulator.h"
#include "slung_load_plant_base.h"
#include "state_snapshot.h"

namespace slung::experiments {

/// Ends a runaway slung-load run (a Simulator monitor, checked after every
/// step and event). Check() returns false with a reason starting
/// "DIVERGED: ", which RunContext turns into status "failed: DIVERGED: …":
///
/// - max_j T_j > tension_weight_multiple · (m_p + Σ m_j) g;
/// - ‖v_p‖ > max_payload_speed_mps, ‖ω_p‖ > max_payload_spin_radps;
/// - E(t) − E(0) − W(t) > max_energy_excess_J, where W = ∫ P_in dt (trapezoid
///   between checks) and P_in = Σ_j (f_L,j + Δ_j)·v_qj + τ_j·ω_j + Δ_t·v_p + Δ_r·ω_p;
/// - a cable vector L_j (anchor → quad, F_I, z down) with L_j,z > 0 for
///   longer than below_horizontal_grace_s;
/// - stall: a mean interval between checks (steps and events) below
///   min_mean_step_s within a stall_window_s window of simulated time, or simulated/wall time below min_realtime_factor over
///   a realtime_window_s window of wall time.
class SanityMonitor {
 public:
  /// `simulator` is the one this monitor watches (may be null).
  SanityMonitor(const Diagram& diagram, const plant::SlungLoadPlantBase& plant,
                const MonitorLimits& limits, const Simulator* simulator);

  bool Check(const Context& root, std::string* reason);

 private:
  double InputPower(const Context& plant_context, const plant::SlungLoadState& state) const;
  bool CheckStall(double t, std::string* reason);
  bool CheckLimits(double t, const Context& plant_context, double energy_J, std::string* reason);

  const Diagram& diagram_;
  const plant::SlungLoadPlantBase& plant_;
  MonitorLimits limits_;
  const Simulator* simulator_;
  const OutputPort& tension_port_;
  const OutputPort& cable_vector_port_;
  // State-only values of the last state seen (see StateSnapshot).
  StateSnapshot snapshot_;
  plant::SlungLoadState state_;
  std::vector<Eigen::Vector3d> quad_position_I_m_, quad_velocity_I_mps_;
  double energy_J_ = 0.0;
  double fleet_weight_N_ = 0.0;
  bool started_ = false;
  double energy0_J_ = 0.0, work_J_ = 0.0, last_t_ = 0.0, last_power_W_ = 0.0;
  double below_since_s_ = -1.0;
  double window_t_ = 0.0;
  long window_steps_ = 0;
  long checks_ = 0;  ///< calls of Check: one per step or event.
  std::chrono::steady_clock::time_point wall_window_start_;
  double wall_window_t_ = 0.0;
};

}  // namespace slung::experiments
