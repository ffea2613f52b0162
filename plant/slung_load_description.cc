#include "slung_load_description.h"
#include "text_format.h"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

namespace slung::plant {

namespace {
void CheckInertia(const std::string& field, const Eigen::Matrix3d& J,
                  std::vector<std::string>* problems) {
  if (!J.allFinite()) {
    problems->push_back(field + " has a non-finite entry; give finite kg*m^2 values");
    return;
  }
  if ((J - J.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + J.cwiseAbs().maxCoeff())) {
    problems->push_back(field + " is not symmetric; give a symmetric inertia matrix");
    return;
  }
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues();
  if (e.minCoeff() <= 0.0) {
    problems->push_back(field + " has principal moments " + FormatVector(e) +
                        " kg*m^2; all must be > 0 (positive definite)");
    return;
  }
  // Rigid bodies satisfy I_a + I_b >= I_c for every permutation of the principal moments.
  const double slack = 1e-12 * e.maxCoeff();
  if (e(0) + e(1) < e(2) - slack) {
    problems->push_back(field + " has principal moments " + FormatVector(e) +
                        " kg*m^2 that violate the triangle inequality (" + FormatNumber(e(0)) + " + " +
                        FormatNumber(e(1)) + " < " + FormatNumber(e(2)) +
                        "); no rigid body has this inertia. Table 1's diag(0.1, 0.1, 0.3) is "
                        "such a case: use diag(0.1, 0.1, 0.2)");
  }
}
}  // namespace

std::vector<std::string> SlungLoadDescription::Validate() const {
  std::vector<std::string> problems = schema::CheckFields(*this);
  CheckInertia("payload.inertia_kgm2", payload_inertia_P_kgm2, &problems);
  if (quads.empty()) problems.push_back("quadrotors: none given; give at least one [[quadrotor]]");
  for (int j = 0; j < num_quads(); ++j) {
    const std::string q = "quadrotor[" + std::to_string(j + 1) + "].";
    CheckInertia(q + "inertia_kgm2", quads[j].inertia_B_kgm2, &problems);
    if (!quads[j].anchor_P_m.allFinite()) {
      problems.push_back(q + "anchor_m = " + FormatVector(quads[j].anchor_P_m) + " is not finite");
    }
    if (!quads[j].attachment_B_m.allFinite()) {
      problems.push_back(q + "attachment_m = " + FormatVector(quads[j].attachment_B_m) + " is not finite");
    }
  }
  if (cable_model == CableModel::kElastic) {
    for (const std::string& p :
         {schema::CheckProblem("cable.stiffness_N_per_m", cable_stiffness_N_per_m, "N/m", schema::Positive()),
          schema::CheckProblem("cable.damping_Ns_per_m", cable_damping_Ns_per_m, "N*s/m", schema::NonNegative())}) {
      if (!p.empty()) problems.push_back(p);
    }
  }
  return problems;
}

SlungLoadDescription Table1Description() {
  SlungLoadDescription d;
  const Eigen::Vector3d anchors[3] = {{1.085, 0.0, 0.0}, {-0.5425, -0.9396, 0.0},
                                      {-0.5425, 0.9396, 0.0}};
  for (const auto& t : anchors) {
    QuadrotorDescription q;
    q.anchor_P_m = t;
    d.quads.push_back(q);
  }
  return d;
}

SlungLoadState SlungLoadState::AtRest(int n) {
  SlungLoadState s;
  s.cable_tip_I_m.assign(n, Eigen::Vector2d::Zero());
  s.cable_tip_velocity_I_mps.assign(n, Eigen::Vector2d::Zero());
  s.q_Ij.assign(n, Eigen::Quaterniond::Identity());
  s.w_Ij_B_radps.assign(n, Eigen::Vector3d::Zero());
  return s;
}

SlungLoadInput SlungLoadInput::Zero(int n) {
  SlungLoadInput in;
  in.thrust_N.assign(n, 0.0);
  in.torque_B_Nm.assign(n, Eigen::Vector3d::Zero());
  in.quad_disturbance_force_I_N.assign(n, Eigen::Vector3d::Zero());
  return in;
}

}  // namespace slung::plant
