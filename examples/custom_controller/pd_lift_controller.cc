#include "pd_lift_controller.h"

#include <cmath>
#include <stdexcept>

#include "slung/control/virtual_control_law.h"
#include "slung/plant/slung_load_signals.h"

namespace custom {

namespace {
namespace sig = slung::plant::signals;

std::vector<Eigen::Vector3d> Anchors(const slung::plant::SlungLoadDescription& model) {
  std::vector<Eigen::Vector3d> t;
  for (const auto& q : model.quads) t.push_back(q.anchor_P_m);
  return t;
}

}  // namespace

PdLiftCommand CalcPdLift(const slung::control::ControlConfiguration& configuration,
                         const slung::plant::SlungLoadDescription& model, const PdLiftGains& gains,
                         const slung::math::SlungLoadMeasurement& m,
                         const slung::control::PathReference& reference,
                         const Eigen::Matrix3d& R_IP_d) {
  const int n = model.num_quads();
  const Eigen::Vector3d g_I(0, 0, model.gravity_mps2);
  PdLiftCommand out;
  out.a_d_I_mps2 = reference.v_d_dot - gains.k_p_per_s2 * reference.e_p - gains.k_d_per_s * reference.e_v;
  const double a_norm = out.a_d_I_mps2.norm();
  if (a_norm > gains.max_acceleration_mps2) out.a_d_I_mps2 *= gains.max_acceleration_mps2 / a_norm;
  out.e_r = slung::control::VirtualControlLaw::AttitudeError(m.R_IP, R_IP_d);
  const Eigen::Vector3d tau_d_P_Nm =
      -model.payload_inertia_P_kgm2 * (gains.k_R_per_s2 * out.e_r + gains.k_W_per_s * m.w_IP_P_radps);
  const std::vector<Eigen::Vector3d> no_perp(n, Eigen::Vector3d::Zero());
  out.lift = slung::control::CalcEquilibriumLift(configuration, model, m.R_IP,
                                                 -model.payload_mass_kg * out.a_d_I_mps2, -tau_d_P_Nm, no_perp);
  for (int j = 0; j < n; ++j) {
    const double m_j = model.quads[j].mass_kg;
    Eigen::Vector3d f = m_j * (out.a_d_I_mps2 - g_I) + out.lift.f_d_I_N[j];
    f.head<2>() -= m_j * (gains.k_tip_per_s2 * (m.cable_tip_I_m[j] - out.lift.r_d_I_m[j]) +
                          gains.k_tip_rate_per_s * m.cable_tip_velocity_I_mps[j]);
    out.f_v_I_N.push_back(f);
  }
  return out;
}

PdLiftController::PdLiftController(std::string name, slung::plant::SlungLoadDescription model,
                                   slung::control::Path path, PdLiftGains gains, double period_s)
    : slung::LeafSystem(std::move(name)),
      n_(model.num_quads()),
      model_(std::move(model)),
      configuration_(Anchors(model_)),
      path_(std::move(path)),
      gains_(gains) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("PdLiftController: period_s must be a finite number > 0");
  }
  measurement_ = slung::plant::SlungLoadMeasurementInputs(
      n_, slung::plant::SlungLoadMeasurementInputs::Position::kDeclare, input_port_declarer());
  segment_ = DeclareAbstractState(0);
  DeclareOutputs();
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, &PdLiftController::Update, "PD + Eq. (18) lift allocation");
}

void PdLiftController::DeclareOutputs() {
  const int n = n_;
  const std::string fI = sig::kInertialFrame;
  out_.virtual_force = DeclareStateOutputPort(
      "virtual_force", {{n, 3}, "N", fI, "quad force command f_v,j"},
      slung::control::HoverVirtualForce(configuration_, model_));  // before the first update
  out_.quad_yaw_command =
      DeclareStateOutputPort("quad_yaw_command", {{n}, "rad", "", "quadrotor yaw command psi_j (0)"});
  out_.sample_time = DeclareStateOutputPort(
      "sample_time", {{1}, "s", "", "time of the update that produced the outputs (-1 before)"},
      Eigen::VectorXd::Constant(1, -1.0));
  out_.segment_index =
      DeclareStateOutputPort("segment_index", {{1}, "1", "", "active path segment, 0-based"});
  out_.position_error =
      DeclareStateOutputPort("position_error", {{3}, "m", fI, "path position error e_p"});
  out_.velocity_error =
      DeclareStateOutputPort("velocity_error", {{3}, "m/s", fI, "path velocity error e_v"});
  out_.attitude_error = DeclareStateOutputPort(
      "attitude_error", {{3}, "1", sig::kPayloadFrame, "payload attitude error e_r"});
  out_.desired_acceleration = DeclareStateOutputPort(
      "desired_acceleration", {{3}, "m/s^2", fI, "desired payload acceleration a_d"});
  out_.equilibrium_lift =
      DeclareStateOutputPort("equilibrium_lift", {{n, 3}, "N", fI, "cable force f_d,j (Eq. 18)"});
  out_.cable_tip_command = DeclareStateOutputPort(
      "cable_tip_command", {{n, 2}, "m", sig::kCableTipFrame, "cable tip command r_j,d (Eq. 18)"});
}

void PdLiftController::Update(const slung::Context& context, slung::DiscreteValues* next) const {
  const slung::math::SlungLoadMeasurement m = measurement_.Eval(context);
  const double t = context.get_time();
  const int old_index = context.get_abstract_state(segment_);
  const int index = path_.Advance(old_index, t, m.p_IP_I_m);
  const slung::control::PathReference ref = path_.Evaluate(index, m.p_IP_I_m, m.v_IP_I_mps);
  const PdLiftCommand c = CalcPdLift(configuration_, model_, gains_, m, ref, path_.PayloadAttitudeCommand(index));

  slung::DiscreteValues& y = *next;
  next->get_mutable(segment_) = index;
  for (int j = 0; j < n_; ++j) {
    y[out_.virtual_force].segment<3>(3 * j) = c.f_v_I_N[j];
    y[out_.equilibrium_lift].segment<3>(3 * j) = c.lift.f_d_I_N[j];
    y[out_.cable_tip_command].segment<2>(2 * j) = c.lift.r_d_I_m[j];
  }
  y[out_.quad_yaw_command].setZero();
  y[out_.sample_time](0) = t;
  y[out_.segment_index](0) = index;
  y[out_.position_error] = ref.e_p;
  y[out_.velocity_error] = ref.e_v;
  y[out_.attitude_error] = c.e_r;
  y[out_.desired_acceleration] = c.a_d_I_mps2;
}

}  // namespace custom
