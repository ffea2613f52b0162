// The shared part of both Simbody formulations' system: gravity, the payload,
// the inputs and their force element (class comment of SimbodyPlantBase).

#include <vector>

#include "simbody_plant_base_impl.h"

namespace slung::plant::simbody_internal {

// =============================================================================
// Inputs
// =============================================================================

SimTK::Vector PackInputs(const SlungLoadInput& in, int n) {
  SimTK::Vector v(InputSize(n), 0.0);
  for (int j = 0; j < n; ++j) {
    v[j] = in.thrust_N.at(j);
    for (int k = 0; k < 3; ++k) {
      v[n + 3 * j + k] = in.torque_B_Nm.at(j)(k);
      v[4 * n + 6 + 3 * j + k] = in.quad_disturbance_force_I_N.at(j)(k);
    }
  }
  for (int k = 0; k < 3; ++k) {
    v[4 * n + k] = in.disturbance_force_I_N(k);
    v[4 * n + 3 + k] = in.disturbance_torque_P_Nm(k);
  }
  return v;
}

namespace {

// Thrust, body torques and disturbances, read from the input variable of the state.
class InputForces : public SimTK::Force::Custom::Implementation {
 public:
  InputForces(SimTK::Measure_<SimTK::Vector>::Variable inputs, SimTK::MobilizedBody payload,
              std::vector<SimTK::MobilizedBody> quads, std::vector<SimTK::MobilizedBody> rotors)
      : inputs_(inputs), payload_(payload), quads_(std::move(quads)), rotors_(std::move(rotors)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const SimTK::Vector& in = inputs_.getValue(state);
    const int n = static_cast<int>(quads_.size());
    const SimTK::Rotation& R_IP = payload_.getBodyRotation(state);
    const SimTK::Vec3 dist_force_I(in[4 * n], in[4 * n + 1], in[4 * n + 2]);
    const SimTK::Vec3 dist_torque_P(in[4 * n + 3], in[4 * n + 4], in[4 * n + 5]);
    payload_.applyBodyForce(state, SimTK::SpatialVec(R_IP * dist_torque_P, dist_force_I),
                            body_forces);
    for (int j = 0; j < n; ++j) {
      const SimTK::MobilizedBody& rotor = rotors_.empty() ? quads_[j] : rotors_[j];
      const SimTK::Rotation& R_Ij = rotor.getBodyRotation(state);
      const SimTK::Vec3 tau_B(in[n + 3 * j], in[n + 3 * j + 1], in[n + 3 * j + 2]);
      const SimTK::Vec3 dist_I(in[4 * n + 6 + 3 * j], in[4 * n + 7 + 3 * j],
                               in[4 * n + 8 + 3 * j]);
      // Lift along body −z: f_L,j = −f_j R_Ij e3.
      const SimTK::Vec3 lift_I = -in[j] * (R_Ij * SimTK::Vec3(0, 0, 1));
      if (rotors_.empty()) {
        quads_[j].applyBodyForce(state, SimTK::SpatialVec(R_Ij * tau_B, lift_I + dist_I),
                                 body_forces);
      } else {  // the force at the CM (the point body), the torque on the rotor
        quads_[j].applyBodyForce(state, SimTK::SpatialVec(SimTK::Vec3(0), lift_I + dist_I),
                                 body_forces);
        rotor.applyBodyTorque(state, R_Ij * tau_B, body_forces);
      }
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::Measure_<SimTK::Vector>::Variable inputs_;
  SimTK::MobilizedBody payload_;
  std::vector<SimTK::MobilizedBody> quads_;
  std::vector<SimTK::MobilizedBody> rotors_;
};

}  // namespace

// =============================================================================
// The system
// =============================================================================

SimbodySystem::SimbodySystem(const SlungLoadDescription& d)
    : matter(system),
      forces(system),
      inputs(forces, SimTK::Stage::Dynamics, SimTK::Vector(InputSize(d.num_quads()), 0.0)) {
  SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, 0, d.gravity_mps2));
  const SimTK::Body::Rigid payload_body(SimTK::MassProperties(
      d.payload_mass_kg, SimTK::Vec3(0), ToInertia(d.payload_inertia_P_kgm2)));
  payload = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), payload_body,
                                       SimTK::Transform());
}

void SimbodySystem::AddInputForces() {
  SimTK::Force::Custom(forces, new InputForces(inputs, payload, quads, rotors));
}

void SimbodySystem::RealizeTopology() {
  system.realizeTopology();
  const SimTK::State& s = system.getDefaultState();
  nq = s.getNQ();
  nu = s.getNU();
}

// The tree's cables end at the quad CM: its body origin, read directly.
SimTK::Vec3 SimbodySystem::CableVector(const SimTK::State& state, int j) const {
  const SimTK::Vec3 end_I = attachments_B.empty()
                                ? quads[j].getBodyOriginLocation(state)
                                : quads[j].findStationLocationInGround(state, attachments_B[j]);
  return end_I - payload.findStationLocationInGround(state, anchors_P[j]);
}

SimTK::Vec3 SimbodySystem::CableVectorRate(const SimTK::State& state, int j) const {
  const SimTK::Vec3 end_I = attachments_B.empty()
                                ? quads[j].getBodyOriginVelocity(state)
                                : quads[j].findStationVelocityInGround(state, attachments_B[j]);
  return end_I - payload.findStationVelocityInGround(state, anchors_P[j]);
}

SimTK::Vec3 SimbodySystem::CableVectorAcceleration(const SimTK::State& state, int j) const {
  const SimTK::Vec3 end_I =
      attachments_B.empty() ? quads[j].getBodyOriginAcceleration(state)
                            : quads[j].findStationAccelerationInGround(state, attachments_B[j]);
  return end_I - payload.findStationAccelerationInGround(state, anchors_P[j]);
}

void SetFreeBody(const SimTK::MobilizedBody::Free& body, const Eigen::Quaterniond& q_IB,
                 const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I,
                 const Eigen::Vector3d& w_B, SimTK::State* state) {
  const Eigen::Quaterniond q = q_IB.normalized();
  body.setQ(*state, SimTK::Vec7(q.w(), q.x(), q.y(), q.z(), p_I.x(), p_I.y(), p_I.z()));
  const Eigen::Vector3d w_I = q.toRotationMatrix() * w_B;
  body.setU(*state, SimTK::Vec6(w_I.x(), w_I.y(), w_I.z(), v_I.x(), v_I.y(), v_I.z()));
}

}  // namespace slung::plant::simbody_internal
