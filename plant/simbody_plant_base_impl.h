#pragma once

// Private to the Simbody plants' .cc files (not installed): the part of the
// Simbody system both formulations share, and Eigen <-> SimTK conversions.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Simbody.h>

#include "simbody_plant_base.h"

namespace slung::plant {
namespace simbody_internal {

// Relative width of the guards' hysteresis band (see SimbodyPlantBase).
inline constexpr double kGuardBand = 1e-9;

inline SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
inline Eigen::Matrix3d ToEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = R[r][c];
  }
  return M;
}
inline SimTK::Rotation ToRotation(const Eigen::Matrix3d& R) {
  SimTK::Mat33 M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = R(r, c);
  }
  return SimTK::Rotation(M, true);
}
inline SimTK::Inertia ToInertia(const Eigen::Matrix3d& J) {
  return SimTK::Inertia(J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2));
}

// Layout of the input vector stored in the Simbody state:
// [f_j (N) | τ_j (3N, F_j) | Δ_t (3, F_I) | Δ_r (3, F_P) | Δ_j (3N, F_I)].
inline int InputSize(int n) { return 7 * n + 6; }
SimTK::Vector PackInputs(const SlungLoadInput& in, int n);

// Sets a Free body's q = [quaternion, p_I] and u = [ω_I, v_I] from the
// attitude q_IB, position p_I (m), velocity v_I (m/s) and body rate w_B (rad/s, F_B).
void SetFreeBody(const SimTK::MobilizedBody::Free& body, const Eigen::Quaterniond& q_IB,
                 const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I,
                 const Eigen::Vector3d& w_B, SimTK::State* state);

// The Simbody system of one formulation. This part holds what both build the
// same way: gravity, the payload on a Free mobilizer, the input variable and
// the force element that applies it. A formulation derives from it, adds its
// cables and quadrotors, and says through the virtual functions how its cable
// modes, tensions and quadrotor attitudes live in its coordinates.
class SimbodySystem {
 public:
  virtual ~SimbodySystem() = default;

  // Rigid cables: makes cable j taut (mode(j) = 1) or slack (0) in `state`,
  // touching the state only where the mode changed.
  virtual void SetCableModes(const Eigen::VectorXd& mode, SimTK::State* state) const = 0;
  // Per cable, T_j without clamping (SimbodyPlantBase::CalcSignedTension) at a
  // state realized to Stage::Acceleration.
  virtual std::vector<double> CalcSignedTensions(const SimTK::State& state) const = 0;
  // R_Ij of quad j as a unit quaternion, at a state realized to Stage::Position.
  virtual Eigen::Quaterniond QuadQuaternion(const SimTK::State& state, int j) const = 0;
  // ‖L_j‖ (m) and its rate (m/s) (SimbodyPlantBase::CableDistance); each
  // realizes `state` as far as it needs.
  virtual double CableDistance(const SimTK::State& state, int j) const = 0;
  virtual double CableDistanceRate(const SimTK::State& state, int j) const = 0;

  // L_j from anchor t_j to the cable's end on quad j (m, F_I) and its first
  // two time derivatives, at a state realized to the matching stage.
  SimTK::Vec3 CableVector(const SimTK::State& state, int j) const;
  SimTK::Vec3 CableVectorRate(const SimTK::State& state, int j) const;
  SimTK::Vec3 CableVectorAcceleration(const SimTK::State& state, int j) const;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Measure_<SimTK::Vector>::Variable inputs;
  SimTK::MobilizedBody::Free payload;
  std::vector<SimTK::MobilizedBody> quads;  // quad j's body, CM at its origin
  // The body that carries quad j's attitude R_Ij, angular velocity and
  // inertia, when it is not quads[j] (the tree's rotors); empty otherwise.
  std::vector<SimTK::MobilizedBody> rotors;
  const SimTK::MobilizedBody& Rotor(int j) const { return rotors.empty() ? quads[j] : rotors[j]; }
  std::vector<SimTK::Vec3> anchors_P;       // t_j, m
  // d_j (m, F_j); empty when every cable ends at the quad CM, which is then
  // read from the body origin itself.
  std::vector<SimTK::Vec3> attachments_B;
  int nq = 0;
  int nu = 0;

 protected:
  // Gravity, the input variable and the payload of `d`.
  explicit SimbodySystem(const SlungLoadDescription& d);
  // Adds the force element of the inputs; call once every quad is in `quads`.
  void AddInputForces();
  // Realizes the topology (the system is complete) and records nq, nu.
  void RealizeTopology();
};

}  // namespace simbody_internal

struct SimbodyPlantBase::Scratch {
  SimTK::State state;
};

}  // namespace slung::plant
