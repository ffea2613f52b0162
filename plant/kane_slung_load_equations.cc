#include <cmath>
#include <cstring>
#include <stdexcept>

#include "cable_kinematics.h"
#include "kane_slung_load_model_impl.h"
#include "so3.h"

// The equations of KaneSlungLoadModel, the paper's Eq. (1)-(6)
// (docs/equations.md §2), one function per equation.

namespace slung::plant {

// =============================================================================
// Eq. (1)-(6) on the workspace
// =============================================================================

// Eq. (1): L_j = [r_j; −s_j], L̇_j = B_j v_j with B_j = [1₂; r_jᵀ/s_j] (erratum 1), and
// the quad velocities v_qj = W_j u (docs/equations.md §2).
void KaneSlungLoadModel::CalcKinematics(const Eigen::VectorXd& x, Workspace* ws) const {
  const int n = num_quads();
  ws->R_IP = math::RotationFromWxyz(x, payload_quaternion_index());
  ws->w_P = x.segment<3>(payload_angular_velocity_index());
  for (int j = 0; j < n; ++j) {
    const auto& d = description().quads[j];
    const double l = d.cable_length_m;
    const Eigen::Vector2d r = x.segment<2>(cable_tip_index(j));
    const Eigen::Vector2d v = x.segment<2>(cable_tip_velocity_index(j));
    const math::TautCable cable = math::CalcTautCable(r, l, j + 1);
    const double s2 = cable.s_squared_m2;
    Workspace::Quad& q = ws->quad[j];
    q.s = cable.s_m;
    q.L_I = cable.L_I_m;
    q.B.topRows<2>().setIdentity();
    q.B.row(2) = r.transpose() / q.s;
    q.Rtx = ws->R_IP * math::Skew(d.anchor_P_m);
    // Ḃ_j v_j = e3 (|v|² s² + (rᵀv)²)/s³.
    const double rv = r.dot(v);
    const double bdot_v = (v.squaredNorm() * s2 + rv * rv) / (s2 * q.s);
    q.a_c_I = ws->R_IP * ws->w_P.cross(ws->w_P.cross(d.anchor_P_m));
    q.a_c_I.z() += bdot_v;
  }
}

// Eq. (4): M = m_p W_pᵀW_p + blkdiag(0, J_p, 0) + Σ m_j W_jᵀW_j (erratum 2), kept as its
// arrowhead blocks: the payload block and one 2×2 block per cable.
void KaneSlungLoadModel::AssembleMassMatrix(Workspace* ws) const {
  const int n = num_quads();
  ArrowheadMatrix& M = ws->M;
  Eigen::Matrix<double, 6, 6>& A = M.A;
  const double m_p = description().payload_mass_kg;
  A.setZero();
  A.topLeftCorner<3, 3>().diagonal().setConstant(m_p);
  A.bottomRightCorner<3, 3>() = description().payload_inertia_P_kgm2;
  for (int j = 0; j < n; ++j) {
    const double m = description().quads[j].mass_kg;
    const Workspace::Quad& q = ws->quad[j];
    // m_j W_jᵀW_j, W_j = [1, −R t^×, B_j].
    A.topLeftCorner<3, 3>().diagonal().array() += m;
    A.topRightCorner<3, 3>() -= m * q.Rtx;
    A.bottomRightCorner<3, 3>().noalias() += m * q.Rtx.transpose() * q.Rtx;
    M.C[j].topRows<3>() = m * q.B;
    M.C[j].bottomRows<3>().noalias() = -m * q.Rtx.transpose() * q.B;
    M.D[j].noalias() = m * q.B.transpose() * q.B;
  }
  A.bottomLeftCorner<3, 3>() = A.topRightCorner<3, 3>().transpose();
}

// Eq. (5): h = C(x, u) u from a_c,j = R_IP ω_p×(ω_p×t_j) + Ḃ_j v_j (erratum 3).
void KaneSlungLoadModel::AssembleVelocityProducts(Workspace* ws) const {
  const int n = num_quads();
  Eigen::VectorXd& h = ws->h;
  const Eigen::Matrix3d& J_p = description().payload_inertia_P_kgm2;
  h.head<3>().setZero();
  h.segment<3>(3) = ws->w_P.cross(J_p * ws->w_P);
  for (int j = 0; j < n; ++j) {
    const double m = description().quads[j].mass_kg;
    const Workspace::Quad& q = ws->quad[j];
    h.head<3>() += m * q.a_c_I;
    h.segment<3>(3) -= m * q.Rtx.transpose() * q.a_c_I;
    h.segment<2>(6 + 2 * j) = m * q.B.transpose() * q.a_c_I;
  }
}

// Eq. (6): Q = G + F + Δ, the generalized forces of gravity, lift and disturbances
// (erratum 4: not printed; appendix A2).
void KaneSlungLoadModel::AssembleGeneralizedForces(const Eigen::VectorXd& x,
                                                   const PackedInput& in, Workspace* ws) const {
  const int n = num_quads();
  const Eigen::Vector3d g_I(0.0, 0.0, description().gravity_mps2);
  Eigen::VectorXd& Q = ws->Q;
  Q.head<3>() = description().payload_mass_kg * g_I + in.payload_force_I_N;
  Q.segment<3>(3) = in.payload_torque_P_Nm;
  for (int j = 0; j < n; ++j) {
    Workspace::Quad& q = ws->quad[j];
    const Eigen::Vector3d body_z_I = math::RotationFromWxyz(x, quad_quaternion_index(j)).col(2);
    q.F_I = description().quads[j].mass_kg * g_I - in.thrust_N(j) * body_z_I +
            in.quad_force_I_N.segment<3>(3 * j);
    Q.head<3>() += q.F_I;
    Q.segment<3>(3) -= q.Rtx.transpose() * q.F_I;
    Q.segment<2>(6 + 2 * j) = q.B.transpose() * q.F_I;
  }
}

namespace {
bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}
bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}
}  // namespace

