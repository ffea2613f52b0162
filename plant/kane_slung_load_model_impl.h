#pragma once

// Private to the Kane model's .cc files (not installed): the packed inputs
// and the per-context workspace of KaneSlungLoadModel.

#include <vector>

#include <Eigen/Core>

#include "arrowhead_solve.h"
#include "kane_slung_load_model.h"

namespace slung::plant {

struct KaneSlungLoadModel::PackedInput {
  explicit PackedInput(int n) : thrust_N(n), torque_B_Nm(3 * n), quad_force_I_N(3 * n) {}
  Eigen::VectorXd thrust_N;        // f_j
  Eigen::VectorXd torque_B_Nm;     // τ_j, 3 per quad
  Eigen::Vector3d payload_force_I_N = Eigen::Vector3d::Zero();   // Δ_t
  Eigen::Vector3d payload_torque_P_Nm = Eigen::Vector3d::Zero(); // Δ_r
  Eigen::VectorXd quad_force_I_N;  // Δ_j, 3 per quad
};

struct KaneSlungLoadModel::Workspace {
  struct Quad {
    Eigen::Vector3d L_I;                 // cable vector L_j
    double s = 0.0;                      // s_j = −L_j,z
    Eigen::Matrix<double, 3, 2> B;       // B_j
    Eigen::Matrix3d Rtx;                 // R_IP t_j^×
    Eigen::Vector3d a_c_I;               // a_c,j
    Eigen::Vector3d F_I;                 // m_j g_I + f_L,j + Δ_j
  };
  explicit Workspace(int n)
      : quad(n),
        M(n),
        h(6 + 2 * n),
        Q(6 + 2 * n),
        udot(6 + 2 * n),
        a_q_I(n),
        alpha_q_B(n),
        lambda(n),
        input(n),
        results_input(n) {}
  Eigen::Matrix3d R_IP;
  Eigen::Vector3d w_P;
  std::vector<Quad> quad;
  ArrowheadMatrix M;  // blocks of the mass matrix
  Eigen::VectorXd h, Q, udot;
  std::vector<Eigen::Vector3d> a_q_I;      // v̇_qj
  std::vector<Eigen::Vector3d> alpha_q_B;  // ω̇_j
  std::vector<double> lambda;              // λ_j, 1/s² (force λ_j L_j)
  PackedInput input;
  // The (x, input) of the results above. The monitors and the integrator's
  // first stage after an event evaluate the same point: compute it once.
  bool results_valid = false;
  Eigen::VectorXd results_x;
  PackedInput results_input;
};

}  // namespace slung::plant
