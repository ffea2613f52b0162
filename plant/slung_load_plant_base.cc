#include "slung_load_plant_base.h"

#include <algorithm>
#include <any>
#include <cmath>
#include <stdexcept>

#include "cable_kinematics.h"
#include "slung_load_signals.h"
#include "so3.h"

namespace slung::plant {

namespace {
struct AccelerationMemo {
  std::uint64_t version = ~std::uint64_t{0};
  SlungLoadAcceleration value;
};

}  // namespace

SlungLoadPlantBase::SlungLoadPlantBase(std::string name, SlungLoadDescription description)
    : LeafSystem(std::move(name)), description_(std::move(description)) {
  const std::vector<std::string> problems = description_.Validate();
  if (!problems.empty()) {
    std::string msg = "invalid plant description:";
    for (const auto& p : problems) msg += "\n  - " + p;
    throw std::invalid_argument(msg);
  }
  const int n = num_quads();
  const std::string fI = signals::kInertialFrame;
  DeclareInputPort("thrust", signals::Thrust(n));
  DeclareInputPort("torque", signals::Torque(n));
  DeclareInputPort("disturbance_payload_force", signals::PayloadDisturbanceForce());
  DeclareInputPort("disturbance_payload_torque", signals::PayloadDisturbanceTorque());
  DeclareInputPort("disturbance_quad_force", signals::QuadDisturbanceForce(n));

  using F = Feedthrough;
  DeclareOutputPort("payload_position", signals::PayloadPosition(),
                    [this](const Context& c, Eigen::VectorXd* y) { *y = GetState(c).p_IP_I_m; },
                    F::kStateOnly);
  DeclareOutputPort("payload_velocity", signals::PayloadVelocity(),
                    [this](const Context& c, Eigen::VectorXd* y) { *y = GetState(c).v_IP_I_mps; },
                    F::kStateOnly);
  DeclareOutputPort(
      "payload_quaternion", signals::PayloadQuaternion(),
      [this](const Context& c, Eigen::VectorXd* y) {
        const Eigen::Quaterniond q = GetState(c).q_IP.normalized();
        *y << q.w(), q.x(), q.y(), q.z();
      },
      F::kStateOnly);
  DeclareOutputPort(
      "payload_rotation", signals::PayloadRotation(),
      [this](const Context& c, Eigen::VectorXd* y) {
        const Eigen::Matrix3d R = GetState(c).q_IP.normalized().toRotationMatrix();
        for (int r = 0; r < 3; ++r) {
          for (int k = 0; k < 3; ++k) (*y)(3 * r + k) = R(r, k);
        }
      },
      F::kStateOnly);
  DeclareOutputPort(
      "payload_euler_deg",
      SignalInfo{{3}, "deg", "F_P -> F_I", "payload roll, pitch, yaw (ZYX: R = Rz(yaw) Ry(pitch) Rx(roll))"},
      [this](const Context& c, Eigen::VectorXd* y) {
        const Eigen::Matrix3d R = GetState(c).q_IP.normalized().toRotationMatrix();
        const double rad2deg = 180.0 / M_PI;
        *y = math::EulerZYX(R) * rad2deg;
      },
      F::kStateOnly);
  DeclareOutputPort(
      "payload_angular_velocity", signals::PayloadAngularVelocity(),
      [this](const Context& c, Eigen::VectorXd* y) { *y = GetState(c).w_IP_P_radps; }, F::kStateOnly);
  DeclareOutputPort(
      "quad_position", signals::QuadPosition(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        std::vector<Eigen::Vector3d> p, v;
        CalcQuadKinematics(c, &p, &v);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = p[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "quad_velocity", signals::QuadVelocity(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        std::vector<Eigen::Vector3d> p, v;
        CalcQuadKinematics(c, &p, &v);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = v[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "quad_quaternion", signals::QuadQuaternion(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState s = GetState(c);
        for (int j = 0; j < n; ++j) {
          const Eigen::Quaterniond q = s.q_Ij[j].normalized();
          y->segment<4>(4 * j) << q.w(), q.x(), q.y(), q.z();
        }
      },
      F::kStateOnly);
  DeclareOutputPort(
      "quad_angular_velocity", signals::QuadAngularVelocity(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState s = GetState(c);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = s.w_Ij_B_radps[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "cable_tip", signals::CableTip(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState s = GetState(c);
        for (int j = 0; j < n; ++j) y->segment<2>(2 * j) = s.cable_tip_I_m[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "cable_tip_velocity", signals::CableTipVelocity(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const SlungLoadState s = GetState(c);
        for (int j = 0; j < n; ++j) y->segment<2>(2 * j) = s.cable_tip_velocity_I_mps[j];
      },
      F::kStateOnly);
  DeclareOutputPort(
      "cable_vector", SignalInfo{{n, 3}, "m", fI, "cable vector L_j, anchor to quad attachment"},
      [this, n](const Context& c, Eigen::VectorXd* y) {
        // L_j = attachment point − anchor, from the exact quad kinematics.
        const SlungLoadState s = GetState(c);
        std::vector<Eigen::Vector3d> p, v;
        CalcQuadKinematics(c, &p, &v);
        const Eigen::Matrix3d R_IP = s.q_IP.normalized().toRotationMatrix();
        for (int j = 0; j < n; ++j) {
          const auto& q = description_.quads[j];
          y->segment<3>(3 * j) = p[j] + s.q_Ij[j].normalized() * q.attachment_B_m -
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
      [this](const Context& c, Eigen::VectorXd* y) {
        (*y)(0) = CalcEnergy(c);
      },
      F::kStateOnly);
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
        const SlungLoadState s = GetState(c);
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
  CalcQuadKinematics(GetState(context), p_I_m, v_I_mps);
}

double SlungLoadPlantBase::CalcEnergy(const Context& context) const {
  return CalcMechanicalEnergy(GetState(context)) + CalcElasticEnergy(context);
}

SlungLoadInput SlungLoadPlantBase::EvalInputs(const Context& context) const {
  const int n = num_quads();
  SlungLoadInput in = SlungLoadInput::Zero(n);
  const Eigen::VectorXd& f = EvalInput(context, 0);
  const Eigen::VectorXd& tau = EvalInput(context, 1);
  in.disturbance_force_I_N = EvalInput(context, 2);
  in.disturbance_torque_P_Nm = EvalInput(context, 3);
  const Eigen::VectorXd& dq = EvalInput(context, 4);
  for (int j = 0; j < n; ++j) {
    in.thrust_N[j] = f(j);
    in.torque_B_Nm[j] = tau.segment<3>(3 * j);
    in.quad_disturbance_force_I_N[j] = dq.segment<3>(3 * j);
  }
  return in;
}

const SlungLoadAcceleration& SlungLoadPlantBase::EvalAcceleration(const Context& context) const {
  std::any& slot = context.scratch(kAccelerationScratchSlot);
  if (!slot.has_value()) slot = AccelerationMemo{};
  auto& memo = std::any_cast<AccelerationMemo&>(slot);
  if (memo.version != context.version()) {
    memo.value = CalcAcceleration(context, EvalInputs(context));
    memo.version = context.version();
  }
  return memo.value;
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
