#include "stability/theorem1.h"

#include <cmath>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace slung::control::stability {
namespace {

// A small case whose matrices are computed here in closed form: three
// anchors on a circle of radius R in the payload plane at 0°, 120°, 240°,
// a_j = 1/3, J_p = J·1, no nominal disturbance, balls of radius ρ_T, ρ_R.
// Then D = diag(−R²/2, −R²/2, −R²), ‖E_j‖ = 2/R, σ_j = 2√J/R, and
// b_j ranges over a ball of radius ρ = ρ_T + 2ρ_R/R about 0.
constexpr double kR = 1.0, kJ = 0.4, kMp = 1.2, kMj = 1.5, kL = 0.5, kG = 9.81;

Theorem1Inputs HandCase() {
  Theorem1Inputs in;
  in.payload_mass_kg = kMp;
  in.payload_inertia_kgm2 = kJ * Eigen::Matrix3d::Identity();
  in.gravity_mps2 = kG;
  for (int j = 0; j < 3; ++j) {
    const double phi = 2.0 * M_PI * j / 3.0;
    in.anchors_P_m.push_back(kR * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0));
    in.weights.push_back(1.0 / 3.0);
    in.quad_mass_kg.push_back(kMj);
    in.cable_length_m.push_back(kL);
  }
  in.K0 = 0.05;
  in.k_L = 1.0;
  in.k_v = 0.01;
  in.k_p = 0.025;
  in.k_r1 = 0.15;
  in.k_Omega = 0.04;
  in.k_r = 0.01;
  in.k_r2 = 0.4;
  in.lambda_1 = 0.2;
  in.lambda_2 = 0.7;
  in.lambda_T = 1.0;
  in.lambda_R = 1.0;
  in.kappa = 2.0;
  in.k_F1 = 0.8;
  in.k_F2 = 1.25;
  in.c_T = in.c_R = in.c_j = 1e4;
  in.delta_r = 1.05;
  in.delta_v_per_s = 1.0;
  in.delta_omega_radps = 0.05;
  in.theta_d_deg = 2.0;
  in.epsilon = 0.5;
  in.epsilon_phi = 0.01;
  in.delta_T_bound_N = 0.1;
  in.delta_R_bound_Nm = 0.02;
  return in;
}

// The closed-form constants of the hand case.
struct Expected {
  double rho, f_d_min, E_dR, theta_eq, delta_R, theta_max, C_r, gamma, sigma, G_r, Xi_1, Xi_2, beta, h_delta;
};

Expected Closed(const Theorem1Inputs& in) {
  Expected e;
  const double a = 1.0 / 3.0, w = kMp * kG;
  e.rho = in.delta_T_bound_N + 2.0 / kR * in.delta_R_bound_Nm;
  e.f_d_min = a * (w - e.rho);
  e.E_dR = 2.0 / kR * in.delta_R_bound_Nm;
  e.theta_eq = std::asin(e.rho / w);
  e.delta_R = e.E_dR / (w - e.rho);
  e.theta_max = std::acos(1.0 / in.delta_r);
  e.C_r = std::tan((e.theta_max + in.theta_d_rad()) / 2);
  e.gamma = std::sqrt(1 + e.C_r * e.C_r);
  e.sigma = 2.0 * std::sqrt(kJ) / kR;
  e.G_r = e.f_d_min * (std::cos(in.theta_d_rad()) - e.C_r * std::sin(in.theta_d_rad())) / (kL * a);
  e.Xi_1 = in.lambda_1 + in.k_r1 * in.k_F1;
  e.Xi_2 = in.lambda_2 + in.k_r2 * in.k_F2;
  e.beta = (1 + e.rho / w) / ((1 - in.epsilon) * w);
  // Eq. (A18) with ‖α t^× − β E_j‖ = max(|αR + β/R|, |αR + 2β/R|) for these anchors.
  const double al = kMj * in.lambda_2 - in.K0, be = a * in.lambda_2 * kJ;
  const double eps1 = std::abs(kMj * in.lambda_1 - in.K0 + a * kMp * in.lambda_1) / in.lambda_1;
  const double eps2 = kMj + a * kMp;
  const double eps3 = (std::max(std::abs(al * kR + be / kR), std::abs(al * kR + 2 * be / kR)) +
                       kMj * kR * in.delta_omega_radps) / in.lambda_2;
  const double eps4 = kMj * kR + 2 * a * kJ / kR;
  const double alpha_1 = e.beta, alpha_2 = e.beta * 2.0 / kR;
  e.h_delta = kL * in.k_L * in.delta_r *
              (in.k_r1 * (eps1 + eps2) * alpha_1 + in.k_r2 * (eps3 + eps4) * alpha_2 +
               e.beta * (in.K0 + kMj * in.delta_r * in.delta_v_per_s));
  return e;
}

