// The equation functions of Theorem 1: Eq. (11), (13), (21), (26), (51)-(57),
// (A15), (A18). The report that strings them together is theorem1_report.cc.
#include "stability/theorem1.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "so3.h"

namespace slung::control::stability {

void Theorem1Inputs::SetGains(const PathFollowingGains& g, int axis) {
  K0 = g.K0_Nspm(axis);
  k_L = g.k_L_per_s;
  k_v = g.k_v_per_s(axis);
  k_p = g.k_p_per_s;
  k_r1 = g.k_r1;
  k_Omega = g.k_Omega;
  k_r = g.k_r_per_s(axis);
  k_r2 = g.k_r2;
  lambda_1 = g.lambda_1_per_s;
  lambda_2 = g.lambda_2_per_s;
}

using math::Skew;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double Condition::Margin() const {
  if (std::isnan(value) || std::isnan(required)) return -kInf;
  switch (relation) {
    case Relation::kGreater:
    case Relation::kGreaterEqual: return value - required;
    case Relation::kLess:
    case Relation::kLessEqual: return required - value;
    case Relation::kEqual: return tolerance - std::abs(value - required);
  }
  return -kInf;
}

bool Theorem1Report::AllHold() const {
  return std::all_of(conditions.begin(), conditions.end(), [](const Condition& c) { return c.holds; });
}

Condition MakeCondition(std::string name, double value, Condition::Relation relation,
                        double required, double tolerance) {
  Condition c;
  c.name = std::move(name);
  c.value = value;
  c.relation = relation;
  c.required = required;
  c.tolerance = tolerance;
  switch (relation) {
    case Condition::Relation::kGreater: c.holds = value > required; break;
    case Condition::Relation::kGreaterEqual: c.holds = value >= required; break;
    case Condition::Relation::kLessEqual: c.holds = value <= required; break;
    case Condition::Relation::kLess: c.holds = value < required; break;
    case Condition::Relation::kEqual: c.holds = std::abs(value - required) <= tolerance; break;
  }
  return c;  // comparisons with NaN are false, so NaN never holds.
}

std::string RelationText(Condition::Relation relation) {
  switch (relation) {
    case Condition::Relation::kGreater: return ">";
    case Condition::Relation::kGreaterEqual: return ">=";
    case Condition::Relation::kLessEqual: return "<=";
    case Condition::Relation::kLess: return "<";
    case Condition::Relation::kEqual: return "=";
  }
  return "?";
}

Eigen::Matrix3d CalcD(const std::vector<Eigen::Vector3d>& t, const std::vector<double>& a) {
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < t.size() && j < a.size(); ++j) D += a[j] * Skew(t[j]) * Skew(t[j]);
  return D;
}

Eigen::Matrix3d CalcE(const Eigen::Vector3d& t, const Eigen::Matrix3d& D) {
  return Skew(t) * D.inverse();
}

double ThetaMax(double delta_r) { return std::acos(1.0 / delta_r); }

double CalcCr(double theta_max_rad, double theta_d_rad) {
  return std::tan(0.5 * (theta_max_rad + theta_d_rad));
}

double CalcGamma(double C_r) { return std::sqrt(1.0 + C_r * C_r); }

double SpectralNorm(const Eigen::MatrixXd& M) {
  if (!M.allFinite()) return kNaN;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()(0);
}

double MinEigenvalue(const Eigen::MatrixXd& S) {
  if (!S.allFinite()) return kNaN;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

double CalcSigma(const Eigen::Matrix3d& E_j, const Eigen::Matrix3d& J_p) {
  // J_p^½: the symmetric square root from the eigen-decomposition.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J_p);
  const Eigen::Matrix3d J_half = es.operatorSqrt();
  return SpectralNorm(E_j * J_half);
}

double CalcGr(double f_d_norm_N, double theta_d_rad, double C_r, double l_m, double a_j) {
  return f_d_norm_N * (std::cos(theta_d_rad) - C_r * std::sin(theta_d_rad)) / (l_m * a_j);
}

Eq26Sides CalcEq26(double f_d_norm_N, double a_j, double l_m, double m_p_kg, double sigma_j,
                   double lambda_1, double k_r1, double k_F1, double lambda_2, double k_r2,
                   double k_F2) {
  Eq26Sides s;
  s.lhs = f_d_norm_N / (2.0 * a_j * l_m);
  const double Xi_1 = lambda_1 + k_r1 * k_F1;
  const double Xi_2 = lambda_2 + k_r2 * k_F2;
  s.rhs = std::max(Xi_1 * Xi_1 * m_p_kg / k_F1, Xi_2 * Xi_2 * sigma_j * sigma_j / k_F2);
  // (λ + k_r k)²/k is minimised at k = λ/k_r, where it is 4 λ k_r; the two
  // terms have independent k_F, so the minimum of the max is the max of minima.
  s.k_F1_star = lambda_1 / k_r1;
  s.k_F2_star = lambda_2 / k_r2;
  s.rhs_min_1 = 4.0 * lambda_1 * k_r1 * m_p_kg;
  s.rhs_min_2 = 4.0 * lambda_2 * k_r2 * sigma_j * sigma_j;
  s.rhs_min = std::max(s.rhs_min_1, s.rhs_min_2);
  return s;
}

InertiaNorms CalcInertiaNorms(const Eigen::Matrix3d& J_p) {
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J_p).eigenvalues();
  return InertiaNorms{ev.maxCoeff(), std::sqrt(ev.maxCoeff()), 1.0 / std::sqrt(ev.minCoeff())};
}

