#include <algorithm>
#include <vector>

#include "simbody_slung_load_plant_impl.h"

// The Simbody system of SimbodySlungLoadPlant: bodies, rods and the force
// elements for the inputs and the elastic cables (class comment of
// SimbodySlungLoadPlant).

namespace slung::plant {
namespace simbody_internal {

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
              std::vector<SimTK::MobilizedBody> quads)
      : inputs_(inputs), payload_(payload), quads_(std::move(quads)) {}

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
      const SimTK::Rotation& R_Ij = quads_[j].getBodyRotation(state);
      const SimTK::Vec3 tau_B(in[n + 3 * j], in[n + 3 * j + 1], in[n + 3 * j + 2]);
      const SimTK::Vec3 dist_I(in[4 * n + 6 + 3 * j], in[4 * n + 7 + 3 * j],
                               in[4 * n + 8 + 3 * j]);
      // Lift along body −z: f_L,j = −f_j R_Ij e3.
      const SimTK::Vec3 lift_I = -in[j] * (R_Ij * SimTK::Vec3(0, 0, 1));
      quads_[j].applyBodyForce(state, SimTK::SpatialVec(R_Ij * tau_B, lift_I + dist_I),
                               body_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::Measure_<SimTK::Vector>::Variable inputs_;
  SimTK::MobilizedBody payload_;
  std::vector<SimTK::MobilizedBody> quads_;
};

// =============================================================================
// Elastic cables
// =============================================================================

struct ElasticCable {
  SimTK::Vec3 anchor_P;
  SimTK::Vec3 attachment_B;
  double length_m;
};

}  // namespace

CableSpan CalcCableSpan(const SimTK::State& state, const SimTK::MobilizedBody& payload,
                        const SimTK::MobilizedBody& quad, const SimTK::Vec3& anchor_P,
                        const SimTK::Vec3& attachment_B, bool with_rate) {
  CableSpan k;
  k.L_I = quad.findStationLocationInGround(state, attachment_B) -
          payload.findStationLocationInGround(state, anchor_P);
  k.d = k.L_I.norm();
  if (with_rate && k.d > 0.0) {
    const SimTK::Vec3 Ldot_I = quad.findStationVelocityInGround(state, attachment_B) -
                               payload.findStationVelocityInGround(state, anchor_P);
    k.d_dot = SimTK::dot(k.L_I, Ldot_I) / k.d;
  }
  return k;
}

double ElasticTension(const CableSpan& k, double length_m, double stiffness, double damping) {
  if (k.d <= length_m) return 0.0;
  return std::max(0.0, stiffness * (k.d - length_m) + damping * k.d_dot);
}

namespace {

class ElasticCableForces : public SimTK::Force::Custom::Implementation {
 public:
  ElasticCableForces(SimTK::MobilizedBody payload, std::vector<SimTK::MobilizedBody> quads,
                     std::vector<ElasticCable> cables, double stiffness, double damping)
      : payload_(payload),
        quads_(std::move(quads)),
        cables_(std::move(cables)),
        stiffness_(stiffness),
        damping_(damping) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    for (std::size_t j = 0; j < cables_.size(); ++j) {
      const ElasticCable& c = cables_[j];
      const CableSpan k = CalcCableSpan(state, payload_, quads_[j], c.anchor_P,
                                        c.attachment_B, /*with_rate=*/true);
      const double T = ElasticTension(k, c.length_m, stiffness_, damping_);
      if (T == 0.0) continue;
      const SimTK::Vec3 F_I = (T / k.d) * k.L_I;  // pulls the payload anchor toward the quad
      payload_.applyForceToBodyPoint(state, c.anchor_P, F_I, body_forces);
      quads_[j].applyForceToBodyPoint(state, c.attachment_B, -F_I, body_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    double e = 0.0;
    for (std::size_t j = 0; j < cables_.size(); ++j) {
      const ElasticCable& c = cables_[j];
      const CableSpan k = CalcCableSpan(state, payload_, quads_[j], c.anchor_P,
                                        c.attachment_B, /*with_rate=*/false);
      if (k.d > c.length_m) e += 0.5 * stiffness_ * (k.d - c.length_m) * (k.d - c.length_m);
    }
    return e;
  }

 private:
  SimTK::MobilizedBody payload_;
  std::vector<SimTK::MobilizedBody> quads_;
  std::vector<ElasticCable> cables_;
  double stiffness_;
  double damping_;
};

SimTK::Inertia ToInertia(const Eigen::Matrix3d& J) {
  return SimTK::Inertia(J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2));
}

}  // namespace
}  // namespace simbody_internal

// =============================================================================
// The system
// =============================================================================

using simbody_internal::ElasticCable;
using simbody_internal::ElasticCableForces;
using simbody_internal::InputForces;
using simbody_internal::InputSize;
using simbody_internal::ToInertia;
using simbody_internal::ToVec3;

SimbodySlungLoadPlant::Impl::Impl(const SlungLoadDescription& d)
    : matter(system),
      forces(system),
      inputs(forces, SimTK::Stage::Dynamics, SimTK::Vector(InputSize(d.num_quads()), 0.0)) {
  const int n = d.num_quads();
  SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, 0, d.gravity_mps2));
  const SimTK::Body::Rigid payload_body(SimTK::MassProperties(
      d.payload_mass_kg, SimTK::Vec3(0), ToInertia(d.payload_inertia_P_kgm2)));
  payload = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), payload_body,
                                       SimTK::Transform());
  std::vector<SimTK::MobilizedBody> quad_handles;
  std::vector<ElasticCable> cables;
  for (int j = 0; j < n; ++j) {
    const QuadrotorDescription& q = d.quads[j];
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(q.mass_kg, SimTK::Vec3(0), ToInertia(q.inertia_B_kgm2)));
    quads.push_back(SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body,
                                               SimTK::Transform()));
    quad_handles.push_back(quads.back());
    anchors_P.push_back(ToVec3(q.anchor_P_m));
    attachments_B.push_back(ToVec3(q.attachment_B_m));
    cables.push_back({anchors_P.back(), attachments_B.back(), q.cable_length_m});
    if (d.cable_model == CableModel::kInextensible) {
      rods.emplace_back(payload, anchors_P.back(), quads.back(), attachments_B.back(),
                        q.cable_length_m);
    }
  }
  SimTK::Force::Custom(forces, new InputForces(inputs, payload, quad_handles));
  if (d.cable_model == CableModel::kElastic) {
    SimTK::Force::Custom(forces, new ElasticCableForces(payload, quad_handles, cables,
                                                        d.cable_stiffness_N_per_m,
                                                        d.cable_damping_Ns_per_m));
  }
  system.realizeTopology();
  const SimTK::State& s = system.getDefaultState();
  nq = s.getNQ();
  nu = s.getNU();
}

}  // namespace slung::plant
