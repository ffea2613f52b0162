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

void SimbodySlungLoadPlant::SetState(Context* context, const SlungLoadState& state) const {
  Scratch& scratch = BeginSetState(context, state);
  std::vector<Eigen::Vector3d> p_I, v_I;
  CalcQuadKinematics(state, &p_I, &v_I);
  for (int j = 0; j < num_quads(); ++j) {
    simbody_internal::SetFreeBody(SimTK::MobilizedBody::Free::downcast(impl_->quads[j]),
                                  state.q_Ij[j], p_I[j], v_I[j], state.w_Ij_B_radps[j],
                                  &scratch.state);
  }
  WriteBack(scratch, context);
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

bool SimbodySlungLoadPlant::ProjectState(Context* context, double tolerance,
                                         Eigen::VectorXd* error_estimate) const {
  Scratch& scratch = Prepare(*context, nullptr);
  SimTK::State& st = scratch.state;
  const Impl& m = *impl_;
  SimTK::ProjectOptions options(tolerance);
  options.setOption(SimTK::ProjectOptions::DontThrow);
  if (error_estimate != nullptr) options.setOption(SimTK::ProjectOptions::LocalOnly);
  SimTK::Vector q_err, u_err;  // empty: no error-estimate projection
  if (error_estimate != nullptr) {
    q_err.resize(m.nq);
    u_err.resize(m.nu);
    for (int i = 0; i < m.nq; ++i) q_err[i] = (*error_estimate)(i);
    for (int i = 0; i < m.nu; ++i) u_err[i] = (*error_estimate)(m.nq + i);
  }
  SimTK::ProjectResults results;
  m.system.realize(st, SimTK::Stage::Position);
  m.system.projectQ(st, q_err, options, results);
  if (results.getExitStatus() != SimTK::ProjectResults::Succeeded) return false;
  m.system.realize(st, SimTK::Stage::Velocity);
  m.system.projectU(st, u_err, options, results);
  if (results.getExitStatus() != SimTK::ProjectResults::Succeeded) return false;
  WriteBack(scratch, context);
  if (error_estimate != nullptr) {
    for (int i = 0; i < m.nq; ++i) (*error_estimate)(i) = q_err[i];
    for (int i = 0; i < m.nu; ++i) (*error_estimate)(m.nq + i) = u_err[i];
  }
  return true;
}

double SimbodySlungLoadPlant::CableDistance(const Context& context, int j) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Position);
  return impl_->Span(st, j, /*with_rate=*/false).d;
}

double SimbodySlungLoadPlant::CableDistanceRate(const Context& context, int j) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  return impl_->Span(st, j, /*with_rate=*/true).d_dot;
}

}  // namespace slung::plant
