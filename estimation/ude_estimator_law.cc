#include "ude_estimator_law.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cable_kinematics.h"
#include "so3.h"
#include "text_format.h"

namespace slung::estimation {

using math::CableKinematics;
using math::SlungLoadMeasurement;

UdeEstimatorLaw::UdeEstimatorLaw(plant::SlungLoadDescription model, UdeGains gains,
                                 double period_s, bool use_imu)
    : model_(std::move(model)), gains_(gains), period_s_(period_s), use_imu_(use_imu) {
  std::vector<std::string> problems = schema::CheckFields(gains_);
  const std::string period = schema::CheckProblem("period_s", period_s_, "s", schema::Positive());
  if (!period.empty()) problems.push_back(period);
  if (!problems.empty()) throw std::invalid_argument("UdeEstimator: " + problems.front());
  const std::vector<std::string> model_problems = model_.Validate();
  if (!model_problems.empty()) {
    std::string msg = "UdeEstimator: invalid model:";
    for (const auto& p : model_problems) msg += "\n  - " + p;
    throw std::invalid_argument(msg);
  }
}

std::vector<Eigen::Vector3d> UdeEstimatorLaw::QuadVelocities(const SlungLoadMeasurement& m) const {
  std::vector<Eigen::Vector3d> v;
  for (int j = 0; j < num_quads(); ++j) {
    const CableKinematics c(m.cable_tip_I_m[j], m.cable_tip_velocity_I_mps[j],
                            model_.quads[j].cable_length_m);
    v.push_back(m.v_IP_I_mps + m.R_IP * m.w_IP_P_radps.cross(model_.quads[j].anchor_P_m) +
                c.Ldot());
  }
  return v;
}

Eigen::Vector3d UdeEstimatorLaw::LinearMomentum(const SlungLoadMeasurement& m) const {
  const std::vector<Eigen::Vector3d> vq = QuadVelocities(m);
  Eigen::Vector3d p = model_.payload_mass_kg * m.v_IP_I_mps;
  for (int j = 0; j < num_quads(); ++j) p += model_.quads[j].mass_kg * vq[j];
  return p;
}

Eigen::Vector3d UdeEstimatorLaw::AngularMomentum(const SlungLoadMeasurement& m) const {
  const std::vector<Eigen::Vector3d> vq = QuadVelocities(m);
  const Eigen::Matrix3d R_PI = m.R_IP.transpose();
  Eigen::Vector3d h = model_.payload_inertia_P_kgm2 * m.w_IP_P_radps;
  for (int j = 0; j < num_quads(); ++j) {
    h += model_.quads[j].mass_kg * model_.quads[j].anchor_P_m.cross(R_PI * vq[j]);
  }
  return h;
}

Eigen::VectorXd UdeEstimatorLaw::Initialize(const SlungLoadMeasurement& m) const {
  const int n = num_quads();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(state_size());
  z.segment<3>(0) = -gains_.lambda_T_per_s * LinearMomentum(m);
  z.segment<3>(3) = -gains_.lambda_R_per_s * AngularMomentum(m);
  if (!use_imu_) {
    const std::vector<Eigen::Vector3d> vq = QuadVelocities(m);
    for (int j = 0; j < n; ++j) {
      const CableKinematics c(m.cable_tip_I_m[j], m.cable_tip_velocity_I_mps[j],
                              model_.quads[j].cable_length_m);
      z.segment<3>(6 + 3 * j) = -gains_.kappa_per_s * c.P_perp() * model_.quads[j].mass_kg * vq[j];
    }
  }
  return z;
}

UdeEstimates UdeEstimatorLaw::Estimate(const Eigen::VectorXd& z,
                                       const SlungLoadMeasurement& m) const {
  const int n = num_quads();
  UdeEstimates e;
  const std::vector<Eigen::Vector3d> vq = QuadVelocities(m);
  for (int j = 0; j < n; ++j) {
    const CableKinematics c(m.cable_tip_I_m[j], m.cable_tip_velocity_I_mps[j],
                            model_.quads[j].cable_length_m);
    Eigen::Vector3d delta_j = z.segment<3>(6 + 3 * j);
    if (!use_imu_) delta_j += gains_.kappa_per_s * c.P_perp() * model_.quads[j].mass_kg * vq[j];
    e.delta_perp_I_N.push_back(c.P_perp() * delta_j);
  }
  e.delta_T_I_N = z.segment<3>(0) + gains_.lambda_T_per_s * LinearMomentum(m);
  e.delta_R_P_Nm = z.segment<3>(3) + gains_.lambda_R_per_s * AngularMomentum(m);
  return e;
}

Eigen::VectorXd UdeEstimatorLaw::Step(const Eigen::VectorXd& z, const SlungLoadMeasurement& m,
                                      const std::vector<Eigen::Vector3d>& f_L,
                                      const std::vector<Eigen::Matrix3d>& R_Ij,
                                      const std::vector<Eigen::Vector3d>& a_s) const {
  const int n = num_quads();
  const double Ts = period_s_;
  const double kappa = gains_.kappa_per_s;
  const Eigen::Vector3d g_I(0.0, 0.0, model_.gravity_mps2);
  const Eigen::Matrix3d R_PI = m.R_IP.transpose();
  const Eigen::Vector3d& w = m.w_IP_P_radps;
  const std::vector<Eigen::Vector3d> vq = QuadVelocities(m);
  const UdeEstimates e = Estimate(z, m);

  Eigen::VectorXd next = z;
  double total_mass = model_.payload_mass_kg;
  Eigen::Vector3d sum_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d k = w.cross(model_.payload_inertia_P_kgm2 * w);
  for (int j = 0; j < n; ++j) {
    const auto& q = model_.quads[j];
    const CableKinematics c(m.cable_tip_I_m[j], m.cable_tip_velocity_I_mps[j], q.cable_length_m);
    const Eigen::Vector3d zj = z.segment<3>(6 + 3 * j);
    if (use_imu_) {
      next.segment<3>(6 + 3 * j) =
          zj + Ts * kappa * c.P_perp() * (q.mass_kg * R_Ij[j] * a_s[j] - f_L[j] - zj);
    } else {
      const Eigen::Vector3d delta_j = zj + kappa * c.P_perp() * q.mass_kg * vq[j];
      next.segment<3>(6 + 3 * j) =
          zj - Ts * kappa *
                   (c.P_perp() * (f_L[j] + q.mass_kg * g_I + delta_j) +
                    c.P_perp_dot() * q.mass_kg * vq[j]);
    }
    total_mass += q.mass_kg;
    sum_force += f_L[j] + e.delta_perp_I_N[j];
    sum_moment += q.anchor_P_m.cross(R_PI * (q.mass_kg * g_I + f_L[j] + e.delta_perp_I_N[j]));
    k += q.mass_kg * q.anchor_P_m.cross(w.cross(R_PI * vq[j]));
  }
  next.segment<3>(0) =
      z.segment<3>(0) -
      Ts * gains_.lambda_T_per_s * (e.delta_T_I_N + total_mass * g_I + sum_force);
  next.segment<3>(3) =
      z.segment<3>(3) + Ts * gains_.lambda_R_per_s * (k - e.delta_R_P_Nm - sum_moment);
  return next;
}

}  // namespace slung::estimation
