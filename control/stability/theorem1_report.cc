// EvaluateTheorem1: every condition of Theorem 1 for one set of inputs (the
// equations themselves are in theorem1.cc; the spec is theorem1.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "stability/theorem1.h"

namespace slung::control::stability {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kEq11Tolerance = 1e-9;  // as ControlConfiguration::kTolerance
using Rel = Condition::Relation;

std::string J(const char* prefix, int j, const char* suffix = "") {
  return std::string(prefix) + std::to_string(j + 1) + suffix;
}

// The per-j conditions, NaN-valued: used when D is singular, so that the
// report always has the same rows.
void AddUnevaluated(int n, Theorem1Report* r) {
  for (int j = 0; j < n; ++j) {
    r->conditions.push_back(MakeCondition(J("Remark 1 j = ", j, ": equilibrium cable angle (deg) <= theta_d"), kNaN, Rel::kLessEqual, kNaN));
    r->conditions.push_back(MakeCondition(J("Eq. (58) j = ", j, ": max |b_j| (N) <= eps m_p g"), kNaN, Rel::kLessEqual, kNaN));
    r->conditions.push_back(MakeCondition(J("Eq. (21) G_r,j > 0 j = ", j), kNaN, Rel::kGreater, 0.0));
    r->conditions.push_back(MakeCondition(J("Eq. (26) j = ", j), kNaN, Rel::kGreater, kNaN));
    r->conditions.push_back(MakeCondition(J("Eq. (26) j = ", j, ", right side minimised over k_F"), kNaN, Rel::kGreater, kNaN));
    r->conditions.push_back(MakeCondition(J("H_K,j > 0 (Eq. 57) j = ", j), kNaN, Rel::kGreater, 0.0));
    r->conditions.push_back(MakeCondition(J("Eq. (57) block > 0 j = ", j), kNaN, Rel::kGreater, 0.0));
  }
  r->conditions.push_back(MakeCondition("Eq. (58) eps_phi < (K_0 - min K_0)/2", kNaN, Rel::kLess, kNaN));
}

// What the rows of quad j need from the whole configuration.
struct PerQuadContext {
  const Eigen::Matrix3d& E;
  const DisturbanceBounds& dist;
  double beta, alpha_1, alpha_2, E_0, delta_R, gamma, C_r;
  const InertiaNorms& Jn;
  const Eigen::Matrix3d& H_Delta;
};

// Appends quad j's conditions and quantities; returns its min K_0.
double AddQuadRows(const Theorem1Inputs& in, const PerQuadContext& c, int j, Theorem1Report* out) {
  Theorem1Report& r = *out;
  const auto& dist = c.dist;
  const double mp = in.payload_mass_kg, g = in.gravity_mps2;
  PerQuad q;
  q.a = in.weights[j];
  q.m_kg = in.quad_mass_kg[j];
  q.l_m = in.cable_length_m[j];
  q.sigma = CalcSigma(c.E, in.payload_inertia_kgm2);
  q.gamma = c.gamma;
  q.G_r = CalcGr(dist.f_d_min_N, in.theta_d_rad(), c.C_r, q.l_m, q.a);
  q.E_delta_R_max = dist.E_delta_R_max;
  q.delta_R = c.delta_R;
  q.h_delta = CalcHDelta(in, q, c.beta, c.alpha_1, c.alpha_2, c.E, in.anchors_P_m[j]);

  r.conditions.push_back(MakeCondition(J("Remark 1 j = ", j, ": equilibrium cable angle (deg) <= theta_d"),
                                       dist.theta_eq_max_rad * kRadToDeg, Rel::kLessEqual,
                                       in.theta_d_rad() * kRadToDeg));
  r.conditions.push_back(MakeCondition(J("Eq. (58) j = ", j, ": max |b_j| (N) <= eps m_p g"), dist.b_max_N,
                                       Rel::kLessEqual, in.epsilon * mp * g));
  r.conditions.push_back(MakeCondition(J("Eq. (21) G_r,j > 0 j = ", j), q.G_r, Rel::kGreater, 0.0));
  const Eq26Sides s = CalcEq26(dist.f_d_min_N, q.a, q.l_m, mp, q.sigma, in.lambda_1, in.k_r1, in.k_F1,
                               in.lambda_2, in.k_r2, in.k_F2);
  r.conditions.push_back(MakeCondition(J("Eq. (26) j = ", j), s.lhs, Rel::kGreater, s.rhs));
  r.conditions.push_back(MakeCondition(J("Eq. (26) j = ", j, ", right side minimised over k_F"), s.lhs,
                                       Rel::kGreater, s.rhs_min));
  const Eigen::MatrixXd H_K = CalcHK(in, c.Jn, q);
  r.conditions.push_back(MakeCondition(J("H_K,j > 0 (Eq. 57) j = ", j), MinEigenvalue(H_K), Rel::kGreater, 0.0));
  const Eigen::MatrixXd block = CalcEq57Block(H_K, CalcHdelta(q.h_delta, q.a, c.E_0), c.H_Delta);
  r.conditions.push_back(MakeCondition(J("Eq. (57) block > 0 j = ", j), MinEigenvalue(block), Rel::kGreater, 0.0));

  r.quantities.push_back({J("|f_d,j| min over the set j = ", j), dist.f_d_min_N, "N"});
  r.quantities.push_back({J("sigma_j (Eq. 21) j = ", j), q.sigma, "kg^0.5"});
  r.quantities.push_back({J("G_r,j (Eq. 21) j = ", j), q.G_r, "N/m"});
  r.quantities.push_back({J("h_delta,j (Eq. A18) j = ", j), q.h_delta, ""});
  r.quantities.push_back({J("min eig H_A (Eq. 53) j = ", j), MinEigenvalue(CalcHA(in, c.Jn, q)), ""});
  r.quantities.push_back({J("Eq. (26) k_F1 minimising j = ", j), s.k_F1_star, ""});
  r.quantities.push_back({J("Eq. (26) k_F2 minimising j = ", j), s.k_F2_star, ""});
  r.quantities.push_back({J("Eq. (26) min 4 lambda_1 k_r1 m_p j = ", j), s.rhs_min_1, "N/m"});
  r.quantities.push_back({J("Eq. (26) min 4 lambda_2 k_r2 sigma_j^2 j = ", j), s.rhs_min_2, "N/m"});
  r.quantities.push_back({J("Eq. (58) max |r_j| j = ", j), q.l_m * std::sqrt(1.0 - 1.0 / (in.delta_r * in.delta_r)), "m"});
  r.quantities.push_back({J("Eq. (58) max |v_j| j = ", j), q.l_m * in.delta_v_per_s, "m/s"});
  return CalcK0Min(H_K, q.a);
}

}  // namespace

