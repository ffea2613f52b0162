#include "slung_load_plant_base.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cable_kinematics.h"
#include "slung_load_signals.h"
#include "so3.h"

namespace slung::plant {

SlungLoadPlantBase::SlungLoadPlantBase(std::string name, SlungLoadDescription description)
    : LeafSystem(std::move(name)), description_(std::move(description)) {
  const std::vector<std::string> problems = description_.Validate();
  if (!problems.empty()) {
    std::string msg = "invalid plant description:";
    for (const auto& p : problems) msg += "\n  - " + p;
    throw std::invalid_argument(msg);
  }
  const int n = num_quads();
  state_ = DeclareCacheEntry("state", SlungLoadState::AtRest(n),
                             [this](const Context& c, SlungLoadState* s) { *s = GetState(c); });
  quad_kinematics_ = DeclareCacheEntry(
      "quad kinematics", QuadKinematics{}, [this](const Context& c, QuadKinematics* k) {
        CalcQuadKinematics(c, &k->p_I_m, &k->v_I_mps);
      });
  inputs_ = DeclareCacheEntry("inputs", SlungLoadInput::Zero(n),
                              [this](const Context& c, SlungLoadInput* in) { CalcInputs(c, in); });
  acceleration_ = DeclareCacheEntry(
      "acceleration", SlungLoadAcceleration{}, [this](const Context& c, SlungLoadAcceleration* a) {
        *a = CalcAcceleration(c, EvalInputs(c));
      });
  DeclareInputs();
  DeclarePayloadOutputs();
  DeclareQuadAndCableOutputs();
  DeclareAccelerationOutputs();
}

void SlungLoadPlantBase::DeclareInputs() {
  const int n = num_quads();
  in_.thrust = &DeclareInputPort("thrust", signals::Thrust(n));
  in_.torque = &DeclareInputPort("torque", signals::Torque(n));
  in_.disturbance_payload_force =
      &DeclareInputPort("disturbance_payload_force", signals::PayloadDisturbanceForce());
  in_.disturbance_payload_torque =
      &DeclareInputPort("disturbance_payload_torque", signals::PayloadDisturbanceTorque());
  in_.disturbance_quad_force =
      &DeclareInputPort("disturbance_quad_force", signals::QuadDisturbanceForce(n));
}

void SlungLoadPlantBase::DeclarePayloadOutputs() {
  using F = Feedthrough;
  DeclareOutputPort(
      "payload_position", signals::PayloadPosition(),
      [this](const Context& c, Eigen::VectorXd* y) { *y = EvalState(c).p_IP_I_m; }, F::kStateOnly);
  DeclareOutputPort(
      "payload_velocity", signals::PayloadVelocity(),
      [this](const Context& c, Eigen::VectorXd* y) { *y = EvalState(c).v_IP_I_mps; }, F::kStateOnly);
  DeclareOutputPort(
      "payload_quaternion", signals::PayloadQuaternion(),
      [this](const Context& c, Eigen::VectorXd* y) {
        const Eigen::Quaterniond q = EvalState(c).q_IP.normalized();
        *y << q.w(), q.x(), q.y(), q.z();
      },
      F::kStateOnly);
  DeclareOutputPort(
      "payload_rotation", signals::PayloadRotation(),
      [this](const Context& c, Eigen::VectorXd* y) {
        const Eigen::Matrix3d R = EvalState(c).q_IP.normalized().toRotationMatrix();
        for (int r = 0; r < 3; ++r) {
          for (int k = 0; k < 3; ++k) (*y)(3 * r + k) = R(r, k);
        }
      },
      F::kStateOnly);
  DeclareOutputPort(
      "payload_euler_deg",
      SignalInfo{{3}, "deg", "F_P -> F_I", "payload roll, pitch, yaw (ZYX: R = Rz(yaw) Ry(pitch) Rx(roll))"},
      [this](const Context& c, Eigen::VectorXd* y) {
        const Eigen::Matrix3d R = EvalState(c).q_IP.normalized().toRotationMatrix();
        const double rad2deg = 180.0 / M_PI;
        *y = math::EulerZYX(R) * rad2deg;
      },
      F::kStateOnly);
  DeclareOutputPort(
      "payload_angular_velocity", signals::PayloadAngularVelocity(),
      [this](const Context& c, Eigen::VectorXd* y) { *y = EvalState(c).w_IP_P_radps; },
      F::kStateOnly);
}

// The quad ports, then (in this order: it is the port order) the cable ports.
void SlungLoadPlantBase::DeclareQuadAndCableOutputs() {
  using F = Feedthrough;
  const int n = num_quads();
  DeclareOutputPort(
      "quad_position", signals::QuadPosition(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const QuadKinematics& k = EvalQuadKinematics(c);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = k.p_I_m[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "quad_velocity", signals::QuadVelocity(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const QuadKinematics& k = EvalQuadKinematics(c);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = k.v_I_mps[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "quad_quaternion", signals::QuadQuaternion(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState& s = EvalState(c);
        for (int j = 0; j < n; ++j) {
          const Eigen::Quaterniond q = s.q_Ij[j].normalized();
          y->segment<4>(4 * j) << q.w(), q.x(), q.y(), q.z();
        }
      },
      F::kStateOnly);
  DeclareOutputPort(
      "quad_angular_velocity", signals::QuadAngularVelocity(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState& s = EvalState(c);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = s.w_Ij_B_radps[j];
      },
      F::kStateOnly);
  DeclareCableOutputs();
}

void SlungLoadPlantBase::DeclareCableOutputs() {
  using F = Feedthrough;
  const int n = num_quads();
  const std::string fI = signals::kInertialFrame;
  DeclareOutputPort(
      "cable_tip", signals::CableTip(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState& s = EvalState(c);
        for (int j = 0; j < n; ++j) y->segment<2>(2 * j) = s.cable_tip_I_m[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "cable_tip_velocity", signals::CableTipVelocity(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState& s = EvalState(c);
        for (int j = 0; j < n; ++j) y->segment<2>(2 * j) = s.cable_tip_velocity_I_mps[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "cable_vector", SignalInfo{{n, 3}, "m", fI, "cable vector L_j, anchor to quad attachment"},
      [this, n](const Context& c, Eigen::VectorXd* y) {
        // L_j = attachment point − anchor, from the exact quad kinematics.
        const SlungLoadState& s = EvalState(c);
        const QuadKinematics& k = EvalQuadKinematics(c);
        const Eigen::Matrix3d R_IP = s.q_IP.normalized().toRotationMatrix();
        for (int j = 0; j < n; ++j) {
          const auto& q = description_.quads[j];
          y->segment<3>(3 * j) = k.p_I_m[j] + s.q_Ij[j].normalized() * q.attachment_B_m -
                                 s.p_IP_I_m - R_IP * q.anchor_P_m;
        }
      },
      F::kStateOnly);
  DeclareOutputPort(
      "cable_taut", SignalInfo{{n}, "1", "", "1 while the cable is taut, 0 while slack"},
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const std::vector<bool> taut = CableTaut(c);
        for (int j = 0; j < n; ++j) (*y)(j) = taut[j] ? 1.0 : 0.0;
      },
      F::kStateOnly);
  DeclareOutputPort(
      "energy", SignalInfo{{1}, "J", fI, "kinetic + gravitational (NED, -g*sum(m z)) + elastic energy"},
      [this](const Context& c, Eigen::VectorXd* y) { (*y)(0) = CalcEnergy(c); }, F::kStateOnly);
}

void SlungLoadPlantBase::DeclareAccelerationOutputs() {
  const int n = num_quads();
  const std::string fI = signals::kInertialFrame;
  DeclareOutputPort(
      "cable_tension", SignalInfo{{n}, "N", "", "cable tension (>= 0; 0 while slack)"},
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadAcceleration& a = EvalAcceleration(c);
        for (int j = 0; j < n; ++j) (*y)(j) = a.tension_N[j];
      });
  DeclareOutputPort("payload_acceleration",
                    SignalInfo{{3}, "m/s^2", fI, "payload CM acceleration"},
                    [this](const Context& c, Eigen::VectorXd* y) {
                      *y = EvalAcceleration(c).a_IP_I_mps2;
                    });
  DeclareOutputPort(
      "quad_acceleration", SignalInfo{{n, 3}, "m/s^2", fI, "quadrotor CM accelerations"},
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadAcceleration& a = EvalAcceleration(c);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = a.a_Ij_I_mps2[j];
      });
  DeclareOutputPort(
      "quad_specific_force",
      signals::QuadSpecificForce(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadAcceleration& a = EvalAcceleration(c);
        const SlungLoadState& s = EvalState(c);
        const Eigen::Vector3d g_I(0, 0, description_.gravity_mps2);
        for (int j = 0; j < n; ++j) {
          y->segment<3>(3 * j) =
              s.q_Ij[j].normalized().toRotationMatrix().transpose() * (a.a_Ij_I_mps2[j] - g_I);
        }
      });
}

double SlungLoadPlantBase::CalcElasticEnergy(const Context&) const { return 0.0; }

void SlungLoadPlantBase::CalcQuadKinematics(const Context& context,
                                            std::vector<Eigen::Vector3d>* p_I_m,
                                            std::vector<Eigen::Vector3d>* v_I_mps) const {
  CalcQuadKinematics(EvalState(context), p_I_m, v_I_mps);
}

double SlungLoadPlantBase::CalcEnergy(const Context& context) const {
  return CalcMechanicalEnergy(EvalState(context)) + CalcElasticEnergy(context);
}

const SlungLoadInput& SlungLoadPlantBase::EvalInputs(const Context& context) const {
  return inputs_.Eval(context);
}

void SlungLoadPlantBase::CalcInputs(const Context& context, SlungLoadInput* in_ptr) const {
  const int n = num_quads();
  SlungLoadInput& in = *in_ptr;
  const Eigen::VectorXd& f = in_.thrust->Eval(context);
  const Eigen::VectorXd& tau = in_.torque->Eval(context);
  in.disturbance_force_I_N = in_.disturbance_payload_force->Eval(context);
  in.disturbance_torque_P_Nm = in_.disturbance_payload_torque->Eval(context);
  const Eigen::VectorXd& dq = in_.disturbance_quad_force->Eval(context);
  for (int j = 0; j < n; ++j) {
    in.thrust_N[j] = f(j);
    in.torque_B_Nm[j] = tau.segment<3>(3 * j);
    in.quad_disturbance_force_I_N[j] = dq.segment<3>(3 * j);
  }
}

const SlungLoadAcceleration& SlungLoadPlantBase::EvalAcceleration(const Context& context) const {
  return acceleration_.Eval(context);
}

const SlungLoadState& SlungLoadPlantBase::EvalState(const Context& context) const {
  return state_.Eval(context);
}

const SlungLoadPlantBase::QuadKinematics& SlungLoadPlantBase::EvalQuadKinematics(
    const Context& context) const {
  return quad_kinematics_.Eval(context);
}

void SlungLoadPlantBase::CalcQuadKinematics(const SlungLoadState& s,
                                            std::vector<Eigen::Vector3d>* p_I_m,
                                            std::vector<Eigen::Vector3d>* v_I_mps) const {
  const int n = num_quads();
  const Eigen::Matrix3d R_IP = s.q_IP.normalized().toRotationMatrix();
  const Eigen::Vector3d w_I = R_IP * s.w_IP_P_radps;
  p_I_m->resize(n);
  v_I_mps->resize(n);
  for (int j = 0; j < n; ++j) {
    const auto& q = description_.quads[j];
    const Eigen::Matrix3d R_Ij = s.q_Ij[j].normalized().toRotationMatrix();
    const Eigen::Vector3d t_I = R_IP * q.anchor_P_m;
    const Eigen::Vector3d d_I = R_Ij * q.attachment_B_m;
    const Eigen::Vector3d wj_I = R_Ij * s.w_Ij_B_radps[j];
    const math::TautCable cable = math::CalcTautCable(s.cable_tip_I_m[j], q.cable_length_m, j + 1);
    const Eigen::Vector3d Ldot_I = math::CableVectorRate(
        s.cable_tip_I_m[j], s.cable_tip_velocity_I_mps[j], cable.s_m);
    (*p_I_m)[j] = s.p_IP_I_m + t_I + cable.L_I_m - d_I;
    (*v_I_mps)[j] = s.v_IP_I_mps + w_I.cross(t_I) + Ldot_I - wj_I.cross(d_I);
  }
}

double SlungLoadPlantBase::CalcMechanicalEnergy(const SlungLoadState& s) const {
  const double g = description_.gravity_mps2;
  std::vector<Eigen::Vector3d> p, v;
  CalcQuadKinematics(s, &p, &v);
  double ke = 0.5 * description_.payload_mass_kg * s.v_IP_I_mps.squaredNorm() +
              0.5 * s.w_IP_P_radps.dot(description_.payload_inertia_P_kgm2 * s.w_IP_P_radps);
  double pe = -g * description_.payload_mass_kg * s.p_IP_I_m.z();
  for (int j = 0; j < num_quads(); ++j) {
    const auto& q = description_.quads[j];
    ke += 0.5 * q.mass_kg * v[j].squaredNorm() +
          0.5 * s.w_Ij_B_radps[j].dot(q.inertia_B_kgm2 * s.w_Ij_B_radps[j]);
    pe += -g * q.mass_kg * p[j].z();
  }
  return ke + pe;
}

}  // namespace slung::plant
