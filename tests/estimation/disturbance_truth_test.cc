#include "disturbance_truth.h"

#include <random>

#include <gtest/gtest.h>

#include "so3.h"

namespace slung::estimation {
namespace {

// Table 4's constant disturbances with vertical cables and a level payload give
// Δ_T = [0.2, −0.1, 0.7] N and Δ_R = [−0.676, −0.021, 0.2] N·m (docs/equations.md §8).
TEST(DisturbanceTruth, Table4ConstantPartMatchesNotes) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const EffectiveDisturbances e = DisturbanceTruth::Calc(
      d, Eigen::Matrix3d::Identity(), std::vector<Eigen::Vector2d>(3, Eigen::Vector2d::Zero()),
      {0.2, -0.1, 0.3}, {-0.3, 0.25, 0.2}, {{0.1, 0.2, 0.3}, {-0.1, -0.1, 0.25}, {-0.3, 0.3, -0.15}});
  EXPECT_LT((e.delta_T_I_N - Eigen::Vector3d(0.2, -0.1, 0.7)).norm(), 1e-15);
  EXPECT_LT((e.delta_R_P_Nm - Eigen::Vector3d(-0.67584, -0.02125, 0.2)).norm(), 1e-12);
  EXPECT_LT((e.delta_perp_I_N[2] - Eigen::Vector3d(-0.3, 0.3, 0.0)).norm(), 1e-15);
}

// Δ_⊥j is perpendicular to L_j, and Δ_∥ recombines: Eq. (8)'s force and moment are preserved.
TEST(DisturbanceTruth, SplitPreservesForceAndMoment) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d R = math::RotationZYX(u(rng), 0.3 * u(rng), 0.3 * u(rng));
    std::vector<Eigen::Vector2d> r;
    std::vector<Eigen::Vector3d> dq;
    for (int j = 0; j < 3; ++j) {
      r.emplace_back(0.5 * u(rng), 0.5 * u(rng));
      dq.emplace_back(u(rng), u(rng), u(rng));
    }
    const Eigen::Vector3d dt(u(rng), u(rng), u(rng)), dr(u(rng), u(rng), u(rng));
    const EffectiveDisturbances e = DisturbanceTruth::Calc(d, R, r, dt, dr, dq);
    Eigen::Vector3d force = e.delta_T_I_N, moment = e.delta_R_P_Nm;
    Eigen::Vector3d force_raw = dt, moment_raw = dr;
    for (int j = 0; j < 3; ++j) {
      const double l = d.quads[j].cable_length_m;
      const Eigen::Vector3d L(r[j].x(), r[j].y(), -std::sqrt(l * l - r[j].squaredNorm()));
      EXPECT_LT(std::abs(L.dot(e.delta_perp_I_N[j])), 1e-14);
      force += e.delta_perp_I_N[j];
      moment += d.quads[j].anchor_P_m.cross(R.transpose() * e.delta_perp_I_N[j]);
      force_raw += dq[j];
      moment_raw += d.quads[j].anchor_P_m.cross(R.transpose() * dq[j]);
    }
    EXPECT_LT((force - force_raw).norm(), 1e-14);
    EXPECT_LT((moment - moment_raw).norm(), 1e-14);
  }
}

// The LeafSystem's feedthrough outputs equal Calc on its inputs.
TEST(DisturbanceTruth, SystemOutputs) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const DisturbanceTruth truth("truth", d);
  auto context = truth.CreateDefaultContext();
  const Eigen::Matrix3d R = math::RotationZYX(0.3, 0.1, -0.2);
  Eigen::VectorXd Rv(9), tip(6), dq(9);
  math::MatrixToRowMajor(R, &Rv, 0);
  tip << 0.1, 0.2, -0.1, 0.0, 0.05, -0.3;
  dq << 0.1, 0.2, 0.3, -0.1, -0.1, 0.25, -0.3, 0.3, -0.15;
  truth.GetInputPort("disturbance_payload_force").FixValue(context.get(), Eigen::Vector3d(1, 2, 3));
  truth.GetInputPort("disturbance_payload_torque").FixValue(context.get(), Eigen::Vector3d(-1, 0, 1));
  truth.GetInputPort("disturbance_quad_force").FixValue(context.get(), dq);
  truth.GetInputPort("payload_rotation").FixValue(context.get(), Rv);
  truth.GetInputPort("cable_tip").FixValue(context.get(), tip);
  const EffectiveDisturbances e = DisturbanceTruth::Calc(
      d, R, {{0.1, 0.2}, {-0.1, 0.0}, {0.05, -0.3}}, {1, 2, 3}, {-1, 0, 1},
      {dq.segment<3>(0), dq.segment<3>(3), dq.segment<3>(6)});
  EXPECT_LT((truth.GetOutputPort("delta_T_true").Eval(*context) - e.delta_T_I_N).norm(), 1e-15);
  EXPECT_LT((truth.GetOutputPort("delta_R_true").Eval(*context) - e.delta_R_P_Nm).norm(), 1e-15);
  EXPECT_LT((truth.GetOutputPort("delta_perp_true").Eval(*context).segment<3>(6) -
             e.delta_perp_I_N[2]).norm(),
            1e-15);
  EXPECT_TRUE(truth.GetOutputPort("delta_T_true").direct_feedthrough());
}

}  // namespace
}  // namespace slung::estimation
