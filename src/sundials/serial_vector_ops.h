#pragma once

// Optimized kernels for the SUNDIALS serial N_Vector's hot operations.
//
// Debian 12 builds SUNDIALS 6.4.1 without optimization (its archives are
// -O0), and at a 2 ms restart period the vector kernels are about a fifth of
// an ERK run. InstallOptimizedSerialOps replaces these entries of a serial
// vector's ops table with the same arithmetic compiled with the project's
// flags:
//
//   linearsum   z = a x + b y, with SUNDIALS' special cases (axpy when z
//               aliases y or x, a = ±1, b = ±1, a = ±b), each one the same
//               expression as nvector_serial.c, so every result is bitwise
//               the one of the stock kernel;
//   scale       z = c x (copy for c = 1, negation for c = -1, in place for
//               z = x);
//   wrmsnorm    sqrt(sum_i (x_i w_i)^2 / N), summed in index order;
//   wsqrsumlocal, abs, inv, addconst.
//
// The fused operations stay disabled, so SUNDIALS' generic N_VLinearCombination
// and N_VScaleAddMulti keep decomposing into scale and linearsum calls, which
// now dispatch here. Clones copy the ops table, so installing the kernels on
// the vector an integrator is created from covers all of its work vectors.
// The order of every floating-point operation is unchanged and no kernel
// reassociates a sum, so the integrators' results do not change by a bit
// (tests/framework/serial_vector_ops_test.cc checks each kernel against the
// stock one).

#include <sundials/sundials_nvector.h>

namespace slung::sundials::internal {

/// Points `v`'s ops table (a serial N_Vector) at the optimized kernels.
void InstallOptimizedSerialOps(N_Vector v);

}  // namespace slung::sundials::internal
