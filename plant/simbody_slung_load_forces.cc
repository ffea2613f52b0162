#include <algorithm>
#include <vector>

#include "simbody_slung_load_plant_impl.h"

// The Simbody system of SimbodySlungLoadPlant: the quadrotors as free bodies,
// the rods and the elastic cables' force element (class comment of
// SimbodySlungLoadPlant).

namespace slung::plant {
namespace simbody_internal {

namespace {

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


}  // namespace
}  // namespace simbody_internal

// =============================================================================
// The system
// =============================================================================

using simbody_internal::ElasticCable;
using simbody_internal::ElasticCableForces;
using simbody_internal::ToInertia;
using simbody_internal::ToVec3;

SimbodySlungLoadPlant::Impl::Impl(const SlungLoadDescription& d)
    : SimbodySystem(d), description(d) {
  std::vector<ElasticCable> cables;
  for (const QuadrotorDescription& q : d.quads) {
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(q.mass_kg, SimTK::Vec3(0), ToInertia(q.inertia_B_kgm2)));
    quads.push_back(SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body,
                                               SimTK::Transform()));
    anchors_P.push_back(ToVec3(q.anchor_P_m));
    attachments_B.push_back(ToVec3(q.attachment_B_m));
    cables.push_back({anchors_P.back(), attachments_B.back(), q.cable_length_m});
    if (d.cable_model == CableModel::kInextensible) {
      rods.emplace_back(payload, anchors_P.back(), quads.back(), attachments_B.back(),
                        q.cable_length_m);
    }
  }
  AddInputForces();
  if (d.cable_model == CableModel::kElastic) {
    SimTK::Force::Custom(forces, new ElasticCableForces(payload, quads, cables,
                                                        d.cable_stiffness_N_per_m,
                                                        d.cable_damping_Ns_per_m));
  }
  RealizeTopology();
}

}  // namespace slung::plant
