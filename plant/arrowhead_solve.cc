#include "arrowhead_solve.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace slung::plant {

Eigen::MatrixXd ArrowheadMatrix::ToDense() const {
  const int n = num_quads();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6 + 2 * n, 6 + 2 * n);
  M.topLeftCorner<6, 6>() = A;
  for (int j = 0; j < n; ++j) {
    M.block<6, 2>(0, 6 + 2 * j) = C[j];
    M.block<2, 6>(6 + 2 * j, 0) = C[j].transpose();
    M.block<2, 2>(6 + 2 * j, 6 + 2 * j) = D[j];
  }
  return M;
}

void SolveArrowhead(const ArrowheadMatrix& M, Eigen::Ref<Eigen::VectorXd> x) {
  const int n = M.num_quads();
  Eigen::Matrix<double, 6, 6> S = M.A;
  Eigen::Matrix<double, 6, 1> r = x.head<6>();
  for (int j = 0; j < n; ++j) {
    // D_j is 2×2 SPD: its closed-form inverse is exact to round-off.
    const ArrowheadMatrix::Matrix62d C_Dinv = M.C[j] * M.D[j].inverse();
    S.noalias() -= C_Dinv * M.C[j].transpose();
    r.noalias() -= C_Dinv * x.segment<2>(6 + 2 * j);
  }
  const Eigen::Matrix<double, 6, 1> x0 = Eigen::LLT<Eigen::Matrix<double, 6, 6>>(S).solve(r);
  x.head<6>() = x0;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d rhs = x.segment<2>(6 + 2 * j) - M.C[j].transpose() * x0;
    x.segment<2>(6 + 2 * j) = M.D[j].llt().solve(rhs);
  }
}

}  // namespace slung::plant
