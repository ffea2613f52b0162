#include "sanity_monitor.h"

#include <Eigen/Geometry>

#include "text_format.h"

namespace slung::experiments {

namespace {
constexpr long kStallMinSteps = 100;

std::string Diverged(const std::string& what, double t, const std::string& key) {
  return "DIVERGED: " + what + " at t = " + FormatNumber(t) + " s (raise monitors." + key +
         " if this is intended)";
}
}  // namespace

SanityMonitor::SanityMonitor(const Diagram& diagram, const plant::SlungLoadPlantBase& plant,
                             const MonitorLimits& limits, const Simulator* simulator)
    : diagram_(diagram),
      plant_(plant),
      limits_(limits),
      simulator_(simulator),
      tension_port_(plant.GetOutputPort("cable_tension")),
      cable_vector_port_(plant.GetOutputPort("cable_vector")) {
  const auto& d = plant.description();
  double mass_kg = d.payload_mass_kg;
  for (const auto& q : d.quads) mass_kg += q.mass_kg;
  fleet_weight_N_ = mass_kg * d.gravity_mps2;
}

double SanityMonitor::InputPower(const Context& pc, const plant::SlungLoadState& s) const {
  const plant::SlungLoadInput& in = plant_.EvalInputs(pc);
  const std::vector<Eigen::Vector3d>& v_I = quad_velocity_I_mps_;
  double power = in.disturbance_force_I_N.dot(s.v_IP_I_mps) +
                 in.disturbance_torque_P_Nm.dot(s.w_IP_P_radps);
  for (int j = 0; j < plant_.num_quads(); ++j) {
    const Eigen::Vector3d lift = -in.thrust_N[j] * (s.q_Ij[j].normalized() * Eigen::Vector3d::UnitZ());
    power += (lift + in.quad_disturbance_force_I_N[j]).dot(v_I[j]) +
             in.torque_B_Nm[j].dot(s.w_Ij_B_radps[j]);
  }
  return power;
}

bool SanityMonitor::CheckStall(double t, std::string* reason) {
  const long steps = ++checks_;
  if (limits_.stall_window_s > 0.0 && limits_.min_mean_step_s > 0.0) {
    if (t - window_t_ >= limits_.stall_window_s) {
      window_t_ = t;
      window_steps_ = steps;
    }
    const long taken = steps - window_steps_;
    if (taken >= kStallMinSteps && (t - window_t_) / static_cast<double>(taken) < limits_.min_mean_step_s) {
      *reason = Diverged("stall: the mean step over the last " + std::to_string(taken) + " steps and events is " +
                             FormatNumber((t - window_t_) / static_cast<double>(taken)) + " s < " +
                             FormatNumber(limits_.min_mean_step_s) + " s",
                         t, "min_mean_step_s");
      return false;
    }
  }
  if (limits_.realtime_window_s > 0.0 && limits_.min_realtime_factor > 0.0) {
    const auto now = std::chrono::steady_clock::now();
    const double wall_s = std::chrono::duration<double>(now - wall_window_start_).count();
    if (wall_s >= limits_.realtime_window_s) {
      const double factor = (t - wall_window_t_) / wall_s;
      if (factor < limits_.min_realtime_factor) {
        *reason = Diverged("stall: " + FormatNumber(t - wall_window_t_) + " s simulated in the last " +
                               FormatNumber(wall_s) + " s of wall time (real-time factor " +
                               FormatNumber(factor) + " < " + FormatNumber(limits_.min_realtime_factor) + ")",
                           t, "min_realtime_factor");
        return false;
      }
      wall_window_start_ = now;
      wall_window_t_ = t;
    }
  }
  return true;
}

// The energy, tension, payload speed and spin limits at time t.
bool SanityMonitor::CheckLimits(double t, const Context& pc, double energy, std::string* reason) {
  const plant::SlungLoadState& s = state_;
  if (limits_.max_energy_excess_J > 0.0 && energy - energy0_J_ - work_J_ > limits_.max_energy_excess_J) {
    *reason = Diverged("energy grew by " + FormatNumber(energy - energy0_J_ - work_J_) +
                           " J more than the input work (limit " +
                           FormatNumber(limits_.max_energy_excess_J) + " J)",
                       t, "max_energy_excess_J");
    return false;
  }
  if (limits_.tension_weight_multiple > 0.0) {
    const Eigen::VectorXd& tension = tension_port_.Eval(pc);
    Eigen::Index j = 0;
    const double max_N = tension.size() > 0 ? tension.maxCoeff(&j) : 0.0;
    if (max_N > limits_.tension_weight_multiple * fleet_weight_N_) {
      *reason = Diverged("cable " + std::to_string(j + 1) + " tension " + FormatNumber(max_N) + " N > " +
                             FormatNumber(limits_.tension_weight_multiple) + " x the fleet weight " +
                             FormatNumber(fleet_weight_N_) + " N",
                         t, "tension_weight_multiple");
      return false;
    }
  }
  if (limits_.max_payload_speed_mps > 0.0 && s.v_IP_I_mps.norm() > limits_.max_payload_speed_mps) {
    *reason = Diverged("payload speed " + FormatNumber(s.v_IP_I_mps.norm()) + " m/s > " +
                           FormatNumber(limits_.max_payload_speed_mps) + " m/s",
                       t, "max_payload_speed_mps");
    return false;
  }
  if (limits_.max_payload_spin_radps > 0.0 && s.w_IP_P_radps.norm() > limits_.max_payload_spin_radps) {
    *reason = Diverged("payload spin " + FormatNumber(s.w_IP_P_radps.norm()) + " rad/s > " +
                           FormatNumber(limits_.max_payload_spin_radps) + " rad/s",
                       t, "max_payload_spin_radps");
    return false;
  }
  return true;
}

bool SanityMonitor::Check(const Context& root, std::string* reason) {
  const double t = root.get_time();
  const Context& pc = diagram_.GetSubsystemContext(plant_, root);
  const bool energy_on = limits_.max_energy_excess_J > 0.0;
  // A check after the discrete updates of the instant just checked sees the
  // same state: keep the state-only values (bit-identical to recomputing).
  const bool same_state = snapshot_.Unchanged(pc);
  if (!same_state) {
    state_ = plant_.EvalState(pc);
    if (energy_on) {
      plant_.CalcQuadKinematics(pc, &quad_position_I_m_, &quad_velocity_I_mps_);
      energy_J_ = plant_.CalcEnergy(pc);
    }
  }
  const plant::SlungLoadState& s = state_;
  const double power = energy_on ? InputPower(pc, s) : 0.0;
  const double energy = energy_on ? energy_J_ : 0.0;
  if (!started_) {
    started_ = true;
    energy0_J_ = energy;
    last_t_ = window_t_ = wall_window_t_ = t;
    last_power_W_ = power;
    window_steps_ = checks_;
    wall_window_start_ = std::chrono::steady_clock::now();
  }
  work_J_ += 0.5 * (last_power_W_ + power) * (t - last_t_);
  last_t_ = t;
  last_power_W_ = power;
  if (!CheckLimits(t, pc, energy, reason)) return false;
  // Below-horizontal tracking repeats exactly at an unchanged (t, state).
  if (same_state) return CheckStall(t, reason);
  const Eigen::VectorXd& L = cable_vector_port_.Eval(pc);
  int below = -1;
  for (int j = 0; j < plant_.num_quads() && below < 0 && limits_.below_horizontal_grace_s > 0.0; ++j) {
    if (L(3 * j + 2) > 0.0) below = j;
  }
  if (below < 0) {
    below_since_s_ = -1.0;
  } else if (below_since_s_ < 0.0) {
    below_since_s_ = t;
  } else if (t - below_since_s_ > limits_.below_horizontal_grace_s) {
    *reason = Diverged("cable " + std::to_string(below + 1) + " has been below the horizontal for " +
                           FormatNumber(t - below_since_s_) + " s > " +
                           FormatNumber(limits_.below_horizontal_grace_s) + " s",
                       t, "below_horizontal_grace_s");
    return false;
  }
  return CheckStall(t, reason);
}

}  // namespace slung::experiments