Eigen::Matrix4d CalcHP(const Theorem1Inputs& in) {
  const double kp = in.k_p, kv = in.k_v;
  Eigen::Matrix4d H;
  H << kp, 0.0, -(kv + kp) / 2, -kp / 2,
       0.0, kp * kv * kv, -kp * kv / 2, -kp * kv / 2,
       -(kv + kp) / 2, -kp * kv / 2, in.k_r1, 0.0,
       -kp / 2, -kp * kv / 2, 0.0, in.lambda_1 * in.k_F1;
  return in.payload_mass_kg * H;
}

Eigen::Matrix4d CalcHA(const Theorem1Inputs& in, const InertiaNorms& J, const PerQuad& q) {
  const double kO = in.k_Omega, kr = in.k_r, dw = in.delta_omega_radps;
  const double Xi_2 = in.lambda_2 + in.k_r2 * in.k_F2;
  const double h12 = -kr * dw * J.J / 2;
  const double h13 = -(kO * J.J_minus_half + kr * J.J_half) / 2;
  const double h14 = -(kO * J.J_minus_half + J.J_minus_half * J.J * dw + Xi_2 * q.sigma * q.delta_R * q.l_m) / 2;
  const double h23 = -kO * kr * J.J_minus_half / 2;
  Eigen::Matrix4d H;
  H << kO, h12, h13, h14,
       h12, kr * kO * kO, h23, h23,
       h13, h23, in.k_r2, 0.0,
       h14, h23, 0.0, in.lambda_2 * in.k_F2;
  return H;
}

Eigen::Vector4d CalcHrP(const Theorem1Inputs& in, const PerQuad& q) {
  const double Xi_1 = in.lambda_1 + in.k_r1 * in.k_F1;
  const double mp = in.payload_mass_kg;
  return Eigen::Vector4d(0.0, 0.0, -mp * q.gamma * Xi_1 * in.k_r1 / 2,
                         -mp * Xi_1 * (in.lambda_1 * q.gamma + in.delta_r * in.k_L) / 2);
}

Eigen::Vector4d CalcHrA(const Theorem1Inputs& in, const PerQuad& q) {
  const double Xi_2 = in.lambda_2 + in.k_r2 * in.k_F2;
  return Eigen::Vector4d(-q.gamma * q.E_delta_R_max / 2, 0.0, -q.gamma * Xi_2 * q.sigma * in.k_r2 / 2,
                         -Xi_2 * q.sigma *
                             (in.delta_r * in.k_L + q.gamma * in.lambda_2 + in.delta_omega_radps * q.gamma) / 2);
}

Eigen::Matrix4d CalcHPA(const Theorem1Inputs& in, const PerQuad& q) {
  const double Xi_1 = in.lambda_1 + in.k_r1 * in.k_F1;
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  H(3, 0) = -in.payload_mass_kg * Xi_1 * q.delta_R * q.l_m / 2;
  return H;
}

Eigen::Vector4d CalcHPhiA(const Theorem1Inputs& in, const PerQuad& q) {
  return Eigen::Vector4d(-q.m_kg * in.k_L * q.l_m * in.delta_r * q.delta_R / (2 * q.a), 0.0, 0.0, 0.0);
}

Eigen::MatrixXd CalcHK(const Theorem1Inputs& in, const InertiaNorms& J, const PerQuad& q) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(10, 10);
  H.block<4, 4>(0, 0) = CalcHP(in);
  H.block<4, 4>(0, 4) = CalcHPA(in, q);
  H.block<4, 1>(0, 8) = CalcHrP(in, q);
  H.block<4, 4>(4, 4) = CalcHA(in, J, q);
  H.block<4, 1>(4, 8) = CalcHrA(in, q);
  H.block<4, 1>(4, 9) = CalcHPhiA(in, q);
  H(8, 8) = in.k_L * q.G_r;
  H(9, 9) = in.K0 / q.a;
  // The lower triangle is the transpose (the paper's ⋆).
  H.triangularView<Eigen::StrictlyLower>() = H.transpose().triangularView<Eigen::StrictlyLower>();
  return H;
}

