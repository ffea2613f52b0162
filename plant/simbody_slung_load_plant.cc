#include "simbody_slung_load_plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "number_format.h"
#include "simbody_slung_load_plant_impl.h"

namespace slung::plant {

using simbody_internal::CableSpan;
using simbody_internal::CalcCableSpan;
using simbody_internal::ElasticTension;
using simbody_internal::PackInputs;
using simbody_internal::ToEigen;

// =============================================================================
// Construction and the Simbody scratch state
// =============================================================================

SimbodySlungLoadPlant::SimbodySlungLoadPlant(std::string name, SlungLoadDescription description)
    : SlungLoadPlantBase(std::move(name), std::move(description)),
      impl_(std::make_unique<Impl>(this->description())) {
  const int n = num_quads();
  DeclareContinuousState(Eigen::VectorXd::Zero(impl_->nq + impl_->nu));
  scratch_ = DeclareScratchEntry<std::shared_ptr<Scratch>>("Simbody state", [this] {
    auto scratch = std::make_shared<Scratch>();
    scratch->state = impl_->system.getDefaultState();
    return scratch;
  });
  if (this->description().cable_model != CableModel::kInextensible) return;
  DeclareDiscreteState(Eigen::VectorXd::Ones(n));
  DeclareCableWitnesses();
}

SimbodySlungLoadPlant::~SimbodySlungLoadPlant() = default;

void SimbodySlungLoadPlant::SetDefaultState(Context* context) const {
  SetState(context, SlungLoadState::AtRest(num_quads()));
}

SimbodySlungLoadPlant::Scratch& SimbodySlungLoadPlant::GetScratch(const Context& context) const {
  return *scratch_.GetMutableScratch(context);
}

SimbodySlungLoadPlant::Scratch& SimbodySlungLoadPlant::Prepare(const Context& context,
                                                               const SlungLoadInput* input) const {
  Scratch& scratch = GetScratch(context);
  SimTK::State& st = scratch.state;
  if (description().cable_model == CableModel::kInextensible) {
    const Eigen::VectorXd& mode = context.get_discrete_state(kCableModeGroup);
    for (int j = 0; j < num_quads(); ++j) {
      const bool taut = mode(j) > 0.5;
      const SimTK::Constraint::Rod& rod = impl_->rods[j];
      if (taut && rod.isDisabled(st)) rod.enable(st);
      if (!taut && !rod.isDisabled(st)) rod.disable(st);
    }
  }
  // Rewriting q or u invalidates Simbody's cache, so only write what changed.
  const Eigen::VectorXd& x = context.get_continuous_state();
  const int nq = impl_->nq;
  const int nu = impl_->nu;
  bool q_same = true;
  for (int i = 0; i < nq && q_same; ++i) q_same = st.getQ()[i] == x(i);
  if (!q_same) {
    SimTK::Vector& q = st.updQ();
    for (int i = 0; i < nq; ++i) q[i] = x(i);
  }
  bool u_same = true;
  for (int i = 0; i < nu && u_same; ++i) u_same = st.getU()[i] == x(nq + i);
  if (!u_same) {
    SimTK::Vector& u = st.updU();
    for (int i = 0; i < nu; ++i) u[i] = x(nq + i);
  }
  if (input != nullptr) {
    const SimTK::Vector packed = PackInputs(*input, num_quads());
    const SimTK::Vector& current = impl_->inputs.getValue(st);
    bool same = current.size() == packed.size();
    for (int i = 0; i < packed.size() && same; ++i) same = current[i] == packed[i];
    if (!same) impl_->inputs.setValue(st, packed);
  }
  return scratch;
}

void SimbodySlungLoadPlant::WriteBack(const Scratch& scratch, Context* context) const {
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  const SimTK::Vector& q = scratch.state.getQ();
  const SimTK::Vector& u = scratch.state.getU();
  for (int i = 0; i < impl_->nq; ++i) x(i) = q[i];
  for (int i = 0; i < impl_->nu; ++i) x(impl_->nq + i) = u[i];
}

// =============================================================================
// State
// =============================================================================

SlungLoadState SimbodySlungLoadPlant::GetState(const Context& context) const {
  const int n = num_quads();
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  const Impl& m = *impl_;
  auto quaternion = [&](const SimTK::MobilizedBody::Free& body) {
    const SimTK::Vec7& q = body.getQ(st);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  };
  SlungLoadState s = SlungLoadState::AtRest(n);
  const SimTK::Rotation& R_IP = m.payload.getBodyRotation(st);
  s.p_IP_I_m = ToEigen(m.payload.getBodyOriginLocation(st));
  s.q_IP = quaternion(m.payload);
  s.v_IP_I_mps = ToEigen(m.payload.getBodyOriginVelocity(st));
  s.w_IP_P_radps = ToEigen(~R_IP * m.payload.getBodyAngularVelocity(st));
  for (int j = 0; j < n; ++j) {
    const SimTK::MobilizedBody::Free& quad = m.quads[j];
    const SimTK::Vec3 L_I = quad.findStationLocationInGround(st, m.attachments_B[j]) -
                            m.payload.findStationLocationInGround(st, m.anchors_P[j]);
    const SimTK::Vec3 Ldot_I = quad.findStationVelocityInGround(st, m.attachments_B[j]) -
                               m.payload.findStationVelocityInGround(st, m.anchors_P[j]);
    s.cable_tip_I_m[j] = Eigen::Vector2d(L_I[0], L_I[1]);
    s.cable_tip_velocity_I_mps[j] = Eigen::Vector2d(Ldot_I[0], Ldot_I[1]);
    s.q_Ij[j] = quaternion(quad);
    s.w_Ij_B_radps[j] = ToEigen(~quad.getBodyRotation(st) * quad.getBodyAngularVelocity(st));
  }
  return s;
}

void SimbodySlungLoadPlant::SetState(Context* context, const SlungLoadState& state) const {
  const int n = num_quads();
  auto check_size = [&](const std::string& field, std::size_t size) {
    if (static_cast<int>(size) != n) {
      throw std::invalid_argument("SlungLoadState." + field + " has " + std::to_string(size) +
                                  " entries; plant '" + name() + "' has " + std::to_string(n) +
                                  " quadrotors: give one per quadrotor");
    }
  };
  check_size("cable_tip_I_m", state.cable_tip_I_m.size());
  check_size("cable_tip_velocity_I_mps", state.cable_tip_velocity_I_mps.size());
  check_size("q_Ij", state.q_Ij.size());
  check_size("w_Ij_B_radps", state.w_Ij_B_radps.size());
  for (int j = 0; j < n; ++j) {
    const double l = description().quads[j].cable_length_m;
    const double r = state.cable_tip_I_m[j].norm();
    if (!(r < l)) {
      throw std::invalid_argument("SlungLoadState.cable_tip_I_m for cable " + std::to_string(j + 1) +
                                  ": |r_j| = " + FormatNumber(r) +
                                  " m >= cable length l_j = " + FormatNumber(l) +
                                  " m; give |r_j| < l_j (cable above the horizontal)");
    }
  }
  std::vector<Eigen::Vector3d> p_I, v_I;
  CalcQuadKinematics(state, &p_I, &v_I);

  if (description().cable_model == CableModel::kInextensible) {
    context->get_mutable_discrete_state(kCableModeGroup).setOnes();
  }
  SimTK::State& st = Prepare(*context, nullptr).state;
  auto set_body = [&](const SimTK::MobilizedBody::Free& body, const Eigen::Quaterniond& q_in,
                      const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                      const Eigen::Vector3d& w_B) {
    const Eigen::Quaterniond q = q_in.normalized();
    body.setQ(st, SimTK::Vec7(q.w(), q.x(), q.y(), q.z(), p.x(), p.y(), p.z()));
    const Eigen::Vector3d w_I = q.toRotationMatrix() * w_B;
    body.setU(st, SimTK::Vec6(w_I.x(), w_I.y(), w_I.z(), v.x(), v.y(), v.z()));
  };
  set_body(impl_->payload, state.q_IP, state.p_IP_I_m, state.v_IP_I_mps, state.w_IP_P_radps);
  for (int j = 0; j < n; ++j) {
    set_body(impl_->quads[j], state.q_Ij[j], p_I[j], v_I[j], state.w_Ij_B_radps[j]);
  }
  WriteBack(GetScratch(*context), context);
}

// =============================================================================
// Dynamics
// =============================================================================

SlungLoadAcceleration SimbodySlungLoadPlant::CalcAcceleration(const Context& context,
                                                              const SlungLoadInput& input) const {
  const int n = num_quads();
  if (static_cast<int>(input.thrust_N.size()) != n ||
      static_cast<int>(input.torque_B_Nm.size()) != n ||
      static_cast<int>(input.quad_disturbance_force_I_N.size()) != n) {
    throw std::invalid_argument("SlungLoadInput: thrust_N, torque_B_Nm and "
                                "quad_disturbance_force_I_N need " + std::to_string(n) +
                                " entries each (one per quadrotor of plant '" + name() + "')");
  }
  SimTK::State& st = Prepare(context, &input).state;
  const Impl& m = *impl_;
  m.system.realize(st, SimTK::Stage::Acceleration);
  SlungLoadAcceleration a;
  const SimTK::Rotation& R_IP = m.payload.getBodyRotation(st);
  a.a_IP_I_mps2 = ToEigen(m.payload.getBodyOriginAcceleration(st));
  // d/dt(R_PI ω_I) = R_PI ω̇_I because ω × ω = 0.
  a.alpha_IP_P_radps2 = ToEigen(~R_IP * m.payload.getBodyAngularAcceleration(st));
  a.rddot_I_mps2.resize(n);
  a.a_Ij_I_mps2.resize(n);
  a.alpha_Ij_B_radps2.resize(n);
  a.tension_N.resize(n);
  for (int j = 0; j < n; ++j) {
    const SimTK::MobilizedBody::Free& quad = m.quads[j];
    const SimTK::Vec3 Lddot_I = quad.findStationAccelerationInGround(st, m.attachments_B[j]) -
                                m.payload.findStationAccelerationInGround(st, m.anchors_P[j]);
    a.rddot_I_mps2[j] = Eigen::Vector2d(Lddot_I[0], Lddot_I[1]);
    a.a_Ij_I_mps2[j] = ToEigen(quad.getBodyOriginAcceleration(st));
    a.alpha_Ij_B_radps2[j] =
        ToEigen(~quad.getBodyRotation(st) * quad.getBodyAngularAcceleration(st));
    if (description().cable_model == CableModel::kInextensible) {
      const SimTK::Constraint::Rod& rod = m.rods[j];
      a.tension_N[j] = rod.isDisabled(st) ? 0.0 : std::max(0.0, rod.getRodTension(st));
    } else {
      const CableSpan k = CalcCableSpan(st, m.payload, quad, m.anchors_P[j], m.attachments_B[j],
                                        /*with_rate=*/true);
      a.tension_N[j] = ElasticTension(k, description().quads[j].cable_length_m,
                                      description().cable_stiffness_N_per_m,
                                      description().cable_damping_Ns_per_m);
    }
  }
  return a;
}

void SimbodySlungLoadPlant::DoCalcTimeDerivatives(const Context& context,
                                                  Eigen::VectorXd* xdot) const {
  const SlungLoadInput input = EvalInputs(context);
  SimTK::State& st = Prepare(context, &input).state;
  impl_->system.realize(st, SimTK::Stage::Acceleration);
  const SimTK::Vector& qdot = st.getQDot();
  const SimTK::Vector& udot = st.getUDot();
  for (int i = 0; i < impl_->nq; ++i) (*xdot)(i) = qdot[i];
  for (int i = 0; i < impl_->nu; ++i) (*xdot)(impl_->nq + i) = udot[i];
}

std::vector<bool> SimbodySlungLoadPlant::CableTaut(const Context& context) const {
  const int n = num_quads();
  std::vector<bool> taut(n);
  for (int j = 0; j < n; ++j) {
    if (description().cable_model == CableModel::kInextensible) {
      taut[j] = context.get_discrete_state(kCableModeGroup)(j) > 0.5;
    } else {
      taut[j] = CableDistance(context, j) > description().quads[j].cable_length_m;
    }
  }
  return taut;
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

// =============================================================================
// Cable and body queries
// =============================================================================

std::vector<double> SimbodySlungLoadPlant::CalcSignedTension(const Context& context,
                                                             const SlungLoadInput& input) const {
  if (description().cable_model == CableModel::kElastic) {
    return CalcAcceleration(context, input).tension_N;
  }
  SimTK::State& st = Prepare(context, &input).state;
  impl_->system.realize(st, SimTK::Stage::Acceleration);
  std::vector<double> tension(num_quads(), 0.0);
  for (int j = 0; j < num_quads(); ++j) {
    const SimTK::Constraint::Rod& rod = impl_->rods[j];
    if (!rod.isDisabled(st)) tension[j] = rod.getRodTension(st);
  }
  return tension;
}

double SimbodySlungLoadPlant::CableDistance(const Context& context, int j) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Position);
  return CalcCableSpan(st, impl_->payload, impl_->quads.at(j), impl_->anchors_P[j],
                       impl_->attachments_B[j], /*with_rate=*/false)
      .d;
}

