#include "control_configuration.h"

#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "slung_load_description.h"
#include "so3.h"

namespace slung::control {

using math::Skew;
namespace {

std::vector<Eigen::Vector3d> Table1Anchors() {
  std::vector<Eigen::Vector3d> t;
  for (const auto& q : plant::Table1Description().quads) t.push_back(q.anchor_P_m);
  return t;
}

// Σ a_j E_j and Σ a_j t_j^× E_j of a configuration.
void ExpectIdentities(const ControlConfiguration& c, double tol) {
  Eigen::Matrix3d sum_aE = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d sum_atE = Eigen::Matrix3d::Zero();
  for (int j = 0; j < c.num_quads(); ++j) {
    sum_aE += c.a(j) * c.E(j);
    sum_atE += c.a(j) * Skew(c.t(j)) * c.E(j);
  }
  EXPECT_LT(sum_aE.cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((sum_atE - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), tol);
}

// Table 1 gives D = diag(−0.58857, −0.58861, −1.17718) (docs/equations.md §5) and Eq. (13) holds.
TEST(ControlConfiguration, Table1MatchesNotesAndSatisfiesEq13) {
  const ControlConfiguration c(Table1Anchors());
  for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(c.a(j), 1.0 / 3.0);
  const Eigen::Vector3d expected(-0.58857, -0.58861, -1.17718);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.D()(i, i), expected(i), 5e-6);
  EXPECT_LT((c.D() - Eigen::Matrix3d(c.D().diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 1e-15);
  ExpectIdentities(c, 1e-12);
  double e0 = 0.0;
  for (int j = 0; j < 3; ++j) e0 = std::max(e0, c.E(j).operatorNorm());
  EXPECT_NEAR(e0, 1.8434, 1e-4);
}

// Random valid geometries (weighted centroid at the CM) satisfy Eq. (13) to 1e-12.
TEST(ControlConfiguration, RandomGeometriesSatisfyEq13) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), weight(0.2, 1.0);
  std::uniform_int_distribution<int> count(3, 8);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = count(rng);
    std::vector<Eigen::Vector3d> t(n);
    std::vector<double> a(n);
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      t[j] = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
      a[j] = weight(rng);
      sum += a[j];
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int j = 0; j < n; ++j) {
      a[j] /= sum;
      centroid += a[j] * t[j];
    }
    for (auto& tj : t) tj -= centroid;
    const ControlConfiguration c(t, a);
    ExpectIdentities(c, 1e-12);
  }
}

// Collinear anchors through the CM make D singular and are refused, naming rank(D).
TEST(ControlConfiguration, RefusesCollinearAnchors) {
  const std::vector<Eigen::Vector3d> t = {{1, 1, 0}, {-1, -1, 0}, {0, 0, 0}};
  EXPECT_THAT([&] { ControlConfiguration c(t); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("rank < 3")));
}

// Two quadrotors are refused, naming N.
TEST(ControlConfiguration, RefusesTwoQuadrotors) {
  const std::vector<Eigen::Vector3d> t = {{1, 0, 0}, {-1, 0, 0}};
  EXPECT_THAT([&] { ControlConfiguration c(t); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("N = 2")));
}

// Nonpositive weights, weights not summing to 1 and an off-centre weighted centroid are each reported.
TEST(ControlConfiguration, CheckReportsEveryViolatedCondition) {
  const std::vector<Eigen::Vector3d> t = Table1Anchors();
  const auto negative = ControlConfiguration::Check(t, {1.2, 0.0, -0.2});
  EXPECT_THAT(negative, testing::Contains(testing::HasSubstr("a_2 = 0")));
  EXPECT_THAT(negative, testing::Contains(testing::HasSubstr("a_3 = -0.2")));
  const auto sum = ControlConfiguration::Check(t, {0.3333, 0.3333, 0.3333});
  EXPECT_THAT(sum, testing::Contains(testing::HasSubstr("sum of a_j = 0.9999")));
  const auto centroid = ControlConfiguration::Check(t, {0.5, 0.25, 0.25});
  EXPECT_THAT(centroid, testing::Contains(testing::HasSubstr("sum of a_j t_j")));
  EXPECT_TRUE(ControlConfiguration::Check(t, {}).empty());
  const auto two = ControlConfiguration::Check({{1, 0, 0}, {-1, 0, 0}}, {});
  EXPECT_EQ(two.size(), 2u);  // N < 3 and rank(D) < 3
}

}  // namespace
}  // namespace slung::control