double CalcK0Min(const Eigen::MatrixXd& H_K, double a_j) {
  const Eigen::MatrixXd A = H_K.topLeftCorner(9, 9);
  const Eigen::VectorXd b = H_K.col(9).head(9);
  if (!A.allFinite() || !b.allFinite()) return kInf;
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success || !(MinEigenvalue(A) > 0.0)) return kInf;
  return a_j * b.dot(llt.solve(b));
}

double CalcBetaBound(double sin_theta_eq, double epsilon, double m_p_kg, double g_mps2) {
  return (1.0 + sin_theta_eq) / ((1.0 - epsilon) * m_p_kg * g_mps2);
}

double CalcHDelta(const Theorem1Inputs& in, const PerQuad& q, double beta_j, double alpha_1,
                  double alpha_2, const Eigen::Matrix3d& E_j, const Eigen::Vector3d& t_j) {
  const double mj = q.m_kg, aj = q.a, mp = in.payload_mass_kg, K0 = in.K0;
  const Eigen::Matrix3d EJ = E_j * in.payload_inertia_kgm2;
  const double eps1 = std::abs(mj * in.lambda_1 - K0 + aj * mp * in.lambda_1) / in.lambda_1;
  const double eps2 = mj + aj * mp;
  const double eps3 = (SpectralNorm(mj * in.lambda_2 * Skew(t_j) - K0 * Skew(t_j) - aj * in.lambda_2 * EJ) +
                       mj * t_j.norm() * in.delta_omega_radps) /
                      in.lambda_2;
  const double eps4 = SpectralNorm(mj * Skew(t_j) - aj * EJ);
  return q.l_m * in.k_L * in.delta_r *
         (in.k_r1 * (eps1 + eps2) * alpha_1 + in.k_r2 * (eps3 + eps4) * alpha_2 +
          beta_j * (K0 + mj * in.delta_r * in.delta_v_per_s));
}

Eigen::RowVector3d CalcHdelta(double h_delta, double a_j, double E_0) {
  return -0.5 * Eigen::RowVector3d(h_delta / a_j + 1.0, E_0 * (h_delta / a_j + 1.0), 1.0 / a_j);
}

Eigen::Matrix3d CalcHDeltaBlock(const Theorem1Inputs& in) {
  return Eigen::Vector3d(in.lambda_T * in.c_T / 2, in.lambda_R * in.c_R / 2, in.kappa * in.c_j).asDiagonal();
}

Eigen::MatrixXd CalcEq57Block(const Eigen::MatrixXd& H_K, const Eigen::RowVector3d& H_delta,
                              const Eigen::Matrix3d& H_Delta) {
  // H_K,Δ = [0_{9×3}; H_δ,j]: only the ‖Φ_j‖ row couples to the estimation errors.
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(13, 13);
  B.topLeftCorner(10, 10) = H_K;
  B.block<1, 3>(9, 10) = H_delta;
  B.block<3, 1>(10, 9) = H_delta.transpose();
  B.bottomRightCorner(3, 3) = H_Delta;
  return B;
}

DisturbanceBounds CalcDisturbanceBounds(const Theorem1Inputs& in, const Eigen::Matrix3d& E_j,
                                        double a_j) {
  DisturbanceBounds d;
  const double E_norm = SpectralNorm(E_j);
  const Eigen::Vector3d b0 = in.delta_T_N + E_j * in.delta_R_Nm;
  const Eigen::Vector3d w = in.payload_mass_kg * in.gravity_mps2 * Eigen::Vector3d::UnitZ() + b0;
  const double rho = in.delta_T_bound_N + E_norm * in.delta_R_bound_Nm;
  const double w_norm = w.norm();
  d.f_d_nominal_N = a_j * w_norm;
  d.f_d_min_N = a_j * std::max(0.0, w_norm - rho);
  d.E_delta_R_max = (E_j * in.delta_R_Nm).norm() + E_norm * in.delta_R_bound_Nm;
  d.b_max_N = b0.norm() + rho;
  if (rho < w_norm) {
    const double theta_c = std::acos(std::clamp(w.z() / w_norm, -1.0, 1.0));
    d.theta_eq_max_rad = theta_c + std::asin(rho / w_norm);
    d.delta_R_j = d.E_delta_R_max / (w_norm - rho);
  } else {
    d.theta_eq_max_rad = M_PI;
    d.delta_R_j = kInf;
  }
  return d;
}

}  // namespace slung::control::stability
