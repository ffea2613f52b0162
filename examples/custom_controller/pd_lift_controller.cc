#include "pd_lift_controller.h"

#include "slung/control/virtual_control_law.h"
#include "slung/experiments/closed_loop_config.h"
#include "slung/experiments/outer_loop_registry.h"
#include "slung/plant/slung_load_signals.h"

namespace custom {

namespace ex = slung::experiments;

PdLiftCommand CalcPdLift(const ctl::ControlConfiguration& configuration, const plt::SlungLoadDescription& model,
                         const PdLiftGains& gains, const slung::math::SlungLoadMeasurement& m,
                         const ctl::PathReference& reference, const Eigen::Matrix3d& R_IP_d) {
  const int n = model.num_quads();
  const Eigen::Vector3d g_I(0, 0, model.gravity_mps2);
  PdLiftCommand out;
  out.a_d_I_mps2 = reference.v_d_dot - gains.k_p_per_s2 * reference.e_p - gains.k_d_per_s * reference.e_v;
  const double a_norm = out.a_d_I_mps2.norm();
  if (a_norm > gains.max_acceleration_mps2) out.a_d_I_mps2 *= gains.max_acceleration_mps2 / a_norm;
  out.e_r = ctl::VirtualControlLaw::AttitudeError(m.R_IP, R_IP_d);
  const Eigen::Vector3d tau_d_P_Nm =
      -model.payload_inertia_P_kgm2 * (gains.k_R_per_s2 * out.e_r + gains.k_W_per_s * m.w_IP_P_radps);
  const std::vector<Eigen::Vector3d> no_perp(n, Eigen::Vector3d::Zero());
  out.lift =
      ctl::CalcEquilibriumLift(configuration, model, m.R_IP, -model.payload_mass_kg * out.a_d_I_mps2, -tau_d_P_Nm, no_perp);
  for (int j = 0; j < n; ++j) {
    const double m_j = model.quads[j].mass_kg;
    Eigen::Vector3d f = m_j * (out.a_d_I_mps2 - g_I) + out.lift.f_d_I_N[j];
    f.head<2>() -= m_j * (gains.k_tip_per_s2 * (m.cable_tip_I_m[j] - out.lift.r_d_I_m[j]) +
                          gains.k_tip_rate_per_s * m.cable_tip_velocity_I_mps[j]);
    out.f_v_I_N.push_back(f);
  }
  return out;
}

PdLiftController::PdLiftController(plt::SlungLoadDescription model, ctl::Path path, PdLiftGains gains, double period_s)
    : OuterLoop("controller", model.num_quads(), period_s),
      model_(std::move(model)),
      configuration_(model_.Anchors()),
      path_(std::move(path)),
      gains_(gains) {
  const int n = num_quads();
  measurement_ = plt::SlungLoadMeasurementInputs(
      n, plt::SlungLoadMeasurementInputs::Position::kDeclare, input_port_declarer());
  segment_ = DeclareAbstractState(0);
  DeclareContractOutputs(ctl::HoverVirtualForce(configuration_, model_), Eigen::VectorXd::Zero(n),
                         path_.PayloadYaw(0));
  const std::string fI = plt::signals::kInertialFrame;
  desired_acceleration_ = DeclareLoggedOutput(
      "desired_acceleration", {{3}, "m/s^2", fI, "desired payload acceleration a_d"});
  equilibrium_lift_ = DeclareLoggedOutput("equilibrium_lift", {{n, 3}, "N", fI, "cable force f_d,j (Eq. 18)"});
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, &PdLiftController::Update, "PD + Eq. (18) lift allocation");
}

void PdLiftController::Update(const slung::Context& context, slung::DiscreteValues* next) const {
  const slung::math::SlungLoadMeasurement m = measurement_.Eval(context);
  const int index = path_.Advance(context.get_abstract_state(segment_), context.get_time(), m.p_IP_I_m);
  const ctl::PathReference ref = path_.Evaluate(index, m.p_IP_I_m, m.v_IP_I_mps);
  const PdLiftCommand c = CalcPdLift(configuration_, model_, gains_, m, ref, path_.PayloadAttitudeCommand(index));
  next->get_mutable(segment_) = index;
  slung::DiscreteValues& y = *next;
  for (int j = 0; j < num_quads(); ++j) y[equilibrium_lift_].segment<3>(3 * j) = c.lift.f_d_I_N[j];
  y[desired_acceleration_] = c.a_d_I_mps2;
  WriteCommand(context.get_time(), Command{c.f_v_I_N, Eigen::VectorXd::Zero(num_quads())}, next);
  WriteReport(Report{index, ref.e_p, ref.e_v, c.e_r, path_.PayloadYaw(index)}, next);
}

void RegisterPdLift() {
  ex::OuterLoopRegistry::Global().Register(ex::MakeOuterLoopType<PdLiftGains>(
      "pd-lift", "a PD on the payload pose with the Eq. (18) lift allocation, no UDE (keys: [controller.pd-lift])",
      [](const ex::OuterLoopSetup& s, const PdLiftGains& gains, slung::DiagramBuilder* b) -> ctl::OuterLoop& {
        const ex::ClosedLoopConfig& c = s.closed_loop;
        return b->AddSystem<PdLiftController>(c.model, ctl::Path(c.segments, c.path_options), gains,
                                              c.controller.period_s);
      }));
}

}  // namespace custom
