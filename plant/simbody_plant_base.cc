#include "simbody_plant_base.h"

#include <algorithm>
#include <stdexcept>

#include "number_format.h"
#include "simbody_plant_base_impl.h"

namespace slung::plant {

using simbody_internal::PackInputs;
using simbody_internal::SimbodySystem;
using simbody_internal::ToEigen;

// =============================================================================
// Construction and the Simbody scratch state
// =============================================================================

SimbodyPlantBase::SimbodyPlantBase(std::string name, SlungLoadDescription description)
    : SlungLoadPlantBase(std::move(name), std::move(description)) {}

SimbodyPlantBase::~SimbodyPlantBase() = default;

void SimbodyPlantBase::DeclareSimbodyState(const SimbodySystem* system) {
  system_ = system;
  DeclareContinuousState(Eigen::VectorXd::Zero(system->nq + system->nu));
  scratch_ = DeclareScratchEntry<std::shared_ptr<Scratch>>("Simbody state", [this] {
    auto scratch = std::make_shared<Scratch>();
    scratch->state = system_->system.getDefaultState();
    return scratch;
  });
  if (description().cable_model != CableModel::kInextensible) return;
  DeclareDiscreteState(Eigen::VectorXd::Ones(num_quads()));
  DeclareCableWitnesses();
}

void SimbodyPlantBase::SetDefaultState(Context* context) const {
  SetState(context, SlungLoadState::AtRest(num_quads()));
}

SimbodyPlantBase::Scratch& SimbodyPlantBase::GetScratch(const Context& context) const {
  return *scratch_.GetMutableScratch(context);
}

SimbodyPlantBase::Scratch& SimbodyPlantBase::Prepare(const Context& context,
                                                     const SlungLoadInput* input) const {
  Scratch& scratch = GetScratch(context);
  SimTK::State& st = scratch.state;
  if (description().cable_model == CableModel::kInextensible) {
    system_->SetCableModes(context.get_discrete_state(kCableModeGroup), &st);
  }
  // Rewriting q or u invalidates Simbody's cache, so only write what changed.
  const Eigen::VectorXd& x = context.get_continuous_state();
  const int nq = system_->nq;
  const int nu = system_->nu;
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
    const SimTK::Vector& current = system_->inputs.getValue(st);
    bool same = current.size() == packed.size();
    for (int i = 0; i < packed.size() && same; ++i) same = current[i] == packed[i];
    if (!same) system_->inputs.setValue(st, packed);
  }
  return scratch;
}

void SimbodyPlantBase::WriteBack(const Scratch& scratch, Context* context) const {
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  const SimTK::Vector& q = scratch.state.getQ();
  const SimTK::Vector& u = scratch.state.getU();
  for (int i = 0; i < system_->nq; ++i) x(i) = q[i];
  for (int i = 0; i < system_->nu; ++i) x(system_->nq + i) = u[i];
}

// =============================================================================
// State
// =============================================================================

SlungLoadState SimbodyPlantBase::GetState(const Context& context) const {
  const int n = num_quads();
  SimTK::State& st = Prepare(context, nullptr).state;
  const SimbodySystem& m = *system_;
  m.system.realize(st, SimTK::Stage::Velocity);
  SlungLoadState s = SlungLoadState::AtRest(n);
  const SimTK::Vec7& q_P = m.payload.getQ(st);
  const SimTK::Rotation& R_IP = m.payload.getBodyRotation(st);
  s.p_IP_I_m = ToEigen(m.payload.getBodyOriginLocation(st));
  s.q_IP = Eigen::Quaterniond(q_P[0], q_P[1], q_P[2], q_P[3]).normalized();
  s.v_IP_I_mps = ToEigen(m.payload.getBodyOriginVelocity(st));
  s.w_IP_P_radps = ToEigen(~R_IP * m.payload.getBodyAngularVelocity(st));
  for (int j = 0; j < n; ++j) {
    const SimTK::Vec3 L_I = m.CableVector(st, j);
    const SimTK::Vec3 Ldot_I = m.CableVectorRate(st, j);
    s.cable_tip_I_m[j] = Eigen::Vector2d(L_I[0], L_I[1]);
    s.cable_tip_velocity_I_mps[j] = Eigen::Vector2d(Ldot_I[0], Ldot_I[1]);
    s.q_Ij[j] = m.QuadQuaternion(st, j);
    const SimTK::MobilizedBody& rotor = m.Rotor(j);
    s.w_Ij_B_radps[j] = ToEigen(~rotor.getBodyRotation(st) * rotor.getBodyAngularVelocity(st));
  }
  return s;
}