// H_K,j of Eq. (51)-(54), entry by entry from the paper with the closed forms.
Eigen::MatrixXd ExpectedHK(const Theorem1Inputs& in, const Expected& e) {
  const double kp = in.k_p, kv = in.k_v, kO = in.k_Omega, kr = in.k_r, dw = in.delta_omega_radps;
  const double sJ = std::sqrt(kJ), a = 1.0 / 3.0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(10, 10);
  auto set = [&H](int i, int j, double v) { H(i, j) = H(j, i) = v; };
  set(0, 0, kMp * kp);
  set(0, 2, -kMp * (kv + kp) / 2);
  set(0, 3, -kMp * kp / 2);
  set(1, 1, kMp * kp * kv * kv);
  set(1, 2, -kMp * kp * kv / 2);
  set(1, 3, -kMp * kp * kv / 2);
  set(2, 2, kMp * in.k_r1);
  set(3, 3, kMp * in.lambda_1 * in.k_F1);
  set(3, 4, -kMp * e.Xi_1 * e.delta_R * kL / 2);  // H_PA(4,1)
  set(4, 4, kO);
  set(4, 5, -kr * dw * kJ / 2);
  set(4, 6, -(kO / sJ + kr * sJ) / 2);
  set(4, 7, -(kO / sJ + kJ / sJ * dw + e.Xi_2 * e.sigma * e.delta_R * kL) / 2);
  set(5, 5, kr * kO * kO);
  set(5, 6, -kO * kr / sJ / 2);
  set(5, 7, -kO * kr / sJ / 2);
  set(6, 6, in.k_r2);
  set(7, 7, in.lambda_2 * in.k_F2);
  set(2, 8, -kMp * e.gamma * e.Xi_1 * in.k_r1 / 2);                              // H_rP
  set(3, 8, -kMp * e.Xi_1 * (in.lambda_1 * e.gamma + in.delta_r * in.k_L) / 2);
  set(4, 8, -e.gamma * e.E_dR / 2);                                              // H_rA
  set(6, 8, -e.gamma * e.Xi_2 * e.sigma * in.k_r2 / 2);
  set(7, 8, -e.Xi_2 * e.sigma * (in.delta_r * in.k_L + e.gamma * in.lambda_2 + dw * e.gamma) / 2);
  set(4, 9, -kMj * in.k_L * kL * in.delta_r * e.delta_R / (2 * a));             // H_ΦA
  set(8, 8, in.k_L * e.G_r);
  set(9, 9, in.K0 / a);
  return H;
}

double MinEig(const Eigen::MatrixXd& S) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues()(0);
}

std::map<std::string, Condition> ByName(const Theorem1Report& r) {
  std::map<std::string, Condition> m;
  for (const auto& c : r.conditions) m[c.name] = c;
  return m;
}

std::set<std::string> Failing(const Theorem1Report& r) {
  std::set<std::string> s;
  for (const auto& c : r.conditions) {
    if (!c.holds) s.insert(c.name);
  }
  return s;
}

