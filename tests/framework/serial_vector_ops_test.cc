// The optimized serial kernels against Debian's stock ones: every result must
// be bitwise the same, for each special case of the coefficients and each
// aliasing of the operands that SUNDIALS' integrators use.

#include "serial_vector_ops.h"

#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

namespace slung::sundials::internal {
namespace {

constexpr sunindextype kLength = 37;

class SerialVectorOpsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(0.0, 3.0);
    for (int k = 0; k < 3; ++k) {
      std::vector<double> v(kLength);
      for (double& e : v) e = normal(rng);
      v[5] = 0.0;  // an exact zero in every operand
      inputs_.push_back(v);
    }
  }
  void TearDown() override { SUNContext_Free(&context_); }

  // Three vectors x, y, z holding inputs_, with stock or optimized ops.
  std::vector<N_Vector> Make(bool optimized) {
    std::vector<N_Vector> v;
    for (const auto& data : inputs_) {
      N_Vector n = N_VNew_Serial(kLength, context_);
      std::memcpy(NV_DATA_S(n), data.data(), sizeof(double) * kLength);
      if (optimized) InstallOptimizedSerialOps(n);
      v.push_back(n);
    }
    return v;
  }
  static void Free(std::vector<N_Vector>* v) {
    for (N_Vector n : *v) N_VDestroy(n);
  }
  static bool SameBits(N_Vector a, N_Vector b) {
    return std::memcmp(NV_DATA_S(a), NV_DATA_S(b), sizeof(double) * kLength) == 0;
  }

  // Runs `op` on stock and optimized vectors and expects the same bits in all
  // three vectors afterwards (the result, and the untouched inputs).
  template <typename Op>
  void ExpectSame(const char* what, Op op) {
    std::vector<N_Vector> stock = Make(false), fast = Make(true);
    const double r_stock = op(stock), r_fast = op(fast);
    EXPECT_EQ(std::memcmp(&r_stock, &r_fast, sizeof(double)), 0) << what << ": scalar result";
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(SameBits(stock[k], fast[k])) << what << ": vector " << k;
    Free(&stock);
    Free(&fast);
  }

  SUNContext context_ = nullptr;
  std::vector<std::vector<double>> inputs_;
};

const double kCoefficients[] = {1.0, -1.0, 0.0, 0.5, -0.5, 2.0, 1e-3, 3.7};

TEST_F(SerialVectorOpsTest, LinearSumMatchesStockForEveryCaseAndAliasing) {
  for (double a : kCoefficients) {
    for (double b : kCoefficients) {
      // z separate, z = y (axpy), z = x, and x = y.
      ExpectSame("z = a x + b y", [&](auto& v) { return N_VLinearSum(a, v[0], b, v[1], v[2]), 0.0; });
      ExpectSame("y = a x + b y", [&](auto& v) { return N_VLinearSum(a, v[0], b, v[1], v[1]), 0.0; });
      ExpectSame("x = a x + b y", [&](auto& v) { return N_VLinearSum(a, v[0], b, v[1], v[0]), 0.0; });
      ExpectSame("z = a x + b x", [&](auto& v) { return N_VLinearSum(a, v[0], b, v[0], v[2]), 0.0; });
    }
  }
}

TEST_F(SerialVectorOpsTest, ScaleMatchesStockInPlaceAndOutOfPlace) {
  for (double c : kCoefficients) {
    ExpectSame("z = c x", [&](auto& v) { return N_VScale(c, v[0], v[2]), 0.0; });
    ExpectSame("x = c x", [&](auto& v) { return N_VScale(c, v[0], v[0]), 0.0; });
  }
}

TEST_F(SerialVectorOpsTest, LinearCombinationThroughTheGenericPathMatchesStock) {
  for (int nvec = 1; nvec <= 3; ++nvec) {
    double c[3] = {1.0, 0.25, -1.0};
    ExpectSame("z = sum c_i X_i", [&](auto& v) {
      N_Vector X[3] = {v[0], v[1], v[0]};
      return N_VLinearCombination(nvec, c, X, v[2]), 0.0;
    });
    c[0] = 0.3;
    ExpectSame("X_0 = sum c_i X_i", [&](auto& v) {
      N_Vector X[3] = {v[2], v[0], v[1]};
      return N_VLinearCombination(nvec, c, X, v[2]), 0.0;
    });
  }
}

TEST_F(SerialVectorOpsTest, NormsAndElementwiseOpsMatchStock) {
  ExpectSame("wrms norm", [](auto& v) { return N_VWrmsNorm(v[0], v[1]); });
  ExpectSame("wrms norm of zero", [](auto& v) { return N_VConst(0.0, v[0]), N_VWrmsNorm(v[0], v[1]); });
  ExpectSame("weighted square sum", [](auto& v) { return N_VWSqrSumLocal(v[0], v[1]); });
  ExpectSame("abs", [](auto& v) { return N_VAbs(v[0], v[2]), 0.0; });
  ExpectSame("add const", [](auto& v) { return N_VAddConst(v[0], 0.1, v[2]), 0.0; });
  // 1/0 = inf in both: the stock kernel does not test for zero either.
  ExpectSame("inv", [](auto& v) { return N_VInv(v[0], v[2]), 0.0; });
}

TEST_F(SerialVectorOpsTest, ClonesInheritTheOptimizedKernels) {
  N_Vector v = N_VNew_Serial(kLength, context_);
  InstallOptimizedSerialOps(v);
  N_Vector w = N_VClone(v);
  EXPECT_EQ(w->ops->nvlinearsum, v->ops->nvlinearsum);
  EXPECT_EQ(w->ops->nvwrmsnorm, v->ops->nvwrmsnorm);
  N_Vector stock = N_VNew_Serial(kLength, context_);
  EXPECT_NE(w->ops->nvlinearsum, stock->ops->nvlinearsum);
  N_VDestroy(stock);
  N_VDestroy(w);
  N_VDestroy(v);
}

}  // namespace
}  // namespace slung::sundials::internal
