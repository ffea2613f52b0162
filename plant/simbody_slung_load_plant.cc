#include "simbody_slung_load_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Simbody.h>

namespace slung::plant {

namespace {

// Relative width of the guards' hysteresis band (see the class comment).
constexpr double kGuardBand = 1e-9;

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d ToEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = R[r][c];
  }
  return M;
}

SimTK::Inertia ToInertia(const Eigen::Matrix3d& J) {
  return SimTK::Inertia(J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2));
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// Layout of the input vector stored in the Simbody state:
// [f_j (N) | τ_j (3N, F_j) | Δ_t (3, F_I) | Δ_r (3, F_P) | Δ_j (3N, F_I)].
int InputSize(int n) { return 7 * n + 6; }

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

struct ElasticCable {
  SimTK::Vec3 anchor_P;
  SimTK::Vec3 attachment_B;
  double length_m;
};

// Distance, rate and tension T = max(0, k(d − l) + c ḋ) (0 for d ≤ l) of one elastic cable.
struct CableKinematics {
  SimTK::Vec3 L_I;  // anchor → attachment
  double d = 0.0;
  double d_dot = 0.0;
};

CableKinematics CalcCableKinematics(const SimTK::State& state, const SimTK::MobilizedBody& payload,
                                    const SimTK::MobilizedBody& quad, const SimTK::Vec3& anchor_P,
                                    const SimTK::Vec3& attachment_B, bool with_rate) {
  CableKinematics k;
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

double ElasticTension(const CableKinematics& k, double length_m, double stiffness,
                      double damping) {
  if (k.d <= length_m) return 0.0;
  return std::max(0.0, stiffness * (k.d - length_m) + damping * k.d_dot);
}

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
      const CableKinematics k = CalcCableKinematics(state, payload_, quads_[j], c.anchor_P,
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
      const CableKinematics k = CalcCableKinematics(state, payload_, quads_[j], c.anchor_P,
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

struct SimbodySlungLoadPlant::Impl {
  explicit Impl(const SlungLoadDescription& d)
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
  double weight_N = this->description().payload_mass_kg;
  for (const auto& q : this->description().quads) weight_N += q.mass_kg;
  weight_N *= this->description().gravity_mps2;
  const double tension_band_N = kGuardBand * weight_N;
  for (int j = 0; j < n; ++j) {
    const std::string cable = "cable " + std::to_string(j + 1);
    WitnessFunction slack;
    slack.description = cable + " goes slack (tension reaches 0)";
    slack.direction = WitnessDirection::kPositiveThenNonPositive;
    slack.guard = [this, j, tension_band_N](const Context& c) {
      if (c.get_discrete_state(kCableModeGroup)(j) < 0.5) return 1.0;
      return CalcRawTension(c, j) + tension_band_N;
    };
    slack.handler = [this, j](Context* c) { HandleSlack(c, j); };
    DeclareWitnessFunction(std::move(slack));

    WitnessFunction taut;
    taut.description = cable + " becomes taut (distance reaches l_j)";
    taut.direction = WitnessDirection::kPositiveThenNonPositive;
    const double length_band_m = kGuardBand * this->description().quads[j].cable_length_m;
    taut.guard = [this, j, length_band_m](const Context& c) {
      if (c.get_discrete_state(kCableModeGroup)(j) > 0.5) return 1.0;
      return this->description().quads[j].cable_length_m + length_band_m - CableDistance(c, j);
    };
    taut.handler = [this, j](Context* c) { HandleTaut(c, j); };
    DeclareWitnessFunction(std::move(taut));
  }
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
    s.r_I_m[j] = Eigen::Vector2d(L_I[0], L_I[1]);
    s.v_I_mps[j] = Eigen::Vector2d(Ldot_I[0], Ldot_I[1]);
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
  check_size("r_I_m", state.r_I_m.size());
  check_size("v_I_mps", state.v_I_mps.size());
  check_size("q_Ij", state.q_Ij.size());
  check_size("w_Ij_B_radps", state.w_Ij_B_radps.size());
  for (int j = 0; j < n; ++j) {
    const double l = description().quads[j].cable_length_m;
    const double r = state.r_I_m[j].norm();
    if (!(r < l)) {
      throw std::invalid_argument("SlungLoadState.r_I_m for cable " + std::to_string(j + 1) +
                                  ": |r_j| = " + Num(r) + " m >= cable length l_j = " + Num(l) +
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
      const CableKinematics k = CalcCableKinematics(st, m.payload, quad, m.anchors_P[j],
                                                    m.attachments_B[j], /*with_rate=*/true);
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

double SimbodySlungLoadPlant::CalcRawTension(const Context& context, int j) const {
  const SlungLoadInput input = EvalInputs(context);
  SimTK::State& st = Prepare(context, &input).state;
  const SimTK::Constraint::Rod& rod = impl_->rods.at(j);
  if (rod.isDisabled(st)) return 0.0;
  impl_->system.realize(st, SimTK::Stage::Acceleration);
  return rod.getRodTension(st);
}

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
  return CalcCableKinematics(st, impl_->payload, impl_->quads.at(j), impl_->anchors_P[j],
                             impl_->attachments_B[j], /*with_rate=*/false)
      .d;
}

double SimbodySlungLoadPlant::CableDistanceRate(const Context& context, int j) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  return CalcCableKinematics(st, impl_->payload, impl_->quads.at(j), impl_->anchors_P[j],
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

double SimbodySlungLoadPlant::CalcTotalEnergy(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  // Force elements report their potential energy at Stage::Dynamics.
  impl_->system.realize(st, SimTK::Stage::Dynamics);
  // UniformGravity's potential is −m g·p_I (zero at the origin), the NED −g m z.
  return impl_->system.calcEnergy(st);
}

void SimbodySlungLoadPlant::CalcQuadrotorKinematics(const Context& context, int j,
                                                    Eigen::Vector3d* p_IJ_I_m,
                                                    Eigen::Vector3d* v_IJ_I_mps) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  *p_IJ_I_m = ToEigen(impl_->quads.at(j).getBodyOriginLocation(st));
  *v_IJ_I_mps = ToEigen(impl_->quads.at(j).getBodyOriginVelocity(st));
}

void SimbodySlungLoadPlant::PlaceQuadrotorWithSlackCable(Context* context, int j,
                                                         const Eigen::Vector3d& p_IJ_I_m,
                                                         const Eigen::Vector3d& v_IJ_I_mps) const {
  if (j < 0 || j >= num_quads()) {
    throw std::invalid_argument("PlaceQuadrotorWithSlackCable: quadrotor index j = " +
                                std::to_string(j) + " is out of range; give 0 <= j < " +
                                std::to_string(num_quads()));
  }
  const Impl& m = *impl_;
  {
    SimTK::State& st = Prepare(*context, nullptr).state;
    m.system.realize(st, SimTK::Stage::Position);
    const SimTK::Vec3 attach_I =
        ToVec3(p_IJ_I_m) + m.quads[j].getBodyRotation(st) * m.attachments_B[j];
    const double d = (attach_I - m.payload.findStationLocationInGround(st, m.anchors_P[j])).norm();
    const double l = description().quads[j].cable_length_m;
    if (!(d < l)) {
      throw std::invalid_argument("PlaceQuadrotorWithSlackCable: cable " + std::to_string(j + 1) +
                                  " would span " + Num(d) + " m >= its length l_j = " + Num(l) +
                                  " m; place the quadrotor closer to its anchor");
    }
  }
  if (description().cable_model == CableModel::kInextensible) {
    context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  }
  Scratch& scratch = Prepare(*context, nullptr);
  m.quads[j].setQToFitTranslation(scratch.state, ToVec3(p_IJ_I_m));
  m.quads[j].setUToFitLinearVelocity(scratch.state, ToVec3(v_IJ_I_mps));
  WriteBack(scratch, context);
}

void SimbodySlungLoadPlant::HandleSlack(Context* context, int j) const {
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
}

void SimbodySlungLoadPlant::HandleTaut(Context* context, int j) const {
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 1.0;
  Scratch& scratch = Prepare(*context, nullptr);
  SimTK::State& st = scratch.state;
  const Impl& m = *impl_;
  // The root finder stops within its tolerance of d = l: put the rod on length first.
  SimTK::ProjectOptions options(1e-12);
  options.setOption(SimTK::ProjectOptions::DontThrow);
  SimTK::ProjectResults results;
  SimTK::Vector no_error_estimate;
  m.system.realize(st, SimTK::Stage::Position);
  m.system.projectQ(st, no_error_estimate, options, results);
  m.system.realize(st, SimTK::Stage::Velocity);
  // Perfectly inelastic re-tension: Δu = M⁻¹Gᵀλ with (GM⁻¹Gᵀ)λ = −G u, i.e. the
  // velocity change of least kinetic energy that satisfies every active rod.
  const SimTK::Vector delta_v = -st.getUErr();
  SimTK::Vector impulse, f, du;
  m.matter.solveForConstraintImpulses(st, delta_v, impulse);
  m.matter.multiplyByGTranspose(st, impulse, f);
  m.matter.multiplyByMInv(st, f, du);
  st.updU() += du;
  m.system.realize(st, SimTK::Stage::Velocity);
  m.system.projectU(st, no_error_estimate, options, results);
  WriteBack(scratch, context);
  // A rod in compression right after the impulse means the cable only touched:
  // the bodies now separate along it, so it stays slack.
  if (CalcRawTension(*context, j) <= 0.0) {
    context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  }
}

void SimbodySlungLoadPlant::CalcQuadKinematics(const Context& context,
                                               std::vector<Eigen::Vector3d>* p_I_m,
                                               std::vector<Eigen::Vector3d>* v_I_mps) const {
  p_I_m->resize(num_quads());
  v_I_mps->resize(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    CalcQuadrotorKinematics(context, j, &(*p_I_m)[j], &(*v_I_mps)[j]);
  }
}

}  // namespace slung::plant
