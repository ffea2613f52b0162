#pragma once

#include <memory>
#include <string>

#include "leaf_system.h"

namespace slung::experiments {

/// A planar pendulum simulated by Simbody: a point mass m at distance L from a
/// frictionless pin (a single Simbody Pin joint about the z axis of the world
/// frame F_W, gravity g along −y_W):
///
///   m L² θ̈ = −m g L sin θ + τ
///
/// θ is the angle from the downward vertical, positive about +z_W. The
/// derivatives come from Simbody: the state (θ, θ̇) and τ are copied into a
/// SimTK::State kept in a scratch entry of the Context, which is realized to
/// Stage::Acceleration; θ̈ is the Pin's u̇. Simbody is hidden behind a pimpl.
///
/// Ports:
///   input  "torque" (1, N·m): τ about the pin axis +z_W.
///   output "angle"  (1, rad): θ.        (state only)
///   output "rate"   (1, rad/s): θ̇.     (state only)
/// State: continuous x = [θ, θ̇].
class SimbodyPendulum final : public LeafSystem {
 public:
  struct Parameters {
    double length_m = 1.0;
    double mass_kg = 1.0;
    double gravity_m_per_s2 = 9.81;
  };

  /// Throws std::invalid_argument for non-positive or non-finite parameters.
  SimbodyPendulum(std::string name, Parameters parameters);
  ~SimbodyPendulum() override;

  const Parameters& parameters() const { return parameters_; }

  /// Sets θ (rad) and θ̇ (rad/s) in this system's `context`.
  void SetAngleAndRate(Context* context, double angle_rad, double rate_rad_per_s) const;

  /// Kinetic + gravitational potential energy from Simbody, J (potential zero
  /// at the pivot height), at the state of `context`.
  double CalcTotalEnergy(const Context& context) const;

 private:
  struct Impl;
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;

  Parameters parameters_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slung::experiments