double SimbodySlungLoadPlant::CableDistanceRate(const Context& context, int j) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  return CalcCableSpan(st, impl_->payload, impl_->quads.at(j), impl_->anchors_P[j],
                       impl_->attachments_B[j], /*with_rate=*/true)
      .d_dot;
}

Eigen::Vector3d SimbodySlungLoadPlant::CalcLinearMomentum(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  Eigen::Vector3d p =
      description().payload_mass_kg * ToEigen(impl_->payload.getBodyOriginVelocity(st));
  for (int j = 0; j < num_quads(); ++j) {
    p += description().quads[j].mass_kg * ToEigen(impl_->quads[j].getBodyOriginVelocity(st));
  }
  return p;
}

double SimbodySlungLoadPlant::CalcEnergy(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  // Force elements report their potential energy at Stage::Dynamics.
  impl_->system.realize(st, SimTK::Stage::Dynamics);
  // UniformGravity's potential is −m g·p_I (zero at the origin), the NED −g m z.
  return impl_->system.calcEnergy(st);
}

void SimbodySlungLoadPlant::CalcQuadKinematics(const Context& context,
                                               std::vector<Eigen::Vector3d>* p_Ij_I_m,
                                               std::vector<Eigen::Vector3d>* v_Ij_I_mps) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  p_Ij_I_m->resize(num_quads());
  v_Ij_I_mps->resize(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    (*p_Ij_I_m)[j] = ToEigen(impl_->quads[j].getBodyOriginLocation(st));
    (*v_Ij_I_mps)[j] = ToEigen(impl_->quads[j].getBodyOriginVelocity(st));
  }
}

}  // namespace slung::plant
