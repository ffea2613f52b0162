#include "virtual_control_law.h"

#include <random>

#include <gtest/gtest.h>

#include "path.h"
#include "so3.h"

namespace slung::control {

using math::RotationZYX;
using math::SlungLoadMeasurement;
namespace {

// Table 4's constant disturbances reduced with vertical cables (docs/equations.md §8).
const Eigen::Vector3d kDeltaT(0.2, -0.1, 0.7);
const Eigen::Vector3d kDeltaR(-0.67584, -0.02125, 0.2);

// With zero disturbance the trimming lifts are vertical, cables vertical, and total lift = total weight.
TEST(EquilibriumLift, ZeroDisturbanceIsVerticalAndCarriesTheWeight) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const ControlConfiguration c(d.Anchors());
  const EquilibriumLift lift = CalcEquilibriumLift(
      c, d, RotationZYX(0.4, 0.1, -0.2), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
      std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero()));
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double weight = d.payload_mass_kg * d.gravity_mps2;
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(lift.f_t_I_N[j].head<2>().norm(), 1e-12);
    EXPECT_LT(lift.r_d_I_m[j].norm(), 1e-12);
    total += lift.f_t_I_N[j];
    weight += d.quads[j].mass_kg * d.gravity_mps2;
  }
  EXPECT_LT((total - Eigen::Vector3d(0, 0, -weight)).norm(), 1e-12);
}

// f̂_d balances the payload: Σ f̂_d = −(m_p g + Δ̂_T), Σ t^× R_PI f̂_d = −Δ̂_R; ‖f̂_d‖ as in docs/equations.md §8.
TEST(EquilibriumLift, BalancesPayloadForceAndMoment) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const ControlConfiguration c(d.Anchors());
  for (const Eigen::Matrix3d& R : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
                                   RotationZYX(1.0, -0.2, 0.3)}) {
    const EquilibriumLift lift = CalcEquilibriumLift(
        c, d, R, kDeltaT, kDeltaR, std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero()));
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j) {
      force += lift.f_d_I_N[j];
      moment += c.t(j).cross(R.transpose() * lift.f_d_I_N[j]);
      EXPECT_LT(lift.f_d_I_N[j].z(), 0.0);  // the cable points up
    }
    EXPECT_LT((force + d.payload_mass_kg * Eigen::Vector3d(0, 0, d.gravity_mps2) + kDeltaT).norm(),
              1e-12);
    EXPECT_LT((moment + kDeltaR).norm(), 1e-12);
  }
  const EquilibriumLift level =
      CalcEquilibriumLift(c, d, Eigen::Matrix3d::Identity(), kDeltaT, kDeltaR,
                          std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(level.f_d_I_N[0].norm(), 4.50, 0.005);
  EXPECT_NEAR(level.f_d_I_N[1].norm(), 4.84, 0.005);
  EXPECT_NEAR(level.f_d_I_N[2].norm(), 4.12, 0.005);
}

// A measurement at the path-following equilibrium (on the line at speed, cables at r̂_d, filters 0).
SlungLoadMeasurement EquilibriumMeasurement(const EquilibriumLift& lift) {
  SlungLoadMeasurement m;
  m.p_IP_I_m = Eigen::Vector3d(10, 3, -10);
  m.v_IP_I_mps = Eigen::Vector3d(3, 0, 0);
  for (int j = 0; j < 3; ++j) {
    m.cable_tip_I_m.push_back(lift.r_d_I_m[j]);
    m.cable_tip_velocity_I_mps.push_back(Eigen::Vector2d::Zero());
  }
  return m;
}

