#pragma once

#include "slung/control/equilibrium_lift.h"
#include "slung/control/outer_loop.h"
#include "slung/control/path.h"
#include "slung/plant/slung_load_measurement_inputs.h"
#include "slung/systems/name_value.h"

namespace custom {

namespace ctl = slung::control;
namespace plt = slung::plant;

/// Gains of PdLiftController, the keys of `[controller.pd-lift]`; all per unit
/// mass or inertia, so they do not depend on the payload.
struct PdLiftGains {
  double k_p_per_s2 = 1.0;             ///< payload position stiffness, 1/s².
  double k_d_per_s = 1.6;              ///< payload velocity damping, 1/s.
  double max_acceleration_mps2 = 3.0;  ///< limit on ‖a_d‖, m/s².
  double k_R_per_s2 = 4.0;             ///< payload attitude stiffness, 1/s².
  double k_W_per_s = 4.0;              ///< payload rate damping, 1/s.
  double k_tip_per_s2 = 4.0;           ///< cable tip stiffness, 1/s².
  double k_tip_rate_per_s = 4.0;       ///< cable tip damping, 1/s.

  template <typename Archive>
  void Serialize(Archive* a) {
    using slung::schema::Field;
    using slung::schema::Positive;
    a->Visit(Field("k_p_per_s2", &k_p_per_s2, "1/s^2", Positive()));
    a->Visit(Field("k_d_per_s", &k_d_per_s, "1/s", Positive()));
    a->Visit(Field("max_acceleration_mps2", &max_acceleration_mps2, "m/s^2", Positive()));
    a->Visit(Field("k_R_per_s2", &k_R_per_s2, "1/s^2", Positive()));
    a->Visit(Field("k_W_per_s", &k_W_per_s, "1/s", Positive()));
    a->Visit(Field("k_tip_per_s2", &k_tip_per_s2, "1/s^2", Positive()));
    a->Visit(Field("k_tip_rate_per_s", &k_tip_rate_per_s, "1/s", Positive()));
  }
};

/// What CalcPdLift produces at one sample.
struct PdLiftCommand {
  std::vector<Eigen::Vector3d> f_v_I_N;  ///< f_v,j, quad force command, N, F_I.
  ctl::EquilibriumLift lift;             ///< f̂_d,j and r̂_j,d of Eq. (18).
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
PdLiftCommand CalcPdLift(const ctl::ControlConfiguration& configuration, const plt::SlungLoadDescription& model,
                         const PdLiftGains& gains, const slung::math::SlungLoadMeasurement& measurement,
                         const ctl::PathReference& reference, const Eigen::Matrix3d& R_IP_d);

/// The discrete block around CalcPdLift, an slung::control::OuterLoop at
/// `period_s`: at each update it samples the plant outputs (inputs declared
/// with slung::plant::SlungLoadMeasurementInputs), advances the path segment
/// (Path::Advance), evaluates the law on it and writes the OuterLoop command
/// (ψ_j = 0) and path report. Logged besides: `desired_acceleration` a_d (3,
/// m/s², F_I) and `equilibrium_lift` f̂_d,j (N×3, N, F_I). State: the active
/// path segment (abstract).
class PdLiftController : public ctl::OuterLoop {
 public:
  PdLiftController(plt::SlungLoadDescription model, ctl::Path path, PdLiftGains gains, double period_s);

 private:
  void Update(const slung::Context& context, slung::DiscreteValues* next) const;

  plt::SlungLoadDescription model_;
  ctl::ControlConfiguration configuration_;
  ctl::Path path_;
  PdLiftGains gains_;
  plt::SlungLoadMeasurementInputs measurement_;
  slung::AbstractStateIndex<int> segment_;
  slung::DiscreteStateIndex desired_acceleration_, equilibrium_lift_;
};

/// Registers PdLiftController as `controller.type = "pd-lift"`, with its
/// gains in `[controller.pd-lift]`. Call it before slung::experiments::SlungMain.
void RegisterPdLift();

}  // namespace custom