// Eq. (2): M u̇ + h = Q for the payload and cables (u of Eq. (3)), and
// J_j ω̇_j + ω_j × J_j ω_j = τ_j for each quadrotor.
void KaneSlungLoadModel::CalcDynamics(const Eigen::VectorXd& x, const PackedInput& in,
                                      Workspace* ws) const {
  const int n = num_quads();
  const PackedInput& last = ws->results_input;
  if (ws->results_valid && SameBits(x, ws->results_x) && SameBits(in.thrust_N, last.thrust_N) &&
      SameBits(in.torque_B_Nm, last.torque_B_Nm) && SameBits(in.quad_force_I_N, last.quad_force_I_N) &&
      SameBits(in.payload_force_I_N, last.payload_force_I_N) &&
      SameBits(in.payload_torque_P_Nm, last.payload_torque_P_Nm)) {
    return;
  }
  ws->results_valid = false;
  CalcKinematics(x, ws);
  AssembleMassMatrix(ws);
  AssembleVelocityProducts(ws);
  AssembleGeneralizedForces(x, in, ws);
  ws->udot = ws->Q - ws->h;
  SolveArrowhead(ws->M, ws->udot);
  const Eigen::Vector3d a_p = ws->udot.head<3>();
  const Eigen::Vector3d alpha_p = ws->udot.segment<3>(3);
  for (int j = 0; j < n; ++j) {
    const auto& d = description().quads[j];
    const Workspace::Quad& q = ws->quad[j];
    ws->a_q_I[j] = a_p - q.Rtx * alpha_p + q.B * ws->udot.segment<2>(6 + 2 * j) + q.a_c_I;
    ws->lambda[j] =
        q.L_I.dot(q.F_I - d.mass_kg * ws->a_q_I[j]) / (d.cable_length_m * d.cable_length_m);
    const Eigen::Vector3d w = x.segment<3>(quad_angular_velocity_index(j));
    ws->alpha_q_B[j] = quad_inertia_inverse_[j] *
                       (in.torque_B_Nm.segment<3>(3 * j) - w.cross(d.inertia_B_kgm2 * w));
  }
  ws->results_x = x;
  ws->results_input = in;
  ws->results_valid = true;
}

// =============================================================================
// The terms of a SlungLoadState, for tests and comparisons
// =============================================================================

// Eq. (3): u = [v_p; ω_p; v_1; …; v_N], a contiguous block of the state.
Eigen::VectorXd KaneSlungLoadModel::CalcGeneralizedSpeeds(const SlungLoadState& state) const {
  return StateToVector(state).segment(payload_velocity_index(), num_generalized_speeds());
}

Eigen::MatrixXd KaneSlungLoadModel::CalcMassMatrix(const SlungLoadState& state) const {
  Workspace ws(num_quads());
  CalcKinematics(StateToVector(state), &ws);
  AssembleMassMatrix(&ws);
  return ws.M.ToDense();
}

Eigen::VectorXd KaneSlungLoadModel::CalcVelocityProducts(const SlungLoadState& state) const {
  Workspace ws(num_quads());
  CalcKinematics(StateToVector(state), &ws);
  AssembleVelocityProducts(&ws);
  return ws.h;
}

Eigen::VectorXd KaneSlungLoadModel::CalcGeneralizedForces(const SlungLoadState& state,
                                                          const SlungLoadInput& input) const {
  Workspace ws(num_quads());
  const Eigen::VectorXd x = StateToVector(state);
  CalcKinematics(x, &ws);
  Pack(input, &ws.input);
  AssembleGeneralizedForces(x, ws.input, &ws);
  return ws.Q;
}

}  // namespace slung::plant
