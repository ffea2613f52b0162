#include "virtual_control_law.h"

#include <stdexcept>
#include <string>

#include "cable_kinematics.h"
#include "so3.h"

namespace slung::control {

using math::CableKinematics;
using math::Skew;
using math::SlungLoadMeasurement;
using math::Vee;

VirtualControlLaw::VirtualControlLaw(plant::SlungLoadDescription model,
                                     ControlConfiguration configuration, PathFollowingGains gains)
    : model_(std::move(model)), configuration_(std::move(configuration)), gains_(gains) {
  std::vector<std::string> problems = gains_.Validate();
  for (const auto& p : model_.Validate()) problems.push_back("model: " + p);
  if (model_.num_quads() != configuration_.num_quads()) {
    problems.push_back("model has " + std::to_string(model_.num_quads()) +
                       " quadrotors but the configuration " +
                       std::to_string(configuration_.num_quads()) + "; use the same anchors");
  } else {
    for (int j = 0; j < model_.num_quads(); ++j) {
      if ((model_.quads[j].anchor_P_m - configuration_.t(j)).norm() > 1e-12) {
        problems.push_back("model anchor t_" + std::to_string(j + 1) +
                           " differs from the configuration's; build the configuration from "
                           "the model anchors");
      }
    }
  }
  if (!problems.empty()) {
    std::string msg = "VirtualControlLaw:";
    for (const auto& p : problems) msg += "\n  - " + p;
    throw std::invalid_argument(msg);
  }
}

Eigen::Vector3d VirtualControlLaw::AttitudeError(const Eigen::Matrix3d& R,
                                                 const Eigen::Matrix3d& R_d) {
  return 0.5 * Vee(R_d.transpose() * R - R.transpose() * R_d);
}

Eigen::Vector3d VirtualControlLaw::AttitudeErrorRate(const Eigen::Matrix3d& R,
                                                     const Eigen::Matrix3d& R_d,
                                                     const Eigen::Vector3d& w) {
  const Eigen::Matrix3d RtRd = R.transpose() * R_d;
  return 0.5 * (RtRd.trace() * Eigen::Matrix3d::Identity() - RtRd) * w;
}

VirtualControlResult VirtualControlLaw::Calc(const SlungLoadMeasurement& m,
                                             const PathReference& ref,
                                             const Eigen::Matrix3d& R_IP_d,
                                             const Eigen::Vector3d& F1, const Eigen::Vector3d& F2,
                                             const Eigen::Vector3d& delta_T,
                                             const Eigen::Vector3d& delta_R,
                                             const std::vector<Eigen::Vector3d>& delta_perp) const {
  const int n = configuration_.num_quads();
  if (static_cast<int>(m.cable_tip_I_m.size()) != n || static_cast<int>(delta_perp.size()) != n) {
    throw std::invalid_argument("VirtualControlLaw::Calc: expected " + std::to_string(n) +
                                " cables and perpendicular estimates");
  }
  const PathFollowingGains& k = gains_;
  const Eigen::Matrix3d Kv = k.k_v_per_s.asDiagonal();
  const Eigen::Matrix3d Kr = k.k_r_per_s.asDiagonal();
  const Eigen::Matrix3d K0 = k.K0_Nspm.asDiagonal();
  const Eigen::Matrix3d& R = m.R_IP;
  const Eigen::Matrix3d R_PI = R.transpose();
  const Eigen::Vector3d& w = m.w_IP_P_radps;
  const double m_p = model_.payload_mass_kg;
  const Eigen::Matrix3d& J_p = model_.payload_inertia_P_kgm2;

  VirtualControlResult out;
  out.lift = CalcEquilibriumLift(configuration_, model_, R, delta_T, delta_R, delta_perp);
  out.e_r = AttitudeError(R, R_IP_d);
  out.e_r_dot = AttitudeErrorRate(R, R_IP_d, w);

  std::vector<CableKinematics> cables;
  std::vector<Eigen::Vector2d> mu(n);
  Eigen::Vector3d R1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d R2 = Eigen::Vector3d::Zero();
  for (int j = 0; j < n; ++j) {
    cables.emplace_back(m.cable_tip_I_m[j], m.cable_tip_velocity_I_mps[j],
                        model_.quads[j].cable_length_m);
    mu[j] = k.k_L_per_s * (m.cable_tip_I_m[j] - out.lift.r_d_I_m[j]);
    const Eigen::Vector3d Bvm = cables[j].B() * (m.cable_tip_velocity_I_mps[j] + mu[j]);
    R1 += configuration_.a(j) * Bvm;
    R2 += configuration_.a(j) * configuration_.E(j).transpose() * R_PI * Bvm;
  }
  out.F1_dot = -k.lambda_1_per_s * F1 + k.k_r1 * R1;
  out.F2_dot = -k.lambda_2_per_s * F2 + k.k_r2 * R2;

  const Eigen::Vector3d zeta = Kv * ref.e_p + F1 - ref.v_d;
  const Eigen::Vector3d zeta_dot = Kv * ref.e_p_dot + out.F1_dot - ref.v_d_dot;
  const Eigen::Vector3d eta = Kr * out.e_r + F2;
  const Eigen::Vector3d eta_dot = Kr * out.e_r_dot + out.F2_dot;
  const Eigen::Vector3d s_p = ref.e_v + Kv * ref.e_p;
  const Eigen::Vector3d s_r = w + Kr * out.e_r;
  const Eigen::Matrix3d W = Skew(w);

  for (int j = 0; j < n; ++j) {
    const CableKinematics& c = cables[j];
    const double m_j = model_.quads[j].mass_kg;
    const double a_j = configuration_.a(j);
    const Eigen::Matrix3d T = Skew(configuration_.t(j));
    const Eigen::Vector3d Bv = c.B() * m.cable_tip_velocity_I_mps[j];
    const Eigen::Vector3d d_RTeta = R * (W * T * eta + T * eta_dot);
    const Eigen::Vector3d f_0 =
        -m_j * (zeta_dot + k.k_L_per_s * Bv + c.BdotTimes(mu[j]) - d_RTeta);
    const Eigen::Vector3d v_q = m.v_IP_I_mps - R * T * w + Bv;
    const Eigen::Vector3d phi = v_q + zeta - R * T * eta + c.B() * mu[j];
    const Eigen::Vector3d f_a = -K0 * phi;
    const Eigen::Vector3d f_b = -a_j * m_p * (zeta_dot + k.k_p_per_s * s_p);
    const Eigen::Vector3d f_c =
        -a_j * R * configuration_.E(j) * (J_p * eta_dot + k.k_Omega * s_r);
    out.f_v_I_N.push_back(f_0 + f_a + f_b + f_c + out.lift.f_t_I_N[j]);
  }
  return out;
}

}  // namespace slung::control