TEST(Theorem1Test, HandCaseMatricesMatchClosedForm) {
  const Theorem1Inputs in = HandCase();
  const Expected e = Closed(in);
  const Eigen::Matrix3d D = CalcD(in.anchors_P_m, in.weights);
  EXPECT_LT((D - Eigen::Vector3d(-kR * kR / 2, -kR * kR / 2, -kR * kR).asDiagonal().toDenseMatrix()).norm(), 1e-12);
  const Eigen::Matrix3d E0 = CalcE(in.anchors_P_m[0], D);
  EXPECT_NEAR(SpectralNorm(E0), 2.0 / kR, 1e-12);
  EXPECT_NEAR(CalcSigma(E0, in.payload_inertia_kgm2), e.sigma, 1e-12);

  PerQuad q;
  q.a = 1.0 / 3.0;
  q.m_kg = kMj;
  q.l_m = kL;
  q.sigma = e.sigma;
  q.gamma = CalcGamma(CalcCr(ThetaMax(in.delta_r), in.theta_d_rad()));
  EXPECT_NEAR(q.gamma, e.gamma, 1e-12);
  const DisturbanceBounds d = CalcDisturbanceBounds(in, E0, q.a);
  EXPECT_NEAR(d.f_d_min_N, e.f_d_min, 1e-12);
  EXPECT_NEAR(d.theta_eq_max_rad, e.theta_eq, 1e-12);
  EXPECT_NEAR(d.delta_R_j, e.delta_R, 1e-12);
  q.G_r = CalcGr(d.f_d_min_N, in.theta_d_rad(), CalcCr(ThetaMax(in.delta_r), in.theta_d_rad()), kL, q.a);
  EXPECT_NEAR(q.G_r, e.G_r, 1e-9);
  q.E_delta_R_max = d.E_delta_R_max;
  q.delta_R = d.delta_R_j;
  const Eigen::MatrixXd H = CalcHK(in, CalcInertiaNorms(in.payload_inertia_kgm2), q);
  const Eigen::MatrixXd H_expected = ExpectedHK(in, e);
  EXPECT_LT((H - H_expected).cwiseAbs().maxCoeff(), 1e-9) << H - H_expected;

  const double beta = CalcBetaBound(std::sin(d.theta_eq_max_rad), in.epsilon, kMp, kG);
  EXPECT_NEAR(beta, e.beta, 1e-12);
  const double h = CalcHDelta(in, q, beta, beta, beta * 2.0 / kR, E0, in.anchors_P_m[0]);
  EXPECT_NEAR(h, e.h_delta, 1e-9);

  // Eq. (57): the block with H_δ,j in the ‖Φ_j‖ row.
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(13, 13);
  B.topLeftCorner(10, 10) = H_expected;
  const double a = 1.0 / 3.0, E_0 = 2.0 / kR;
  const Eigen::RowVector3d Hd(-(e.h_delta / a + 1) / 2, -E_0 * (e.h_delta / a + 1) / 2, -1 / a / 2);
  B.block<1, 3>(9, 10) = Hd;
  B.block<3, 1>(10, 9) = Hd.transpose();
  B.bottomRightCorner(3, 3) = Eigen::Vector3d(in.lambda_T * in.c_T / 2, in.lambda_R * in.c_R / 2,
                                              in.kappa * in.c_j).asDiagonal();

  // The report's values: every j equal by symmetry.
  const auto c = ByName(EvaluateTheorem1(in));
  for (int j = 1; j <= 3; ++j) {
    const std::string s = std::to_string(j);
    EXPECT_NEAR(c.at("H_K,j > 0 (Eq. 57) j = " + s).value, MinEig(H_expected), 1e-9);
    EXPECT_NEAR(c.at("Eq. (57) block > 0 j = " + s).value, MinEig(B), 1e-9);
    EXPECT_NEAR(c.at("Eq. (26) j = " + s).value, e.f_d_min / (2 * a * kL), 1e-9);
    EXPECT_NEAR(c.at("Eq. (26) j = " + s).required,
                std::max(e.Xi_1 * e.Xi_1 * kMp / in.k_F1, e.Xi_2 * e.Xi_2 * e.sigma * e.sigma / in.k_F2), 1e-9);
    EXPECT_NEAR(c.at("Eq. (26) j = " + s + ", right side minimised over k_F").required,
                std::max(4 * in.lambda_1 * in.k_r1 * kMp, 4 * in.lambda_2 * in.k_r2 * e.sigma * e.sigma), 1e-9);
    EXPECT_NEAR(c.at("Eq. (21) G_r,j > 0 j = " + s).value, e.G_r, 1e-9);
  }
  EXPECT_NEAR(c.at("Remark 1 theta_d (deg) <= theta_max").required, e.theta_max * 180 / M_PI, 1e-9);
  // The chosen bounds make this case satisfy every condition.
  EXPECT_TRUE(EvaluateTheorem1(in).AllHold());
}