std::vector<Condition> Eq11Conditions(const std::vector<Eigen::Vector3d>& t,
                                      const std::vector<double>& a) {
  std::vector<Condition> c;
  const int n = static_cast<int>(t.size());
  const bool sized = a.size() == t.size() && n > 0;
  c.push_back(MakeCondition("Eq. (11) N >= 3", n, Rel::kGreaterEqual, 3.0));
  double sum_a = kNaN, min_a = kNaN, centroid = kNaN, rank = kNaN, scale = 1.0;
  if (sized) {
    sum_a = 0.0;
    min_a = a[0];
    Eigen::Vector3d sum_at = Eigen::Vector3d::Zero();
    for (int j = 0; j < n; ++j) {
      sum_a += a[j];
      min_a = std::min(min_a, a[j]);
      sum_at += a[j] * t[j];
      scale = std::max(scale, t[j].norm());
    }
    centroid = sum_at.norm();
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(CalcD(t, a)).singularValues();
    rank = 0.0;
    for (int i = 0; i < 3; ++i) rank += (sv(0) > 0.0 && sv(i) > kEq11Tolerance * sv(0)) ? 1.0 : 0.0;
  }
  c.push_back(MakeCondition("Eq. (11) sum a_j = 1", sum_a, Rel::kEqual, 1.0, kEq11Tolerance));
  c.push_back(MakeCondition("Eq. (11) a_j > 0", min_a, Rel::kGreater, 0.0));
  c.push_back(MakeCondition("Eq. (11) sum a_j t_j = 0 (m)", centroid, Rel::kEqual, 0.0, kEq11Tolerance * scale));
  c.push_back(MakeCondition("Eq. (11) rank(D) = 3", rank, Rel::kEqual, 3.0));
  return c;
}

