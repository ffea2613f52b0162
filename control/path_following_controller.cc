#include "path_following_controller.h"

#include <cmath>
#include <stdexcept>

#include "slung_load_signals.h"
#include "so3.h"

namespace slung::control {

using math::SlungLoadMeasurement;

namespace {
enum Input {
  kPayloadPosition,
  kPayloadVelocity,
  kPayloadRotation,
  kPayloadAngularVelocity,
  kCableTip,
  kCableTipVelocity,
  kDeltaT,
  kDeltaR,
  kDeltaPerp
};

std::vector<Eigen::Vector3d> Anchors(const plant::SlungLoadDescription& model) {
  std::vector<Eigen::Vector3d> t;
  for (const auto& q : model.quads) t.push_back(q.anchor_P_m);
  return t;
}
}  // namespace

PathFollowingController::PathFollowingController(std::string name,
                                                 plant::SlungLoadDescription model, Path path,
                                                 PathFollowingControllerConfig config)
    : LeafSystem(std::move(name)),
      n_(model.num_quads()),
      path_(std::move(path)),
      config_(std::move(config)),
      law_(model, ControlConfiguration(Anchors(model), config_.weights), config_.gains) {
  const int n = n_;
  const std::string fI = plant::signals::kInertialFrame;
  namespace sig = plant::signals;
  DeclareInputPort("payload_position", sig::PayloadPosition());
  DeclareInputPort("payload_velocity", sig::PayloadVelocity());
  DeclareInputPort("payload_rotation", sig::PayloadRotation());
  DeclareInputPort("payload_angular_velocity", sig::PayloadAngularVelocity());
  DeclareInputPort("cable_tip", sig::CableTip(n));
  DeclareInputPort("cable_tip_velocity", sig::CableTipVelocity(n));
  DeclareInputPort("delta_T_hat", sig::EffectiveForceDisturbance());
  DeclareInputPort("delta_R_hat", sig::EffectiveTorqueDisturbance());
  DeclareInputPort("delta_perp_hat", sig::PerpendicularQuadDisturbance(n));

  struct Out {
    std::string name;
    SignalInfo info;
  };
  const std::vector<Out> outs = {
      {"virtual_force", {{n, 3}, "N", fI, "virtual control force f_v,j (Eq. 15)"}},
      {"quad_yaw_command", {{n}, "rad", "", "quadrotor yaw command psi_j for Eq. 19"}},
      {"sample_time", {{1}, "s", "", "time of the update that produced the outputs (-1 before)"}},
      {"segment_index", {{1}, "1", "", "active path segment, 0-based"}},
      {"position_error", {{3}, "m", fI, "path position error e_p"}},
      {"velocity_error", {{3}, "m/s", fI, "path velocity error e_v"}},
      {"attitude_error", {{3}, "1", "F_P", "payload attitude error e_r (Eq. 10)"}},
      {"payload_yaw_command", {{1}, "rad", "", "payload yaw command psi_d"}},
      {"equilibrium_lift", {{n, 3}, "N", fI, "equilibrium cable force f_d,j (Eq. 18)"}},
      {"cable_tip_command", {{n, 2}, "m", "F_I (x, y)", "equilibrium cable tip r_j,d (Eq. 18)"}},
      {"filter_state", {{6}, "", "F_I (F1), F_P (F2)", "filters F1 (m/s), F2 (1/s)"}},
  };
  int offset = 0;
  for (const auto& o : outs) {
    layout_.emplace_back(o.name, offset);
    const int size = o.info.size();
    DeclareOutputPort(
        o.name, o.info,
        [offset, size](const Context& c, Eigen::VectorXd* y) {
          *y = c.get_discrete_state(kOutputGroup).segment(offset, size);
        },
        Feedthrough::kStateOnly);
    offset += size;
  }

  DeclareDiscreteState(Eigen::VectorXd::Zero(6));
  DeclareDiscreteState(Eigen::VectorXd::Zero(1));
  Eigen::VectorXd outputs = Eigen::VectorXd::Zero(offset);
  const Eigen::Vector3d g_I(0, 0, model.gravity_mps2);
  for (int j = 0; j < n; ++j) {
    outputs.segment<3>(Offset("virtual_force") + 3 * j) =
        -(model.quads[j].mass_kg + law_.configuration().a(j) * model.payload_mass_kg) * g_I;
    outputs(Offset("quad_yaw_command") + j) =
        config_.quad_yaw == PathFollowingControllerConfig::QuadYaw::kPayloadYaw
            ? path_.PayloadYaw(0)
            : 0.0;
  }
  outputs(Offset("sample_time")) = -1.0;
  outputs(Offset("payload_yaw_command")) = path_.PayloadYaw(0);
  DeclareDiscreteState(outputs);

  DeclarePeriodicDiscreteUpdate(
      config_.period_s, config_.offset_s,
      [this](const Context& c, DiscreteValues* next) { Update(c, next); },
      "path-following virtual control (Eq. 14-15, 18)");
}

int PathFollowingController::Offset(const std::string& output) const {
  for (const auto& [name, offset] : layout_) {
    if (name == output) return offset;
  }
  throw std::logic_error("PathFollowingController: no output '" + output + "'");
}

void PathFollowingController::Update(const Context& context, DiscreteValues* next) const {
  const int n = n_;
  const double t = context.get_time();
  const SlungLoadMeasurement m = SlungLoadMeasurement::FromPortValues(
      EvalInput(context, kPayloadPosition), EvalInput(context, kPayloadVelocity),
      EvalInput(context, kPayloadRotation), EvalInput(context, kPayloadAngularVelocity),
      EvalInput(context, kCableTip), EvalInput(context, kCableTipVelocity));
  const Eigen::Vector3d delta_T = EvalInput(context, kDeltaT);
  const Eigen::Vector3d delta_R = EvalInput(context, kDeltaR);
  const Eigen::VectorXd& dperp = EvalInput(context, kDeltaPerp);
  std::vector<Eigen::Vector3d> delta_perp;
  for (int j = 0; j < n; ++j) delta_perp.push_back(dperp.segment<3>(3 * j));

  const Eigen::VectorXd& filters = context.get_discrete_state(kFilterGroup);
  const Eigen::Vector3d F1 = filters.head<3>();
  const Eigen::Vector3d F2 = filters.tail<3>();
  const int old_index = static_cast<int>(std::lround(context.get_discrete_state(kSegmentGroup)(0)));
  const int index = path_.Advance(old_index, t, m.p_IP_I_m);
  const PathReference ref = path_.Evaluate(index, m.p_IP_I_m, m.v_IP_I_mps);
  const double psi_d = path_.PayloadYaw(index);
  const Eigen::Matrix3d R_d = path_.PayloadAttitudeCommand(index);

  const VirtualControlResult r = law_.Calc(m, ref, R_d, F1, F2, delta_T, delta_R, delta_perp);

  (*next)[kFilterGroup].head<3>() = F1 + config_.period_s * r.F1_dot;
  (*next)[kFilterGroup].tail<3>() = F2 + config_.period_s * r.F2_dot;
  (*next)[kSegmentGroup](0) = index;
  Eigen::VectorXd& y = (*next)[kOutputGroup];
  const double psi_j =
      config_.quad_yaw == PathFollowingControllerConfig::QuadYaw::kPayloadYaw ? psi_d : 0.0;
  for (int j = 0; j < n; ++j) {
    y.segment<3>(Offset("virtual_force") + 3 * j) = r.f_v_I_N[j];
    y(Offset("quad_yaw_command") + j) = psi_j;
    y.segment<3>(Offset("equilibrium_lift") + 3 * j) = r.lift.f_d_I_N[j];
    y.segment<2>(Offset("cable_tip_command") + 2 * j) = r.lift.r_d_I_m[j];
  }
  y(Offset("sample_time")) = t;
  y(Offset("segment_index")) = index;
  y.segment<3>(Offset("position_error")) = ref.e_p;
  y.segment<3>(Offset("velocity_error")) = ref.e_v;
  y.segment<3>(Offset("attitude_error")) = r.e_r;
  y(Offset("payload_yaw_command")) = psi_d;
  y.segment<3>(Offset("filter_state")) = F1;
  y.segment<3>(Offset("filter_state") + 3) = F2;
}

}  // namespace slung::control
