#pragma once

// Private to the Simbody plant's .cc files (not installed): the Simbody system
// behind SimbodySlungLoadPlant's pimpl, its force elements and conversions.

#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "simbody_slung_load_plant.h"

namespace slung::plant {
namespace simbody_internal {

// Relative width of the guards' hysteresis band (see the class comment).
inline constexpr double kGuardBand = 1e-9;

inline SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// Layout of the input vector stored in the Simbody state:
// [f_j (N) | τ_j (3N, F_j) | Δ_t (3, F_I) | Δ_r (3, F_P) | Δ_j (3N, F_I)].
inline int InputSize(int n) { return 7 * n + 6; }
SimTK::Vector PackInputs(const SlungLoadInput& in, int n);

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

struct SimbodySlungLoadPlant::Impl {
  // Builds the bodies, rods and force elements of `d` and realizes the topology.
  explicit Impl(const SlungLoadDescription& d);

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Measure_<SimTK::Vector>::Variable inputs;
  SimTK::MobilizedBody::Free payload;
  std::vector<SimTK::MobilizedBody::Free> quads;
  std::vector<SimTK::Constraint::Rod> rods;  // empty for kElastic
  std::vector<SimTK::Vec3> anchors_P;
  std::vector<SimTK::Vec3> attachments_B;
  int nq = 0;
  int nu = 0;
};

struct SimbodySlungLoadPlant::Scratch {
  SimTK::State state;
};

}  // namespace slung::plant
