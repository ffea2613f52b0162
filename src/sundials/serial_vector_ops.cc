#include "serial_vector_ops.h"

#include <cmath>

#include <nvector/nvector_serial.h>

namespace slung::sundials::internal {
namespace {

struct Data {
  sunindextype n;
  realtype* d;
};
Data Of(N_Vector v) { return {NV_LENGTH_S(v), NV_DATA_S(v)}; }

// y <- a x + y.
void Axpy(realtype a, N_Vector x, N_Vector y) {
  const Data xv = Of(x), yv = Of(y);
  const realtype* xd = xv.d;
  realtype* yd = yv.d;
  if (a == 1.0) {
    for (sunindextype i = 0; i < xv.n; ++i) yd[i] += xd[i];
  } else if (a == -1.0) {
    for (sunindextype i = 0; i < xv.n; ++i) yd[i] -= xd[i];
  } else {
    for (sunindextype i = 0; i < xv.n; ++i) yd[i] += a * xd[i];
  }
}

// z = f(x_i, y_i) elementwise; x, y and z may alias.
template <typename F>
void Binary(N_Vector x, N_Vector y, N_Vector z, F f) {
  const Data xv = Of(x), yv = Of(y), zv = Of(z);
  for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = f(xv.d[i], yv.d[i]);
}

// The case analysis of N_VLinearSum_Serial, case by case.
void LinearSum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  if (b == 1.0 && z == y) return Axpy(a, x, y);
  if (a == 1.0 && z == x) return Axpy(b, y, x);
  if (a == 1.0 && b == 1.0) return Binary(x, y, z, [](realtype u, realtype v) { return u + v; });
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    // z = v2 - v1 with v1 the operand whose coefficient is -1.
    const bool b_negative = a == 1.0;
    N_Vector v1 = b_negative ? y : x, v2 = b_negative ? x : y;
    return Binary(v2, v1, z, [](realtype u, realtype v) { return u - v; });
  }
  if (a == 1.0 || b == 1.0) {
    // z = c v1 + v2 with v2 the operand whose coefficient is 1.
    const bool a_one = a == 1.0;
    const realtype c = a_one ? b : a;
    N_Vector v1 = a_one ? y : x, v2 = a_one ? x : y;
    return Binary(v1, v2, z, [c](realtype u, realtype v) { return c * u + v; });
  }
  if (a == -1.0 || b == -1.0) {
    // z = c v1 - v2 with v2 the operand whose coefficient is -1.
    const bool a_minus = a == -1.0;
    const realtype c = a_minus ? b : a;
    N_Vector v1 = a_minus ? y : x, v2 = a_minus ? x : y;
    return Binary(v1, v2, z, [c](realtype u, realtype v) { return c * u - v; });
  }
  if (a == b) return Binary(x, y, z, [a](realtype u, realtype v) { return a * (u + v); });
  if (a == -b) return Binary(x, y, z, [a](realtype u, realtype v) { return a * (u - v); });
  Binary(x, y, z, [a, b](realtype u, realtype v) { return (a * u) + (b * v); });
}

void Scale(realtype c, N_Vector x, N_Vector z) {
  const Data xv = Of(x), zv = Of(z);
  if (z == x) {
    for (sunindextype i = 0; i < xv.n; ++i) xv.d[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = xv.d[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = -xv.d[i];
  } else {
    for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = c * xv.d[i];
  }
}

realtype WSqrSumLocal(N_Vector x, N_Vector w) {
  const Data xv = Of(x), wv = Of(w);
  realtype sum = 0.0;
  for (sunindextype i = 0; i < xv.n; ++i) {
    const realtype p = xv.d[i] * wv.d[i];
    sum += p * p;
  }
  return sum;
}

realtype WrmsNorm(N_Vector x, N_Vector w) {
  const realtype mean = WSqrSumLocal(x, w) / static_cast<realtype>(NV_LENGTH_S(x));
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

void Abs(N_Vector x, N_Vector z) {
  const Data xv = Of(x), zv = Of(z);
  for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = std::fabs(xv.d[i]);
}

void Inv(N_Vector x, N_Vector z) {
  const Data xv = Of(x), zv = Of(z);
  for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = 1.0 / xv.d[i];
}

void AddConst(N_Vector x, realtype b, N_Vector z) {
  const Data xv = Of(x), zv = Of(z);
  for (sunindextype i = 0; i < xv.n; ++i) zv.d[i] = xv.d[i] + b;
}

}  // namespace

void InstallOptimizedSerialOps(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = &LinearSum;
  ops->nvscale = &Scale;
  ops->nvwrmsnorm = &WrmsNorm;
  ops->nvwsqrsumlocal = &WSqrSumLocal;
  ops->nvabs = &Abs;
  ops->nvinv = &Inv;
  ops->nvaddconst = &AddConst;
}

}  // namespace slung::sundials::internal