Theorem1Report EvaluateTheorem1(const Theorem1Inputs& in) {
  Theorem1Report r;
  const int n = static_cast<int>(in.anchors_P_m.size());
  r.conditions = Eq11Conditions(in.anchors_P_m, in.weights);
  const bool invertible = r.conditions.back().holds && static_cast<int>(in.quad_mass_kg.size()) == n &&
                          static_cast<int>(in.cable_length_m.size()) == n;

  const double mp = in.payload_mass_kg, g = in.gravity_mps2;
  const double theta_max = ThetaMax(in.delta_r);
  const double C_r = CalcCr(theta_max, in.theta_d_rad());
  const double gamma = CalcGamma(C_r);
  r.conditions.push_back(MakeCondition("Remark 1 theta_d (deg) <= theta_max", in.theta_d_rad() * kRadToDeg,
                                       Rel::kLessEqual, theta_max * kRadToDeg));
  r.quantities.push_back({"theta_max = arccos(1/delta_r) (Remark 1)", theta_max * kRadToDeg, "deg"});
  r.quantities.push_back({"C_r (Eq. 21)", C_r, ""});
  r.quantities.push_back({"gamma_j (Eq. 21)", gamma, ""});
  r.quantities.push_back({"Eq. (58) max |omega_p| = delta_omega", in.delta_omega_radps, "rad/s"});
  r.quantities.push_back({"Eq. (58) max |r_j|/l = sqrt(1 - 1/delta_r^2)",
                          std::sqrt(1.0 - 1.0 / (in.delta_r * in.delta_r)), ""});
  r.quantities.push_back({"Eq. (58) max |v_j|/l = delta_v", in.delta_v_per_s, "1/s"});
  r.quantities.push_back({"Eq. (58) max |b_hat_j| = eps m_p g", in.epsilon * mp * g, "N"});
  if (!invertible) {
    AddUnevaluated(n, &r);
    return r;
  }

  const Eigen::Matrix3d D = CalcD(in.anchors_P_m, in.weights);
  std::vector<Eigen::Matrix3d> E(n);
  std::vector<DisturbanceBounds> dist(n);
  double E_0 = 0.0, delta_R = 0.0;
  for (int j = 0; j < n; ++j) {
    E[j] = CalcE(in.anchors_P_m[j], D);
    E_0 = std::max(E_0, SpectralNorm(E[j]));
    dist[j] = CalcDisturbanceBounds(in, E[j], in.weights[j]);
    delta_R = std::max(delta_R, dist[j].delta_R_j);
  }
  // β_j, α_1, α_2 of Eq. (A15)-(A18).
  std::vector<double> beta(n);
  double alpha_1 = 0.0, alpha_2 = 0.0;
  for (int j = 0; j < n; ++j) {
    beta[j] = CalcBetaBound(std::sin(std::min(dist[j].theta_eq_max_rad, M_PI / 2)), in.epsilon, mp, g);
    alpha_1 += in.weights[j] * beta[j];
    alpha_2 += in.weights[j] * beta[j] * SpectralNorm(E[j].transpose());
  }
  const InertiaNorms Jn = CalcInertiaNorms(in.payload_inertia_kgm2);
  const Eigen::Matrix3d H_Delta = CalcHDeltaBlock(in);
  r.quantities.push_back({"E_0 = max |E_j| (Eq. 21)", E_0, "1/m"});
  r.quantities.push_back({"delta_R (Eq. 21, worst over the set)", delta_R, ""});
  r.quantities.push_back({"min eig H_P (Eq. 52)", MinEigenvalue(CalcHP(in)), ""});
  // A principal minor of H_P that no analysis constant enters: H_K,j ≻ 0
  // needs it > 0, i.e. k_r1 > (k_v + k_p)²/(4 k_p).
  r.quantities.push_back({"H_P minor on (e_v, R_1) = m_p^2 (k_p k_r1 - (k_v + k_p)^2/4)",
                          mp * mp * (in.k_p * in.k_r1 - (in.k_v + in.k_p) * (in.k_v + in.k_p) / 4), ""});

  double K0_min = 0.0;
  for (int j = 0; j < n; ++j) {
    const PerQuadContext ctx{E[j], dist[j], beta[j], alpha_1, alpha_2, E_0, delta_R, gamma, C_r, Jn, H_Delta};
    K0_min = std::max(K0_min, AddQuadRows(in, ctx, j, &r));
  }
  r.quantities.push_back({"min K_0 for H_K,j > 0 (all j)", K0_min, "N*s/m"});
  r.conditions.push_back(MakeCondition("Eq. (58) eps_phi < (K_0 - min K_0)/2", in.epsilon_phi, Rel::kLess,
                                       (in.K0 - K0_min) / 2));
  return r;
}

}  // namespace slung::control::stability
