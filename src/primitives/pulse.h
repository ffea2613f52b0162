#pragma once

#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "leaf_system.h"

namespace slung {

/// A rectangular pulse in time:
///
///   y(t) = value   for t_on_s ≤ t < t_off_s,
///   y(t) = 0       otherwise.
///
/// A step is a pulse with t_off_s = +∞ (Pulse::Step).
///
/// The discontinuities at t_on_s and t_off_s are witness functions (guards
/// t − t_on_s and t − t_off_s, direction negative → non-negative), so the
/// Simulator stops the integrator exactly there and restarts it instead of
/// integrating across the jump. Their handlers switch a discrete state [on]
/// that the output reads: the jump happens at that one instant, and guards of
/// other systems that depend on the output are compared across it. The
/// default state is the value at t = 0 (contexts started later must set it).
///
/// Ports: output "y" (n = value.size(); units those of `value`). No inputs.
class Pulse final : public LeafSystem {
 public:
  Pulse(std::string name, const Eigen::VectorXd& value, double t_on_s,
        double t_off_s = std::numeric_limits<double>::infinity());

  /// y = value for t ≥ t_step_s, 0 before.
  /// Sets the on/off state for the context's current time (for contexts that
  /// start at t ≠ 0 or are evaluated outside a simulation).
  void SetStateForTime(Context* context) const;

  static std::unique_ptr<Pulse> Step(std::string name, const Eigen::VectorXd& value,
                                     double t_step_s);

  const Eigen::VectorXd& value() const { return value_; }
  double t_on_s() const { return t_on_s_; }
  double t_off_s() const { return t_off_s_; }

 private:
  Eigen::VectorXd value_;
  double t_on_s_;
  double t_off_s_;
};

}  // namespace slung
