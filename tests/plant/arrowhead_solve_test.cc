#include "arrowhead_solve.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "kane_slung_load_model.h"

namespace slung::plant {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Ring of N quads with random masses, anchors and cable lengths.
SlungLoadDescription RandomRing(int n, std::mt19937& rng) {
  SlungLoadDescription d;
  d.payload_mass_kg = Uniform(rng, 0.8, 2.0);
  d.payload_inertia_P_kgm2 = Vector3d(0.5, 0.4, 0.6).asDiagonal();
  for (int j = 0; j < n; ++j) {
    QuadrotorDescription q;
    q.mass_kg = Uniform(rng, 1.0, 2.0);
    q.inertia_B_kgm2 = Vector3d(0.1, 0.1, 0.15).asDiagonal();
    const double a = 2.0 * M_PI * j / n + Uniform(rng, -0.2, 0.2);
    q.anchor_P_m = Vector3d(std::cos(a), std::sin(a), Uniform(rng, -0.2, 0.2));
    q.cable_length_m = Uniform(rng, 0.7, 1.3);
    d.quads.push_back(q);
  }
  return d;
}

// Blocks of a dense arrowhead matrix; fails the test if a cable-cable
// block off the diagonal is nonzero.
ArrowheadMatrix Blocks(const MatrixXd& M) {
  const int n = static_cast<int>(M.rows() - 6) / 2;
  ArrowheadMatrix a(n);
  a.A = M.topLeftCorner<6, 6>();
  for (int j = 0; j < n; ++j) {
    a.C[j] = M.block<6, 2>(0, 6 + 2 * j);
    a.D[j] = M.block<2, 2>(6 + 2 * j, 6 + 2 * j);
    for (int k = 0; k < n; ++k) {
      if (k != j) EXPECT_EQ((M.block<2, 2>(6 + 2 * j, 6 + 2 * k).norm()), 0.0) << j << ", " << k;
    }
  }
  return a;
}

double RelativeError(const VectorXd& x, const VectorXd& reference) {
  return (x - reference).norm() / reference.norm();
}

// The Kane mass matrix at random swinging states (cables up to 80 % of the
// way to the horizontal): the Schur-complement solve equals the dense LDLT.
TEST(ArrowheadSolveTest, MatchesDenseLdltOnKaneMassMatrix) {
  std::mt19937 rng(11);
  for (int n : {3, 4, 6, 12, 48}) {
    const KaneSlungLoadModel plant("kane", RandomRing(n, rng));
    double worst = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
      SlungLoadState s = SlungLoadState::AtRest(n);
      s.q_IP = Eigen::Quaterniond(Eigen::AngleAxisd(Uniform(rng, -1.0, 1.0),
                                                    Vector3d(Uniform(rng, -1, 1), Uniform(rng, -1, 1),
                                                             Uniform(rng, -1, 1)).normalized()));
      for (int j = 0; j < n; ++j) {
        const double a = Uniform(rng, 0.0, 2.0 * M_PI);
        s.cable_tip_I_m[j] = 0.8 * plant.description().quads[j].cable_length_m * Uniform(rng, 0.0, 1.0) *
                     Vector2d(std::cos(a), std::sin(a));
      }
      const MatrixXd M = plant.CalcMassMatrix(s);
      const VectorXd b = VectorXd::Random(M.rows());
      const VectorXd reference = M.ldlt().solve(b);
      VectorXd x = b;
      SolveArrowhead(Blocks(M), x);
      worst = std::max(worst, RelativeError(x, reference));
    }
    EXPECT_LT(worst, 1e-12) << "N = " << n;
  }
}

// A generic SPD arrowhead (random blocks, not from the plant), round trip
// through ToDense: M · SolveArrowhead(b) = b.
TEST(ArrowheadSolveTest, SolvesGenericSpdArrowhead) {
  std::mt19937 rng(5);
  for (int n : {1, 2, 7}) {
    ArrowheadMatrix a(n);
    const MatrixXd G = MatrixXd::Random(6 + 2 * n, 6 + 2 * n);
    MatrixXd M = G * G.transpose() + (6 + 2 * n) * MatrixXd::Identity(6 + 2 * n, 6 + 2 * n);
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        if (k != j) M.block<2, 2>(6 + 2 * j, 6 + 2 * k).setZero();
      }
    }
    // Zeroing blocks can lose definiteness: add a diagonal margin.
    M += M.cwiseAbs().rowwise().sum().asDiagonal();
    M = 0.5 * (M + M.transpose()).eval();  // exactly symmetric
    a = Blocks(M);
    EXPECT_EQ((a.ToDense() - M).norm(), 0.0);
    const VectorXd b = VectorXd::Random(M.rows());
    VectorXd x = b;
    SolveArrowhead(a, x);
    EXPECT_LT(RelativeError(M * x, b), 1e-13) << "N = " << n;
  }
}

}  // namespace
}  // namespace slung::plant
