// The re-tension impulse of SimbodyTreePlant in joint coordinates, and placing
// a quadrotor on a slack cable; the witnesses that call them are SimbodyPlantBase's.

#include <Eigen/Cholesky>

#include <vector>

#include "simbody_tree_impl.h"

namespace slung::plant {

using simbody_internal::ToEigen;

void SimbodyTreePlant::DoHandleTaut(Context* context, int j) const {
  const Impl& m = *impl_;
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  // The root finder stops within its tolerance of ρ_j = l_j: put the cable on length.
  x(m.rho_q[j]) = m.lengths_m[j];
  // M(q), from the state before the lock changes (M depends on q only).
  SimTK::State& st = Prepare(*context, nullptr).state;
  m.system.realize(st, SimTK::Stage::Position);
  SimTK::Matrix M_simbody;
  m.matter.calcM(st, M_simbody);
  Eigen::MatrixXd M(m.nu, m.nu);
  for (int r = 0; r < m.nu; ++r) {
    for (int c = 0; c < m.nu; ++c) M(r, c) = M_simbody(r, c);
  }
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 1.0;
  // Perfectly inelastic re-tension: Δu = M⁻¹Sᵀλ with (SM⁻¹Sᵀ)λ = −S u, S the
  // slider speeds of every taut cable.
  std::vector<int> taut;
  for (int k = 0; k < num_quads(); ++k) {
    if (context->get_discrete_state(kCableModeGroup)(k) > 0.5) taut.push_back(m.rho_u[k]);
  }
  const int s = static_cast<int>(taut.size());
  Eigen::MatrixXd St = Eigen::MatrixXd::Zero(m.nu, s);
  Eigen::VectorXd Su(s);
  for (int i = 0; i < s; ++i) {
    St(taut[i], i) = 1.0;
    Su(i) = x(m.nq + taut[i]);
  }
  const Eigen::LDLT<Eigen::MatrixXd> M_ldlt(M);
  const Eigen::MatrixXd Minv_St = M_ldlt.solve(St);
  const Eigen::MatrixXd S_Minv_St = St.transpose() * Minv_St;
  const Eigen::VectorXd lambda = S_Minv_St.ldlt().solve(-Su);
  x.segment(m.nq, m.nu) += Minv_St * lambda;
  for (int i = 0; i < s; ++i) x(m.nq + taut[i]) = 0.0;  // exactly, as the lock prescribes
}

void SimbodyTreePlant::DoPlaceQuadrotorWithSlackCable(Context* context, int j,
                                                      const Eigen::Vector3d& p_IJ_I_m,
                                                      const Eigen::Vector3d& v_IJ_I_mps) const {
  const Impl& m = *impl_;
  Scratch& scratch = Prepare(*context, nullptr);
  SimTK::State& st = scratch.state;
  m.system.realize(st, SimTK::Stage::Velocity);
  const Eigen::Matrix3d R_Ij = ToEigen(m.rotors[j].getBodyRotation(st));
  const Eigen::Vector3d w_Ij_I = ToEigen(m.rotors[j].getBodyAngularVelocity(st));
  const Eigen::Vector3d L_I =
      p_IJ_I_m - ToEigen(m.payload.findStationLocationInGround(st, m.anchors_P[j]));
  const Eigen::Vector3d Ldot_I =
      v_IJ_I_mps - ToEigen(m.payload.findStationVelocityInGround(st, m.anchors_P[j]));
  CheckSlackSpan(j, L_I.norm());
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  Scratch& unlocked = Prepare(*context, nullptr);
  SetCable(&unlocked, j, L_I, Ldot_I, R_Ij, w_Ij_I, /*taut=*/false);
  WriteBack(unlocked, context);
}

}  // namespace slung::plant
