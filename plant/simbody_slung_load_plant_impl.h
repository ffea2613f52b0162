#pragma once

// Private to the constraint plant's .cc files (not installed): the Simbody
// system behind SimbodySlungLoadPlant's pimpl, its cables and their forces.

#include <vector>

#include "simbody_plant_base_impl.h"
#include "simbody_slung_load_plant.h"

namespace slung::plant {
namespace simbody_internal {

// Anchor-to-attachment vector L (F_I), its length d and rate ḋ (0 unless with_rate) of one cable.
struct CableSpan {
  SimTK::Vec3 L_I;  // anchor → attachment, m
  double d = 0.0;      // m
  double d_dot = 0.0;  // m/s
};
CableSpan CalcCableSpan(const SimTK::State& state, const SimTK::MobilizedBody& payload,
                        const SimTK::MobilizedBody& quad, const SimTK::Vec3& anchor_P,
                        const SimTK::Vec3& attachment_B, bool with_rate);

// Tension of an elastic cable, T = max(0, k(d − l) + c ḋ) for d > l, else 0 (N).
double ElasticTension(const CableSpan& k, double length_m, double stiffness, double damping);

}  // namespace simbody_internal

struct SimbodySlungLoadPlant::Impl final : simbody_internal::SimbodySystem {
  // Builds the quadrotors, rods and force elements of `d` and realizes the topology.
  explicit Impl(const SlungLoadDescription& d);

  const SlungLoadDescription& description;

  // Rigid cables: a rod each, enabled while taut; its tension is the rod's.
  std::vector<SimTK::Constraint::Rod> rods;  // empty for kElastic
  void SetCableModes(const Eigen::VectorXd& mode, SimTK::State* state) const override;
  std::vector<double> CalcSignedTensions(const SimTK::State& state) const override;

  // The distance between the bodies' points t_j and d_j, and its rate.
  simbody_internal::CableSpan Span(const SimTK::State& state, int j, bool with_rate) const;
  double CableDistance(const SimTK::State& state, int j) const override;
  double CableDistanceRate(const SimTK::State& state, int j) const override;

  // Each quad is a Free body: its attitude is its own quaternion coordinate.
  Eigen::Quaterniond QuadQuaternion(const SimTK::State& state, int j) const override;
};

}  // namespace slung::plant