// At the equilibrium every feedback term vanishes and f_v,j = f̂_t,j (Eq. 15 with Eq. 18).
TEST(VirtualControlLaw, EquilibriumGivesTrimmingLift) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const VirtualControlLaw law(d, ControlConfiguration(d.Anchors()), PathFollowingGains::Table2());
  const std::vector<Eigen::Vector3d> perp = {{0.05, -0.02, 0.01}, {0, 0.1, 0}, {-0.1, 0, 0.02}};
  const EquilibriumLift lift =
      CalcEquilibriumLift(law.configuration(), d, Eigen::Matrix3d::Identity(), kDeltaT, kDeltaR, perp);
  const SlungLoadMeasurement m = EquilibriumMeasurement(lift);
  const Path path = Section5Path();
  const VirtualControlResult r =
      law.Calc(m, path.Evaluate(0, m.p_IP_I_m, m.v_IP_I_mps), Eigen::Matrix3d::Identity(),
               Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDeltaT, kDeltaR, perp);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT((r.f_v_I_N[j] - lift.f_t_I_N[j]).norm(), 1e-12);
    EXPECT_LT((r.lift.r_d_I_m[j] - lift.r_d_I_m[j]).norm(), 1e-15);
  }
  EXPECT_LT(r.F1_dot.norm(), 1e-15);
  EXPECT_LT(r.F2_dot.norm(), 1e-15);
}

// A payload displaced +y from the line (at rest, level) gets a net −y restoring virtual force.
TEST(VirtualControlLaw, LateralOffsetIsRestored) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const VirtualControlLaw law(d, ControlConfiguration(d.Anchors()), PathFollowingGains::Table2());
  SlungLoadMeasurement m;
  m.p_IP_I_m = Eigen::Vector3d(10, 4, -10);
  m.v_IP_I_mps = Eigen::Vector3d(3, 0, 0);
  m.cable_tip_I_m.assign(3, Eigen::Vector2d::Zero());
  m.cable_tip_velocity_I_mps.assign(3, Eigen::Vector2d::Zero());
  const Path path = Section5Path();
  const VirtualControlResult r =
      law.Calc(m, path.Evaluate(0, m.p_IP_I_m, m.v_IP_I_mps), Eigen::Matrix3d::Identity(),
               Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
               Eigen::Vector3d::Zero(), std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero()));
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& f : r.f_v_I_N) total += f;
  // K0 k_v e_p per quad plus a_j m_p k_p k_v e_p: Σ f_y = −(3·6 + 1.3·0.1)·0.24·1 N.
  EXPECT_NEAR(total.y(), -(3 * 6.0 + 1.3 * 0.1) * 0.24, 1e-12);
  EXPECT_NEAR(total.x(), 0.0, 1e-12);
}

// ė_r from docs/equations.md §4 agrees with a finite difference of e_r along Ṙ = R ω^×.
TEST(VirtualControlLaw, AttitudeErrorRateMatchesFiniteDifference) {
  const Eigen::Matrix3d R_d = RotationZYX(M_PI / 2, 0, 0);
  const Eigen::Matrix3d R0 = RotationZYX(0.3, 0.2, -0.4);
  const Eigen::Vector3d w(0.3, -0.7, 0.5);
  const double h = 1e-6;
  auto R = [&](double t) { return Eigen::Matrix3d(R0 * Eigen::AngleAxisd(w.norm() * t, w.normalized())); };
  const Eigen::Vector3d fd = (VirtualControlLaw::AttitudeError(R(h), R_d) -
                              VirtualControlLaw::AttitudeError(R(-h), R_d)) /
                             (2 * h);
  EXPECT_LT((VirtualControlLaw::AttitudeErrorRate(R0, R_d, w) - fd).norm(), 1e-9);
}

// Validate names the key and counts per-axis entries from 1, as the other
// field checks do.
TEST(PathFollowingGains, ValidateNamesTheKeyAndTheEntryFromOne) {
  PathFollowingGains g;
  g.K0_Nspm.x() = -1.0;
  g.k_L_per_s = 0.0;
  EXPECT_EQ(g.Validate(), (std::vector<std::string>{"K0_Nspm[1] = -1 N*s/m; it must be finite and > 0",
                                                    "k_L_per_s = 0 1/s; it must be finite and > 0"}));
  EXPECT_TRUE(PathFollowingGains::FlightTest().Validate().empty());
}

}  // namespace
}  // namespace slung::control