TEST(Theorem1Test, Eq26MinimiserIsLambdaOverKr) {
  // Table 2: λ = 0.4, k_r = 0.2, m_p = 1.3 → k_F* = 2 and 4 λ k_r m_p = 0.416.
  const Eq26Sides s = CalcEq26(4.5, 1.0 / 3.0, 0.98, 1.3, 1.3034, 0.4, 0.2, 2.0, 0.4, 0.2, 2.0);
  EXPECT_DOUBLE_EQ(s.k_F1_star, 2.0);
  EXPECT_NEAR(s.rhs_min_1, 0.416, 1e-12);
  EXPECT_NEAR(s.rhs_min_2, 4 * 0.4 * 0.2 * 1.3034 * 1.3034, 1e-12);
  EXPECT_NEAR(s.rhs, s.rhs_min, 1e-12);  // k_F = k_F* attains the minimum
  for (double k : {1.0, 1.9, 2.1, 4.0}) {
    EXPECT_GT(CalcEq26(4.5, 1.0 / 3.0, 0.98, 1.3, 0.1, 0.4, 0.2, k, 0.4, 0.2, 2.0).rhs, 0.416);
  }
}

// Each condition made to fail by one change. Where the theorem's structure
// ties conditions together, the test names what fails with it.
struct FailCase {
  const char* what;
  void (*change)(Theorem1Inputs*);
  std::set<std::string> expected;
};

std::set<std::string> PerJ(const std::string& prefix, const std::string& suffix = "") {
  return {prefix + "1" + suffix, prefix + "2" + suffix, prefix + "3" + suffix};
}
std::set<std::string> Union(std::initializer_list<std::set<std::string>> sets) {
  std::set<std::string> u;
  for (const auto& s : sets) u.insert(s.begin(), s.end());
  return u;
}