void SimbodyPlantBase::SetState(Context* context, const SlungLoadState& state) const {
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
  if (description().cable_model == CableModel::kInextensible) {
    context->get_mutable_discrete_state(kCableModeGroup).setOnes();
  }
  Scratch& scratch = Prepare(*context, nullptr);
  simbody_internal::SetFreeBody(system_->payload, state.q_IP, state.p_IP_I_m, state.v_IP_I_mps,
                                state.w_IP_P_radps, &scratch.state);
  DoSetQuadrotors(state, &scratch);
  WriteBack(scratch, context);
}

void SimbodyPlantBase::PlaceQuadrotorWithSlackCable(Context* context, int j,
                                                    const Eigen::Vector3d& p_IJ_I_m,
                                                    const Eigen::Vector3d& v_IJ_I_mps) const {
  if (j < 0 || j >= num_quads()) {
    throw std::invalid_argument("PlaceQuadrotorWithSlackCable: quadrotor index j = " +
                                std::to_string(j) + " is out of range; give 0 <= j < " +
                                std::to_string(num_quads()));
  }
  DoPlaceQuadrotorWithSlackCable(context, j, p_IJ_I_m, v_IJ_I_mps);
}

void SimbodyPlantBase::CheckSlackSpan(int j, double span_m) const {
  const double l = description().quads[j].cable_length_m;
  if (!(span_m < l)) {
    throw std::invalid_argument("PlaceQuadrotorWithSlackCable: cable " + std::to_string(j + 1) +
                                " would span " + FormatNumber(span_m) +
                                " m >= its length l_j = " + FormatNumber(l) +
                                " m; place the quadrotor closer to its anchor");
  }
}

// =============================================================================
// Dynamics
// =============================================================================

SlungLoadAcceleration SimbodyPlantBase::CalcAcceleration(const Context& context,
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
  const SimbodySystem& m = *system_;
  m.system.realize(st, SimTK::Stage::Acceleration);
  SlungLoadAcceleration a;
  const SimTK::Rotation& R_IP = m.payload.getBodyRotation(st);
  a.a_IP_I_mps2 = ToEigen(m.payload.getBodyOriginAcceleration(st));
  // d/dt(R_PI ω_I) = R_PI ω̇_I because ω × ω = 0.
  a.alpha_IP_P_radps2 = ToEigen(~R_IP * m.payload.getBodyAngularAcceleration(st));
  a.rddot_I_mps2.resize(n);
  a.a_Ij_I_mps2.resize(n);
  a.alpha_Ij_B_radps2.resize(n);
  const std::vector<double> signed_tension = m.CalcSignedTensions(st);
  a.tension_N.resize(n);
  for (int j = 0; j < n; ++j) {
    const SimTK::MobilizedBody& quad = m.quads[j];
    const SimTK::Vec3 Lddot_I = m.CableVectorAcceleration(st, j);
    a.rddot_I_mps2[j] = Eigen::Vector2d(Lddot_I[0], Lddot_I[1]);
    a.a_Ij_I_mps2[j] = ToEigen(quad.getBodyOriginAcceleration(st));
    a.alpha_Ij_B_radps2[j] =
        ToEigen(~m.Rotor(j).getBodyRotation(st) * m.Rotor(j).getBodyAngularAcceleration(st));
    a.tension_N[j] = std::max(0.0, signed_tension[j]);  // a rope cannot push
  }
  return a;
}

void SimbodyPlantBase::DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  const SlungLoadInput& input = EvalInputs(context);
  SimTK::State& st = Prepare(context, &input).state;
  system_->system.realize(st, SimTK::Stage::Acceleration);
  const SimTK::Vector& qdot = st.getQDot();
  const SimTK::Vector& udot = st.getUDot();
  for (int i = 0; i < system_->nq; ++i) (*xdot)(i) = qdot[i];
  for (int i = 0; i < system_->nu; ++i) (*xdot)(system_->nq + i) = udot[i];
}

