#include "pd_lift_controller.h"

#include <cmath>
#include <stdexcept>

#include "slung/control/virtual_control_law.h"
#include "slung/plant/slung_load_signals.h"

namespace custom {

namespace {
namespace sig = slung::plant::signals;

enum Input { kPosition, kVelocity, kRotation, kAngularVelocity, kCableTip, kCableTipVelocity };

// Output ports in the order of the stored output vector (discrete group 1).
enum Output { kForce, kYaw, kSampleTime, kSegment, kEp, kEv, kEr, kAd, kLift, kTipCommand, kNumOutputs };

std::vector<Eigen::Vector3d> Anchors(const slung::plant::SlungLoadDescription& model) {
  std::vector<Eigen::Vector3d> t;
  for (const auto& q : model.quads) t.push_back(q.anchor_P_m);
  return t;
}

std::vector<slung::SignalInfo> OutputInfos(int n) {
  const std::string fI = sig::kInertialFrame;
  return {{{n, 3}, "N", fI, "quad force command f_v,j"},
          {{n}, "rad", "", "quadrotor yaw command psi_j (0)"},
          {{1}, "s", "", "time of the update that produced the outputs (-1 before)"},
          {{1}, "1", "", "active path segment, 0-based"},
          {{3}, "m", fI, "path position error e_p"},
          {{3}, "m/s", fI, "path velocity error e_v"},
          {{3}, "1", sig::kPayloadFrame, "payload attitude error e_r"},
          {{3}, "m/s^2", fI, "desired payload acceleration a_d"},
          {{n, 3}, "N", fI, "cable force f_d,j (Eq. 18)"},
          {{n, 2}, "m", sig::kCableTipFrame, "cable tip command r_j,d (Eq. 18)"}};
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
  DeclareInputPort("payload_position", sig::PayloadPosition());
  DeclareInputPort("payload_velocity", sig::PayloadVelocity());
  DeclareInputPort("payload_rotation", sig::PayloadRotation());
  DeclareInputPort("payload_angular_velocity", sig::PayloadAngularVelocity());
  DeclareInputPort("cable_tip", sig::CableTip(n_));
  DeclareInputPort("cable_tip_velocity", sig::CableTipVelocity(n_));

  const char* names[kNumOutputs] = {"virtual_force",  "quad_yaw_command", "sample_time",
                                    "segment_index",  "position_error",   "velocity_error",
                                    "attitude_error", "desired_acceleration", "equilibrium_lift",
                                    "cable_tip_command"};
  const std::vector<slung::SignalInfo> infos = OutputInfos(n_);
  int offset = 0;
  for (int i = 0; i < kNumOutputs; ++i) {
    const int size = infos[i].size();
    offsets_.push_back(offset);
    DeclareOutputPort(
        names[i], infos[i],
        [offset, size](const slung::Context& c, Eigen::VectorXd* y) {
          *y = c.get_discrete_state(1).segment(offset, size);
        },
        Feedthrough::kStateOnly);
    offset += size;
  }
  DeclareDiscreteState(Eigen::VectorXd::Zero(1));  // group 0: active segment
  Eigen::VectorXd outputs = Eigen::VectorXd::Zero(offset);
  const Eigen::Vector3d g_I(0, 0, model_.gravity_mps2);
  for (int j = 0; j < n_; ++j) {
    outputs.segment<3>(offsets_[kForce] + 3 * j) = -(model_.quads[j].mass_kg + configuration_.a(j) * model_.payload_mass_kg) * g_I;
  }
  outputs(offsets_[kSampleTime]) = -1.0;
  DeclareDiscreteState(outputs);  // group 1: stored outputs
  DeclarePeriodicDiscreteUpdate(
      period_s, 0.0, [this](const slung::Context& c, slung::DiscreteValues* next) { Update(c, next); },
      "PD + Eq. (18) lift allocation");
}

void PdLiftController::Update(const slung::Context& context, slung::DiscreteValues* next) const {
  const auto m = slung::math::SlungLoadMeasurement::FromPortValues(
      EvalInput(context, kPosition), EvalInput(context, kVelocity), EvalInput(context, kRotation),
      EvalInput(context, kAngularVelocity), EvalInput(context, kCableTip),
      EvalInput(context, kCableTipVelocity));
  const double t = context.get_time();
  const int old_index = static_cast<int>(std::lround(context.get_discrete_state(0)(0)));
  const int index = path_.Advance(old_index, t, m.p_IP_I_m);
  const slung::control::PathReference ref = path_.Evaluate(index, m.p_IP_I_m, m.v_IP_I_mps);
  const PdLiftCommand c = CalcPdLift(configuration_, model_, gains_, m, ref, path_.PayloadAttitudeCommand(index));

  (*next)[0](0) = index;
  Eigen::VectorXd& y = (*next)[1];
  for (int j = 0; j < n_; ++j) {
    y.segment<3>(offsets_[kForce] + 3 * j) = c.f_v_I_N[j];
    y(offsets_[kYaw] + j) = 0.0;
    y.segment<3>(offsets_[kLift] + 3 * j) = c.lift.f_d_I_N[j];
    y.segment<2>(offsets_[kTipCommand] + 2 * j) = c.lift.r_d_I_m[j];
  }
  y(offsets_[kSampleTime]) = t;
  y(offsets_[kSegment]) = index;
  y.segment<3>(offsets_[kEp]) = ref.e_p;
  y.segment<3>(offsets_[kEv]) = ref.e_v;
  y.segment<3>(offsets_[kEr]) = c.e_r;
  y.segment<3>(offsets_[kAd]) = c.a_d_I_mps2;
}

}  // namespace custom
