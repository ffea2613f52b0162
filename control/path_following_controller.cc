#include "path_following_controller.h"

#include <cmath>
#include <stdexcept>

#include "equilibrium_lift.h"
#include "slung_load_signals.h"
#include "so3.h"

namespace slung::control {

using math::SlungLoadMeasurement;

PathFollowingController::PathFollowingController(std::string name,
                                                 plant::SlungLoadDescription model, Path path,
                                                 PathFollowingControllerConfig config)
    : OuterLoop(std::move(name), model.num_quads(), config.period_s),
      path_(std::move(path)),
      config_(std::move(config)),
      law_(model, ControlConfiguration(model.Anchors(), config_.weights), config_.gains) {
  DeclareInputs();
  state_ = DeclareAbstractState(State{});
  DeclareOutputs(model);
  if (config_.switch_guard.kind != SwitchGuardConfig::Kind::kNone && !(config_.switch_guard.blend_time_s > 0.0)) {
    throw std::invalid_argument("PathFollowingController: switch_guard.blend_time_s must be > 0");
  }
  DeclarePeriodicDiscreteUpdate(config_.period_s, config_.offset_s, &PathFollowingController::Update,
                                "path-following virtual control (Eq. 14-15, 18)");
}

void PathFollowingController::DeclareInputs() {
  namespace sig = plant::signals;
  const int n = num_quads();
  in_.measurement = plant::SlungLoadMeasurementInputs(
      n, plant::SlungLoadMeasurementInputs::Position::kDeclare, input_port_declarer());
  in_.delta_T_hat = &DeclareInputPort("delta_T_hat", sig::EffectiveForceDisturbance());
  in_.delta_R_hat = &DeclareInputPort("delta_R_hat", sig::EffectiveTorqueDisturbance());
  in_.delta_perp_hat = &DeclareInputPort("delta_perp_hat", sig::PerpendicularQuadDisturbance(n));
}

void PathFollowingController::DeclareOutputs(const plant::SlungLoadDescription& model) {
  const int n = num_quads();
  const std::string fI = plant::signals::kInertialFrame;
  // Before the first update: the zero-disturbance hover trim.
  const Eigen::VectorXd trim = HoverVirtualForce(law_.configuration(), model);
  const Eigen::VectorXd yaw = Eigen::VectorXd::Constant(
      n, config_.quad_yaw == PathFollowingControllerConfig::QuadYaw::kPayloadYaw
             ? path_.PayloadYaw(0)
             : 0.0);
  DeclareContractOutputs(trim, yaw, path_.PayloadYaw(0));
  out_.equilibrium_lift = DeclareLoggedOutput(
      "equilibrium_lift", {{n, 3}, "N", fI, "equilibrium cable force f_d,j (Eq. 18)"});
  out_.cable_tip_command = DeclareLoggedOutput(
      "cable_tip_command", {{n, 2}, "m", "F_I (x, y)", "equilibrium cable tip r_j,d (Eq. 18)"});
  out_.filter_state = DeclareLoggedOutput(
      "filter_state", {{6}, "", "F_I (F1), F_P (F2)", "filters F1 (m/s), F2 (1/s)"});
}

void PathFollowingController::Update(const Context& context, DiscreteValues* next) const {
  const int n = num_quads();
  const double t = context.get_time();
  const SlungLoadMeasurement m = in_.measurement.Eval(context);
  const Eigen::Vector3d delta_T = in_.delta_T_hat->Eval(context);
  const Eigen::Vector3d delta_R = in_.delta_R_hat->Eval(context);
  const Eigen::VectorXd& dperp = in_.delta_perp_hat->Eval(context);
  std::vector<Eigen::Vector3d> delta_perp;
  for (int j = 0; j < n; ++j) delta_perp.push_back(dperp.segment<3>(3 * j));

  State& state = next->get_mutable(state_);
  const Eigen::Vector3d F1 = state.F1_hat_mps;
  const Eigen::Vector3d F2 = state.F2_hat_per_s;
  const int old_index = state.segment_index;
  const int index = path_.Advance(old_index, t, m.p_IP_I_m);
  const GuardedReference g = Reference(context, old_index, index, m, &state);
  const PathReference& ref = g.ref;
  const double psi_d = g.psi_d;
  const Eigen::Matrix3d& R_d = g.R_d;

  const VirtualControlResult r = law_.Calc(m, ref, R_d, F1, F2, delta_T, delta_R, delta_perp);

  state.F1_hat_mps = F1 + config_.period_s * r.F1_dot;
  state.F2_hat_per_s = F2 + config_.period_s * r.F2_dot;
  state.segment_index = index;
  DiscreteValues& y = *next;
  const double psi_j =
      config_.quad_yaw == PathFollowingControllerConfig::QuadYaw::kPayloadYaw ? psi_d : 0.0;
  for (int j = 0; j < n; ++j) {
    y[out_.equilibrium_lift].segment<3>(3 * j) = r.lift.f_d_I_N[j];
    y[out_.cable_tip_command].segment<2>(2 * j) = r.lift.r_d_I_m[j];
  }
  y[out_.filter_state].head<3>() = F1;
  y[out_.filter_state].tail<3>() = F2;
  WriteUpdate(context, Command{r.f_v_I_N, Eigen::VectorXd::Constant(n, psi_j)},
              Report{index, ref.e_p, ref.e_v, r.e_r, psi_d}, next);
}

void PathFollowingController::WriteUpdate(const Context& context, const Command& command, const Report& report,
                                          DiscreteValues* next) const {
  WriteCommand(context.get_time(), command, next);
  WriteReport(report, next);
}

PathFollowingController::GuardedReference PathFollowingController::Reference(
    const Context& context, int old_index, int index, const SlungLoadMeasurement& m,
    State* next) const {
  GuardedReference g;
  g.ref = path_.Evaluate(index, m.p_IP_I_m, m.v_IP_I_mps);
  g.psi_d = path_.PayloadYaw(index);
  g.R_d = path_.PayloadAttitudeCommand(index);
  if (config_.switch_guard.kind == SwitchGuardConfig::Kind::kNone) return g;
  const double t = context.get_time(), T_b = config_.switch_guard.blend_time_s;
  double t_switch = next->last_switch_time_s;
  ReferenceJump jump = next->jump;
  double s_rate = 0.0;
  if (index != old_index) {
    // The step is taken against the guarded reference of the segment just
    // left, so a switch during a blend is continuous too.
    const double s_old = BlendWeight(t - t_switch, T_b, &s_rate);
    const PathReference old_ref =
        RemoveJump(path_.Evaluate(old_index, m.p_IP_I_m, m.v_IP_I_mps), jump, s_old, s_rate, m.v_IP_I_mps);
    const double old_psi = RemoveYawJump(path_.PayloadYaw(old_index), jump, s_old);
    jump = JumpBetween(old_ref, old_psi, g.ref, g.psi_d);
    t_switch = t;
  }
  next->last_switch_time_s = t_switch;
  next->jump = jump;
  const double s = BlendWeight(t - t_switch, T_b, &s_rate);
  if (s >= 1.0) return g;
  g.ref = RemoveJump(g.ref, jump, s, s_rate, m.v_IP_I_mps);
  g.psi_d = RemoveYawJump(g.psi_d, jump, s);
  g.R_d = math::RotationZYX(g.psi_d, 0.0, 0.0);
  return g;
}

}  // namespace slung::control