bool SimbodyPlantBase::ProjectState(Context* context, double tolerance,
                                    Eigen::VectorXd* error_estimate) const {
  Scratch& scratch = Prepare(*context, nullptr);
  SimTK::State& st = scratch.state;
  const SimbodySystem& m = *system_;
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

std::vector<double> SimbodyPlantBase::CalcSignedTension(const Context& context,
                                                        const SlungLoadInput& input) const {
  SimTK::State& st = Prepare(context, &input).state;
  system_->system.realize(st, SimTK::Stage::Acceleration);
  return system_->CalcSignedTensions(st);
}

double SimbodyPlantBase::CableDistance(const Context& context, int j) const {
  return system_->CableDistance(Prepare(context, nullptr).state, j);
}

double SimbodyPlantBase::CableDistanceRate(const Context& context, int j) const {
  return system_->CableDistanceRate(Prepare(context, nullptr).state, j);
}

std::vector<bool> SimbodyPlantBase::CableTaut(const Context& context) const {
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

Eigen::Vector3d SimbodyPlantBase::CalcLinearMomentum(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  system_->system.realize(st, SimTK::Stage::Velocity);
  Eigen::Vector3d p =
      description().payload_mass_kg * ToEigen(system_->payload.getBodyOriginVelocity(st));
  for (int j = 0; j < num_quads(); ++j) {
    p += description().quads[j].mass_kg * ToEigen(system_->quads[j].getBodyOriginVelocity(st));
  }
  return p;
}

double SimbodyPlantBase::CalcEnergy(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  // Force elements report their potential energy at Stage::Dynamics.
  system_->system.realize(st, SimTK::Stage::Dynamics);
  return system_->system.calcEnergy(st);
}

void SimbodyPlantBase::CalcQuadKinematics(const Context& context,
                                          std::vector<Eigen::Vector3d>* p_Ij_I_m,
                                          std::vector<Eigen::Vector3d>* v_Ij_I_mps) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  system_->system.realize(st, SimTK::Stage::Velocity);
  p_Ij_I_m->resize(num_quads());
  v_Ij_I_mps->resize(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    (*p_Ij_I_m)[j] = ToEigen(system_->quads[j].getBodyOriginLocation(st));
    (*v_Ij_I_mps)[j] = ToEigen(system_->quads[j].getBodyOriginVelocity(st));
  }
}

// =============================================================================
// Cable-mode witnesses
// =============================================================================

void SimbodyPlantBase::DeclareCableWitnesses() {
  double weight_N = description().payload_mass_kg;
  for (const auto& q : description().quads) weight_N += q.mass_kg;
  weight_N *= description().gravity_mps2;
  const double tension_band_N = simbody_internal::kGuardBand * weight_N;
  for (int j = 0; j < num_quads(); ++j) {
    const std::string cable = "cable " + std::to_string(j + 1);
    WitnessFunction slack;
    slack.description = cable + " goes slack (tension reaches 0)";
    slack.direction = WitnessDirection::kPositiveThenNonPositive;
    slack.guard = [this, j, tension_band_N](const Context& c) {
      if (c.get_discrete_state(kCableModeGroup)(j) < 0.5) return 1.0;
      return CalcSignedTension(c, EvalInputs(c))[j] + tension_band_N;
    };
    slack.handler = [this, j](Context* c) { HandleSlack(c, j); };
    DeclareWitnessFunction(std::move(slack));

    WitnessFunction taut;
    taut.description = cable + " becomes taut (distance reaches l_j)";
    taut.direction = WitnessDirection::kPositiveThenNonPositive;
    const double l_m = description().quads[j].cable_length_m;
    const double taut_distance_m = l_m + simbody_internal::kGuardBand * l_m;
    taut.guard = [this, j, taut_distance_m](const Context& c) {
      if (c.get_discrete_state(kCableModeGroup)(j) > 0.5) return 1.0;
      return taut_distance_m - CableDistance(c, j);
    };
    taut.handler = [this, j](Context* c) { HandleTaut(c, j); };
    DeclareWitnessFunction(std::move(taut));
  }
}

void SimbodyPlantBase::HandleTaut(Context* context, int j) const {
  DoHandleTaut(context, j);
  // A cable in compression right after the impulse only touched: the bodies
  // now separate along it, so it stays slack.
  if (CalcSignedTension(*context, EvalInputs(*context))[j] <= 0.0) {
    context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  }
}

void SimbodyPlantBase::HandleSlack(Context* context, int j) const {
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
}

}  // namespace slung::plant
