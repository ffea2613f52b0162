#include "simbody_slung_load_plant.h"

#include <vector>

#include "simbody_slung_load_plant_impl.h"

namespace slung::plant {

using simbody_internal::CableSpan;
using simbody_internal::CalcCableSpan;
using simbody_internal::ElasticTension;

// =============================================================================
// The formulation's part of the Simbody system
// =============================================================================

void SimbodySlungLoadPlant::Impl::SetCableModes(const Eigen::VectorXd& mode,
                                                SimTK::State* state) const {
  for (int j = 0; j < static_cast<int>(rods.size()); ++j) {
    const bool taut = mode(j) > 0.5;
    const SimTK::Constraint::Rod& rod = rods[j];
    if (taut && rod.isDisabled(*state)) rod.enable(*state);
    if (!taut && !rod.isDisabled(*state)) rod.disable(*state);
  }
}

std::vector<double> SimbodySlungLoadPlant::Impl::CalcSignedTensions(
    const SimTK::State& state) const {
  const int n = description.num_quads();
  std::vector<double> tension(n, 0.0);
  for (int j = 0; j < n; ++j) {
    if (description.cable_model == CableModel::kInextensible) {
      const SimTK::Constraint::Rod& rod = rods[j];
      if (!rod.isDisabled(state)) tension[j] = rod.getRodTension(state);
    } else {
      tension[j] = ElasticTension(Span(state, j, /*with_rate=*/true),
                                  description.quads[j].cable_length_m,
                                  description.cable_stiffness_N_per_m,
                                  description.cable_damping_Ns_per_m);
    }
  }
  return tension;
}

Eigen::Quaterniond SimbodySlungLoadPlant::Impl::QuadQuaternion(const SimTK::State& state,
                                                               int j) const {
  const SimTK::Vec7& q = SimTK::MobilizedBody::Free::downcast(quads[j]).getQ(state);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

double SimbodySlungLoadPlant::Impl::CableDistance(const SimTK::State& state, int j) const {
  system.realize(state, SimTK::Stage::Position);
  return Span(state, j, /*with_rate=*/false).d;
}

double SimbodySlungLoadPlant::Impl::CableDistanceRate(const SimTK::State& state, int j) const {
  system.realize(state, SimTK::Stage::Velocity);
  return Span(state, j, /*with_rate=*/true).d_dot;
}

CableSpan SimbodySlungLoadPlant::Impl::Span(const SimTK::State& state, int j,
                                            bool with_rate) const {
  return CalcCableSpan(state, payload, quads.at(j), anchors_P[j], attachments_B[j], with_rate);
}

// =============================================================================
// The plant
// =============================================================================

SimbodySlungLoadPlant::SimbodySlungLoadPlant(std::string name, SlungLoadDescription description)
    : SimbodyPlantBase(std::move(name), std::move(description)),
      impl_(std::make_unique<Impl>(this->description())) {
  DeclareSimbodyState(impl_.get());
}

SimbodySlungLoadPlant::~SimbodySlungLoadPlant() = default;

void SimbodySlungLoadPlant::DoSetQuadrotors(const SlungLoadState& state, Scratch* scratch) const {
  std::vector<Eigen::Vector3d> p_I, v_I;
  CalcQuadKinematics(state, &p_I, &v_I);
  for (int j = 0; j < num_quads(); ++j) {
    simbody_internal::SetFreeBody(SimTK::MobilizedBody::Free::downcast(impl_->quads[j]),
                                  state.q_Ij[j], p_I[j], v_I[j], state.w_Ij_B_radps[j],
                                  &scratch->state);
  }
}

double SimbodySlungLoadPlant::CalcElasticEnergy(const Context& context) const {
  if (description().cable_model != CableModel::kElastic) return 0.0;
  double e = 0.0;
  for (int j = 0; j < num_quads(); ++j) {
    const double stretch = CableDistance(context, j) - description().quads[j].cable_length_m;
    if (stretch > 0.0) e += 0.5 * description().cable_stiffness_N_per_m * stretch * stretch;
  }
  return e;
}

}  // namespace slung::plant