TEST(Theorem1Test, EachConditionFails) {
  const std::string eps_phi = "Eq. (58) eps_phi < (K_0 - min K_0)/2";
  const auto hk = PerJ("H_K,j > 0 (Eq. 57) j = ");
  const auto block = PerJ("Eq. (57) block > 0 j = ");
  const std::vector<FailCase> cases = {
      {"weights sum to 1.02", [](Theorem1Inputs* in) { in->weights.assign(3, 0.34); }, {"Eq. (11) sum a_j = 1"}},
      {"anchor 1 moved 3 mm", [](Theorem1Inputs* in) { in->anchors_P_m[0].x() += 0.003; },
       {"Eq. (11) sum a_j t_j = 0 (m)"}},
      {"delta_r = 1.0005: theta_max = 1.8 deg < theta_d", [](Theorem1Inputs* in) { in->delta_r = 1.0005; },
       {"Remark 1 theta_d (deg) <= theta_max"}},
      {"theta_d = 0.6 deg below the equilibrium angle 0.68 deg",
       [](Theorem1Inputs* in) { in->theta_d_deg = 0.6; },
       PerJ("Remark 1 j = ", ": equilibrium cable angle (deg) <= theta_d")},
      {"epsilon = 0.01", [](Theorem1Inputs* in) { in->epsilon = 0.01; },
       PerJ("Eq. (58) j = ", ": max |b_j| (N) <= eps m_p g")},
      {"c_T = c_R = c_j = 1", [](Theorem1Inputs* in) { in->c_T = in->c_R = in->c_j = 1.0; }, block},
      {"epsilon_phi = 0.03", [](Theorem1Inputs* in) { in->epsilon_phi = 0.03; }, {eps_phi}},
      // H_K,j not ≻ 0 implies its superset block is not, and that K_0 is
      // below min K_0 (or min K_0 = ∞), so ε_φ fails with it.
      {"k_r1 = 0.001 (H_P indefinite)", [](Theorem1Inputs* in) { in->k_r1 = 0.001; },
       Union({hk, block, {eps_phi}})},
      // G_r,j ≤ 0 is a diagonal entry of H_K,j.
      {"theta_d = 60 deg: cos theta_d < C_r sin theta_d",
       [](Theorem1Inputs* in) { in->theta_d_deg = 60.0; in->delta_r = 3.0; },
       Union({PerJ("Eq. (21) G_r,j > 0 j = "), hk, block, {eps_phi}})},
      // No k_F was found where Eq. (26) fails and H_K,j ≻ 0 (a scan over
      // k_F1, k_F2 ∈ [0.01, 100], k_L, θ_d): H_K,j's ‖r̃_j‖ row contains it.
      {"k_F2 = 60", [](Theorem1Inputs* in) { in->k_F2 = 60.0; },
       Union({PerJ("Eq. (26) j = "), hk, block, {eps_phi}})},
      {"a_1 = -0.2 (a negative weight)",
       [](Theorem1Inputs* in) {
         in->anchors_P_m = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
         in->weights = {-0.2, -0.2, 0.7, 0.7};
         in->quad_mass_kg.assign(4, kMj);
         in->cable_length_m.assign(4, kL);
       },
       {}},
  };
  ASSERT_TRUE(EvaluateTheorem1(HandCase()).AllHold());
  for (const FailCase& fc : cases) {
    Theorem1Inputs in = HandCase();
    fc.change(&in);
    const std::set<std::string> failing = Failing(EvaluateTheorem1(in));
    if (fc.expected.empty()) {  // the negative weight: many follow; check the Eq. (11) row.
      EXPECT_TRUE(failing.count("Eq. (11) a_j > 0")) << fc.what;
      EXPECT_FALSE(failing.count("Eq. (11) sum a_j = 1")) << fc.what;
      EXPECT_FALSE(failing.count("Eq. (11) rank(D) = 3")) << fc.what;
      continue;
    }
    EXPECT_EQ(failing, fc.expected) << fc.what;
  }
}

TEST(Theorem1Test, CollinearAnchorsAreFailedRowsNotACrash) {
  Theorem1Inputs in = HandCase();
  in.anchors_P_m = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 0}};
  const Theorem1Report r = EvaluateTheorem1(in);
  const auto c = ByName(r);
  EXPECT_FALSE(c.at("Eq. (11) rank(D) = 3").holds);
  EXPECT_EQ(c.at("Eq. (11) rank(D) = 3").value, 2.0);
  EXPECT_TRUE(c.at("Eq. (11) sum a_j t_j = 0 (m)").holds);
  // The rows that need D⁻¹ are present, not evaluated, and fail.
  EXPECT_TRUE(std::isnan(c.at("H_K,j > 0 (Eq. 57) j = 2").value));
  EXPECT_FALSE(c.at("H_K,j > 0 (Eq. 57) j = 2").holds);
  EXPECT_EQ(r.conditions.size(), EvaluateTheorem1(HandCase()).conditions.size());
}

TEST(Theorem1Test, TwoQuadsFailNAndRank) {
  Theorem1Inputs in = HandCase();
  in.anchors_P_m = {{1, 0, 0}, {-1, 0, 0}};
  in.weights = {0.5, 0.5};
  in.quad_mass_kg = {kMj, kMj};
  in.cable_length_m = {kL, kL};
  const auto c = ByName(EvaluateTheorem1(in));
  EXPECT_FALSE(c.at("Eq. (11) N >= 3").holds);
  EXPECT_FALSE(c.at("Eq. (11) rank(D) = 3").holds);  // Σ a_j t_j = 0 with N = 2: collinear
  EXPECT_TRUE(c.at("Eq. (11) sum a_j = 1").holds);
}

}  // namespace
}  // namespace slung::control::stability
