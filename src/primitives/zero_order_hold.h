#pragma once

#include <string>

#include <Eigen/Core>

#include "leaf_system.h"
#include "signal_info.h"

namespace slung {

/// Samples its input periodically and holds it between samples.
///
///   y(t) = x_d,   x_d ← u(t_k) at t_k = offset_s + k·period_s (k = 0, 1, ...)
///
/// so y is constant on [t_k, t_{k+1}) and equals u(t_k). Before the first
/// sample y is the initial held value (zeros by default; SetInitialHeldValue).
///
/// Ports (units and frame given by `info`, size n = info.size()):
///   input  "u" (n): the signal to sample.
///   output "y" (n): the held value; it depends only on the discrete state,
///                   so a ZOH breaks algebraic loops.
/// State: one discrete group of size n (the held value).
class ZeroOrderHold final : public LeafSystem {
 public:
  ZeroOrderHold(std::string name, SignalInfo info, double period_s, double offset_s = 0.0);

  double period_s() const { return period_s_; }
  double offset_s() const { return offset_s_; }

  /// Sets the held value in this system's `context` (size n), i.e. y before the first sample.
  void SetInitialHeldValue(Context* context, const Eigen::VectorXd& value) const;

 private:
  double period_s_;
  double offset_s_;
};

}  // namespace slung
