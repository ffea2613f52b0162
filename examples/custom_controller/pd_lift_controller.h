#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "slung/control/control_configuration.h"
#include "slung/control/equilibrium_lift.h"
#include "slung/control/path.h"
#include "slung/plant/slung_load_description.h"
#include "slung/plant/slung_load_measurement.h"
#include "slung/plant/slung_load_measurement_inputs.h"
#include "slung/systems/leaf_system.h"

namespace custom {

/// Gains of PdLiftController; all per unit mass or inertia, so they do not
/// depend on the payload.
struct PdLiftGains {
  double k_p_per_s2 = 1.0;              ///< payload position stiffness, 1/s².
  double k_d_per_s = 1.6;               ///< payload velocity damping, 1/s.
  double max_acceleration_mps2 = 3.0;   ///< limit on ‖a_d‖, m/s².
  double k_R_per_s2 = 4.0;              ///< payload attitude stiffness, 1/s².
  double k_W_per_s = 4.0;               ///< payload rate damping, 1/s.
  double k_tip_per_s2 = 4.0;            ///< cable tip stiffness, 1/s².
  double k_tip_rate_per_s = 4.0;        ///< cable tip damping, 1/s.
};

/// What CalcPdLift produces at one sample.
struct PdLiftCommand {
  std::vector<Eigen::Vector3d> f_v_I_N;      ///< f_v,j, quad force command, N, F_I.
  slung::control::EquilibriumLift lift;      ///< f̂_d,j and r̂_j,d of Eq. (18).
  Eigen::Vector3d a_d_I_mps2 = Eigen::Vector3d::Zero();  ///< desired payload acceleration, F_I.
  Eigen::Vector3d e_r = Eigen::Vector3d::Zero();         ///< payload attitude error, F_P.
};

/// A PD outer loop on the payload pose with the Eq. (18) lift allocation:
///   a_d = sat(v̇_d − k_p e_p − k_d e_v)                      (F_I, ‖a_d‖ ≤ a_max),
///   τ_d = −J_p (k_R e_r + k_W ω_p)                           (F_P),
///   Eq. (18) with Δ̂_T = −m_p a_d, Δ̂_R = −τ_d, Δ̂_⊥j = 0, so that
///     Σ f̂_d,j = m_p (a_d − g_I) and Σ t_j^× R_PI f̂_d,j = τ_d,
///   f_v,j = m_j (a_d − g_I) + f̂_d,j − m_j [k_tip (r_j − r̂_j,d) + k_tip,v v_j; 0],
/// i.e. each quad carries its own mass at a_d, pulls its cable with f̂_d,j and
/// is steered so that its cable points along f̂_d,j. e_p, e_v, v̇_d come from
/// the path, e_r = ½ vee(R_dᵀR − RᵀR_d) with R_d = Rz(ψ_d). No disturbance
/// estimate: a constant disturbance F leaves a position offset F/(m_p k_p).
PdLiftCommand CalcPdLift(const slung::control::ControlConfiguration& configuration,
                         const slung::plant::SlungLoadDescription& model, const PdLiftGains& gains,
                         const slung::math::SlungLoadMeasurement& measurement,
                         const slung::control::PathReference& reference,
                         const Eigen::Matrix3d& R_IP_d);

/// The discrete block around CalcPdLift, period `period_s`: at each update t_k
/// it samples the plant outputs, advances the path segment (Path::Advance),
/// evaluates the law on it and stores every output in a discrete state group
/// of its own, exposed as a state output port (no direct feedthrough: outputs
/// on (t_k, t_k+1] are those computed at t_k). Before the first update
/// `virtual_force` is the hover trim −(m_j + a_j m_p) g_I and `sample_time` is
/// −1, as for PathFollowingController, so that it drives
/// slung::control::AttitudeTracker the same way.
///
/// Input ports (plant outputs, slung::plant::SlungLoadMeasurementInputs):
/// `payload_position` (3, m, F_I), `payload_velocity` (3, m/s, F_I),
/// `payload_rotation` (9, row-major R_IP), `payload_angular_velocity` (3, rad/s, F_P),
/// `cable_tip` (N×2, m, F_I x,y), `cable_tip_velocity` (N×2, m/s, F_I x,y).
/// Output ports (state-only): `virtual_force` (N×3, N, F_I), `quad_yaw_command`
/// (N, rad, 0), `sample_time` (1, s), and for logging `segment_index` (1),
/// `position_error` e_p (3, m, F_I), `velocity_error` e_v (3, m/s, F_I),
/// `attitude_error` e_r (3, 1, F_P), `desired_acceleration` a_d (3, m/s², F_I),
/// `equilibrium_lift` f̂_d,j (N×3, N, F_I), `cable_tip_command` r̂_j,d (N×2, m).
/// Discrete state: the active path segment, then one group per output port.
class PdLiftController : public slung::LeafSystem {
 public:
  PdLiftController(std::string name, slung::plant::SlungLoadDescription model,
                   slung::control::Path path, PdLiftGains gains, double period_s);

 private:
  // The discrete state group behind each output port.
  struct Outputs {
    slung::DiscreteStateIndex virtual_force, quad_yaw_command, sample_time, segment_index,
        position_error, velocity_error, attitude_error, desired_acceleration, equilibrium_lift,
        cable_tip_command;
  };

  void DeclareOutputs();
  void Update(const slung::Context& context, slung::DiscreteValues* next) const;

  int n_;
  slung::plant::SlungLoadDescription model_;
  slung::control::ControlConfiguration configuration_;
  slung::control::Path path_;
  PdLiftGains gains_;
  slung::plant::SlungLoadMeasurementInputs measurement_;  // the input ports
  slung::AbstractStateIndex<int> segment_;                // active path segment (abstract state)
  Outputs out_;
};

}  // namespace custom
