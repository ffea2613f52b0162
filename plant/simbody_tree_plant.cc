#include "simbody_tree_plant.h"

#include <cmath>
#include <stdexcept>

#include "number_format.h"
#include "simbody_tree_impl.h"

namespace slung::plant {

using simbody_internal::ToEigen;
using simbody_internal::ToInertia;
using simbody_internal::ToVec3;

namespace {

// The cable ends at the quad CM on a Ball; attachment offsets and elastic
// cables are outside the tree model.
const SlungLoadDescription& CheckTreeDescription(const SlungLoadDescription& d) {
  if (d.cable_model != CableModel::kInextensible) {
    throw std::invalid_argument(
        "cable.model = \"elastic\" is not modelled by plant = \"simbody-tree\" (rigid cables "
        "only); use plant = \"simbody\" for elastic cables");
  }
  for (int j = 0; j < d.num_quads(); ++j) {
    const Eigen::Vector3d& a = d.quads[j].attachment_B_m;
    if (a.norm() > 0.0) {
      throw std::invalid_argument(
          "quadrotor[" + std::to_string(j + 1) + "].attachment_m = " + FormatVector(a) +
          " is not modelled by plant = \"simbody-tree\" (the cable ends at the quad CM); set it "
          "to [0, 0, 0] (and attachment.below_cm_m = 0) or use plant = \"simbody\"");
    }
  }
  return d;
}

}  // namespace

// =============================================================================
// The formulation's part of the Simbody system
// =============================================================================

SimbodyTreePlant::Impl::Impl(const SlungLoadDescription& d) : SimbodySystem(d) {
  // The slider's x axis is the link's −z (the cable direction): Ry(90°) x = −z.
  const SimTK::Transform X_link_slider(SimTK::Rotation(M_PI / 2, SimTK::YAxis), SimTK::Vec3(0));
  for (const QuadrotorDescription& q : d.quads) {
    anchors_P.push_back(ToVec3(q.anchor_P_m));
    lengths_m.push_back(q.cable_length_m);
    links.emplace_back(payload, SimTK::Transform(SimTK::Rotation(), anchors_P.back()),
                       SimTK::Body::Massless(), SimTK::Transform());
    // The tip carries the quad's mass as a point at its CM.
    const SimTK::Body::Rigid point(
        SimTK::MassProperties(q.mass_kg, SimTK::Vec3(0), SimTK::Inertia(0)));
    sliders.emplace_back(links.back(), X_link_slider, point, SimTK::Transform());
    sliders.back().setDefaultLength(q.cable_length_m);
    quads.push_back(sliders.back());
  }
  // The quad's rotation, on a Ball from Ground at the origin: with the cable
  // at the CM no cable force acts on it, so R_Ij is integrated in ground
  // coordinates (constant while ω_j = 0, as on the constraint plant's Free
  // quads), not as the product payload × Universal × relative rotation.
  // Simbody wants a mass beside an inertia: m_j at the fixed origin, where
  // gravity does no work and adds no energy (z = 0).
  for (const QuadrotorDescription& q : d.quads) {
    const SimTK::Body::Rigid rotor(
        SimTK::MassProperties(q.mass_kg, SimTK::Vec3(0), ToInertia(q.inertia_B_kgm2)));
    rotors.push_back(SimTK::MobilizedBody::Ball(matter.Ground(), SimTK::Transform(), rotor,
                                                SimTK::Transform()));
  }
  AddInputForces();
  RealizeTopology();
  const SimTK::State& s = system.getDefaultState();
  for (const auto& slider : sliders) {
    rho_q.push_back(slider.getFirstQIndex(s));
    rho_u.push_back(slider.getFirstUIndex(s));
  }
  quaternion_q.push_back(payload.getFirstQIndex(s));
  for (const auto& rotor : rotors) quaternion_q.push_back(rotor.getFirstQIndex(s));
}

void SimbodyTreePlant::Impl::SetCableModes(const Eigen::VectorXd& mode,
                                           SimTK::State* state) const {
  for (int j = 0; j < static_cast<int>(sliders.size()); ++j) {
    const bool taut = mode(j) > 0.5;
    const SimTK::MobilizedBody::Slider& slider = sliders[j];
    if (taut && !slider.isLocked(*state)) slider.lockAt(*state, 0.0, SimTK::Motion::Velocity);
    if (!taut && slider.isLocked(*state)) slider.unlock(*state);
  }
}

std::vector<double> SimbodyTreePlant::Impl::CalcSignedTensions(const SimTK::State& state) const {
  SimTK::Vector motion_forces;
  matter.findMotionForces(state, motion_forces);
  std::vector<double> tension(sliders.size(), 0.0);
  for (std::size_t j = 0; j < sliders.size(); ++j) {
    // Simbody reports the lock force as the force the motion needs: +T_j on ρ_j.
    if (sliders[j].isLocked(state)) tension[j] = motion_forces[rho_u[j]];
  }
  return tension;
}

Eigen::Quaterniond SimbodyTreePlant::Impl::QuadQuaternion(const SimTK::State& state,
                                                          int j) const {
  const SimTK::Vec4& q = SimTK::MobilizedBody::Ball::downcast(rotors[j]).getQ(state);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

double SimbodyTreePlant::Impl::CableDistance(const SimTK::State& state, int j) const {
  return state.getQ()[rho_q.at(j)];
}

double SimbodyTreePlant::Impl::CableDistanceRate(const SimTK::State& state, int j) const {
  return state.getU()[rho_u.at(j)];
}

// =============================================================================
// The plant
// =============================================================================

SimbodyTreePlant::SimbodyTreePlant(std::string name, SlungLoadDescription description)
    : SimbodyPlantBase(std::move(name), std::move(description)),
      impl_(std::make_unique<Impl>(CheckTreeDescription(this->description()))) {
  DeclareSimbodyState(impl_.get());
}

SimbodyTreePlant::~SimbodyTreePlant() = default;

bool SimbodyTreePlant::ProjectState(Context* context, double,
                                    Eigen::VectorXd* error_estimate) const {
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  for (const int i : impl_->quaternion_q) {
    const double norm = x.segment<4>(i).norm();
    if (!(norm > 0.0)) return false;
    x.segment<4>(i) /= norm;
    if (error_estimate != nullptr) {
      const Eigen::Vector4d q = x.segment<4>(i);
      error_estimate->segment<4>(i) -= q.dot(error_estimate->segment<4>(i)) * q;
    }
  }
  return true;
}

}  // namespace slung::plant
