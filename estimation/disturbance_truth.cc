#include "disturbance_truth.h"

#include "cable_kinematics.h"
#include "slung_load_signals.h"
#include "so3.h"

namespace slung::estimation {

DisturbanceTruth::DisturbanceTruth(std::string name, plant::SlungLoadDescription description)
    : LeafSystem(std::move(name)), description_(std::move(description)) {
  const int n = description_.num_quads();
  namespace sig = plant::signals;
  in_.disturbance_payload_force =
      &DeclareInputPort("disturbance_payload_force", sig::PayloadDisturbanceForce());
  in_.disturbance_payload_torque =
      &DeclareInputPort("disturbance_payload_torque", sig::PayloadDisturbanceTorque());
  in_.disturbance_quad_force =
      &DeclareInputPort("disturbance_quad_force", sig::QuadDisturbanceForce(n));
  in_.payload_rotation = &DeclareInputPort("payload_rotation", sig::PayloadRotation());
  in_.cable_tip = &DeclareInputPort("cable_tip", sig::CableTip(n));
  disturbances_ = DeclareCacheEntry(
      "effective disturbances", EffectiveDisturbances{},
      [this](const Context& c, EffectiveDisturbances* d) { *d = CalcFromInputs(c); });
  DeclareOutputPort("delta_T_true", sig::EffectiveForceDisturbance(),
                    [this](const Context& c, Eigen::VectorXd* y) {
                      *y = disturbances_.Eval(c).delta_T_I_N;
                    });
  DeclareOutputPort("delta_R_true", sig::EffectiveTorqueDisturbance(),
                    [this](const Context& c, Eigen::VectorXd* y) {
                      *y = disturbances_.Eval(c).delta_R_P_Nm;
                    });
  DeclareOutputPort(
      "delta_perp_true",
      sig::PerpendicularQuadDisturbance(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const EffectiveDisturbances& d = disturbances_.Eval(c);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = d.delta_perp_I_N[j];
      });
}

// Eq. (7): Δ_T = Δ_t + Σ Δ_∥j (F_I), Δ_R = Δ_r + Σ t_j^× R_PI Δ_∥j (F_P), with
// Δ_∥j = L_jL_jᵀΔ_j/l²; Eq. (8) is the dynamics written with these lumped terms.
EffectiveDisturbances DisturbanceTruth::Calc(const plant::SlungLoadDescription& description,
                                             const Eigen::Matrix3d& R_IP,
                                             const std::vector<Eigen::Vector2d>& r,
                                             const Eigen::Vector3d& delta_t,
                                             const Eigen::Vector3d& delta_r,
                                             const std::vector<Eigen::Vector3d>& delta_quad) {
  EffectiveDisturbances d;
  d.delta_T_I_N = delta_t;
  d.delta_R_P_Nm = delta_r;
  const Eigen::Matrix3d R_PI = R_IP.transpose();
  for (int j = 0; j < description.num_quads(); ++j) {
    const auto& q = description.quads[j];
    const math::CableKinematics c(r[j], Eigen::Vector2d::Zero(), q.cable_length_m);
    const Eigen::Vector3d perp = c.P_perp() * delta_quad[j];
    const Eigen::Vector3d par = delta_quad[j] - perp;
    d.delta_perp_I_N.push_back(perp);
    d.delta_T_I_N += par;
    d.delta_R_P_Nm += q.anchor_P_m.cross(R_PI * par);
  }
  return d;
}

EffectiveDisturbances DisturbanceTruth::CalcFromInputs(const Context& context) const {
  const int n = description_.num_quads();
  const Eigen::VectorXd& tip = in_.cable_tip->Eval(context);
  const Eigen::VectorXd& dq = in_.disturbance_quad_force->Eval(context);
  std::vector<Eigen::Vector2d> r;
  std::vector<Eigen::Vector3d> delta_quad;
  for (int j = 0; j < n; ++j) {
    r.push_back(tip.segment<2>(2 * j));
    delta_quad.push_back(dq.segment<3>(3 * j));
  }
  return Calc(description_, math::MatrixFromRowMajor(in_.payload_rotation->Eval(context), 0), r,
              in_.disturbance_payload_force->Eval(context),
              in_.disturbance_payload_torque->Eval(context), delta_quad);
}

}  // namespace slung::estimation
