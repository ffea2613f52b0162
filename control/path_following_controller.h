#pragma once

#include <limits>
#include <string>
#include <vector>

#include "name_value.h"
#include "outer_loop.h"
#include "path.h"
#include "path_following_gains.h"
#include "slung_load_description.h"
#include "slung_load_measurement_inputs.h"
#include "switch_guard.h"
#include "virtual_control_law.h"

namespace slung::control {

/// Options of the outer loop.
struct PathFollowingControllerConfig {
  double period_s = 0.01;  ///< T_s of the outer loop (docs/equations.md §11: 100 Hz).
  double offset_s = 0.0;   ///< first update time.
  PathFollowingGains gains;
  /// a_j; empty means 1/N.
  std::vector<double> weights;
  /// Quad yaw ψ_j in Eq. (19) (interpretation, docs/equations.md §11): 0
  /// (default) or the payload yaw command ψ_d. kPayloadYaw diverges on the
  /// Sec. V path: its 90° yaw step commands ω_d = (π/2)/T_s (docs/sec5.md, Findings).
  enum class QuadYaw { kPayloadYaw, kZero };
  QuadYaw quad_yaw = QuadYaw::kZero;
  /// The remedy applied at a segment switch; kNone is the paper's controller.
  SwitchGuardConfig switch_guard;

  /// The keys of `[controller]` that are fields here (`weights` is optional
  /// there, so the experiments' table lists it).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("period_s", &period_s, "s", schema::Period()));
    schema::SerializeFields(a, &gains, 0);
    // "zero" by default: docs/equations.md §11's psi_j = psi_d, with the
    // paper's raw numerical derivatives, commands (pi/2)/T_s = 157 rad/s at
    // Sec. V's 90 deg yaw step and the run diverges (docs/sec5.md, "Findings").
    a->Visit(schema::Choice("quad_yaw", &quad_yaw, {{"payload", QuadYaw::kPayloadYaw}, {"zero", QuadYaw::kZero}}));
    // The remedy at a segment switch (docs/switch-robustness.md); "none" is
    // the paper's controller.
    using Guard = SwitchGuardConfig::Kind;
    a->Visit(schema::Choice("switch_guard", &switch_guard.kind, {{"none", Guard::kNone}, {"blend", Guard::kBlend}}));
    a->Visit(schema::Field("switch_blend_time_s", &switch_guard.blend_time_s, "s",
                           schema::Between(0.0, std::numeric_limits<double>::infinity(),
                                           "the blend time of switch_guard = \"blend\" must be > 0 (e.g. 1.5)")));
  }
};

/// Outer loop: the path-following virtual control force, Eq. (14)–(15), with
/// the equilibrium lift of Eq. (18) (see VirtualControlLaw for the equations),
/// the path switching rule and the payload attitude schedule of Path.
///
/// Discrete-time system, period T_s. At each update t_k it samples its inputs
/// and, in this order: advances the active segment (Path::Advance, never
/// back); evaluates e_p, e_v, ė_p, v_d, v̇_d on it; takes R_IP,d = Rz(ψ_d);
/// computes f_v,j from the estimates Δ̂ on its inputs and the filter states
/// F̂_1, F̂_2; stores every output in discrete state; then steps the filters by
/// forward Euler, F̂ ← F̂ + T_s F̂̇ (initial value 0; continuous across segment
/// switches). All outputs are state-only, so the system has no direct
/// feedthrough: outputs on (t_k, t_k+1] are those computed at t_k. Before the
/// first update `virtual_force` holds the zero-disturbance hover trim
/// −(m_j + a_j m_p) g_I and `sampled` is 0 (the OuterLoop contract).
/// Timing: with UdeEstimator at the same period and offset, the controller
/// at t_k reads the estimates stored at t_{k−1} (all discrete updates at one
/// instant see pre-update values), i.e. a one-period delay on Δ̂.
///
/// Input ports (the plant's outputs and UdeEstimator's):
/// - `payload_position` (3, m, F_I), `payload_velocity` (3, m/s, F_I),
///   `payload_rotation` (9, row-major R_IP), `payload_angular_velocity` (3, rad/s, F_P),
///   `cable_tip` (N×2, m, F_I x,y), `cable_tip_velocity` (N×2, m/s, F_I x,y);
/// - `delta_T_hat` (3, N, F_I), `delta_R_hat` (3, N·m, F_P), `delta_perp_hat` (N×3, N, F_I).
/// Output ports (state-only): the OuterLoop contract (`virtual_force`,
/// `quad_yaw_command`, `sample_time`, `sampled` and the path report), then,
/// logged: `equilibrium_lift` f̂_d,j (N×3, N, F_I), `cable_tip_command` r̂_j,d
/// (N×2, m, F_I x,y) and `filter_state` [F̂_1 (F_I); F̂_2 (F_P)] (6).
class PathFollowingController : public OuterLoop {
 public:
  /// `model` is the controller's model of the plant (masses, inertia, anchors,
  /// cable lengths). Throws std::invalid_argument for an invalid
  /// configuration (ControlConfiguration), gains or period.
  PathFollowingController(std::string name, plant::SlungLoadDescription model, Path path,
                          PathFollowingControllerConfig config = {});

  const Path& path() const { return path_; }
  const VirtualControlLaw& law() const { return law_; }
  const PathFollowingControllerConfig& config() const { return config_; }

  /// The controller's memory between updates (abstract state).
  struct State {
    Eigen::Vector3d F1_hat_mps = Eigen::Vector3d::Zero();    ///< filter F̂_1 (Eq. 14), F_I
    Eigen::Vector3d F2_hat_per_s = Eigen::Vector3d::Zero();  ///< filter F̂_2 (Eq. 14), F_P
    int segment_index = 0;                                   ///< active path segment, 0-based
    /// With a switch guard: the time of the last switch (0 at the start) and
    /// the reference step there, which the blend removes.
    double last_switch_time_s = 0.0;
    ReferenceJump jump;
  };
  /// The state stored by the last update.
  const State& state(const Context& context) const { return context.get_abstract_state(state_); }

 protected:
  /// Writes one update's command and report into `next`: as they are here; a
  /// derived loop may change the command (the learning environment's
  /// residual action, experiments/scenarios/action_outer_loop.h).
  virtual void WriteUpdate(const Context& context, const Command& command, const Report& report,
                           DiscreteValues* next) const;

 private:
  struct Inputs {
    plant::SlungLoadMeasurementInputs measurement;
    const InputPort* delta_T_hat;
    const InputPort* delta_R_hat;
    const InputPort* delta_perp_hat;
  };
  // The discrete state group behind each output port.
  struct Outputs {
    DiscreteStateIndex equilibrium_lift, cable_tip_command, filter_state;
  };

  void DeclareInputs();
  void DeclareOutputs(const plant::SlungLoadDescription& model);
  void Update(const Context& context, DiscreteValues* next) const;
  // The reference, ψ_d and R_IP,d on segment `index` at time t, with the
  // switch guard's blend applied; updates the guard's memory in `next`.
  struct GuardedReference {
    PathReference ref;
    double psi_d = 0.0;
    Eigen::Matrix3d R_d = Eigen::Matrix3d::Identity();
  };
  GuardedReference Reference(const Context& context, int old_index, int index,
                             const math::SlungLoadMeasurement& m, State* next) const;

  Path path_;
  PathFollowingControllerConfig config_;
  VirtualControlLaw law_;
  Inputs in_{};
  Outputs out_;
  AbstractStateIndex<State> state_;
};

}  // namespace slung::control
