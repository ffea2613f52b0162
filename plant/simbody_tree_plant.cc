#include "simbody_tree_plant.h"

#include <any>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "simbody_tree_impl.h"

namespace slung::plant {

namespace {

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
          "quadrotor[" + std::to_string(j + 1) + "].attachment_m = [" + Num(a.x()) + ", " +
          Num(a.y()) + ", " + Num(a.z()) + "] is not modelled by plant = \"simbody-tree\" (the "
          "cable ends at the quad CM); set it to [0, 0, 0] (and attachment.below_cm_m = 0) or use "
          "plant = \"simbody\"");
    }
  }
  return d;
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
class TreeInputForces : public SimTK::Force::Custom::Implementation {
 public:
  TreeInputForces(SimTK::Measure_<SimTK::Vector>::Variable inputs, SimTK::MobilizedBody payload,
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

}  // namespace

SimbodyTreePlant::Impl::Impl(const SlungLoadDescription& d)
    : matter(system),
      forces(system),
      inputs(forces, SimTK::Stage::Dynamics, SimTK::Vector(InputSize(d.num_quads()), 0.0)) {
  SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, 0, d.gravity_mps2));
  const SimTK::Body::Rigid payload_body(SimTK::MassProperties(
      d.payload_mass_kg, SimTK::Vec3(0), ToInertia(d.payload_inertia_P_kgm2)));
  payload = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), payload_body,
                                       SimTK::Transform());
  // The slider's x axis is the link's −z (the cable direction): Ry(90°) x = −z.
  const SimTK::Transform X_link_slider(SimTK::Rotation(M_PI / 2, SimTK::YAxis), SimTK::Vec3(0));
  std::vector<SimTK::MobilizedBody> quad_handles;
  for (const QuadrotorDescription& q : d.quads) {
    anchors_P.push_back(ToVec3(q.anchor_P_m));
    lengths_m.push_back(q.cable_length_m);
    links.emplace_back(payload, SimTK::Transform(SimTK::Rotation(), anchors_P.back()),
                       SimTK::Body::Massless(), SimTK::Transform());
    sliders.emplace_back(links.back(), X_link_slider, SimTK::Body::Massless(), SimTK::Transform());
    sliders.back().setDefaultLength(q.cable_length_m);
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(q.mass_kg, SimTK::Vec3(0), ToInertia(q.inertia_B_kgm2)));
    quads.emplace_back(sliders.back(), SimTK::Transform(), body, SimTK::Transform());
    quad_handles.push_back(quads.back());
  }
  SimTK::Force::Custom(forces, new TreeInputForces(inputs, payload, quad_handles));
  system.realizeTopology();
  const SimTK::State& s = system.getDefaultState();
  nq = s.getNQ();
  nu = s.getNU();
  for (const auto& slider : sliders) {
    rho_q.push_back(slider.getFirstQIndex(s));
    rho_u.push_back(slider.getFirstUIndex(s));
  }
  quaternion_q.push_back(payload.getFirstQIndex(s));
  for (const auto& quad : quads) quaternion_q.push_back(quad.getFirstQIndex(s));
}

SimbodyTreePlant::SimbodyTreePlant(std::string name, SlungLoadDescription description)
    : SlungLoadPlantBase(std::move(name), std::move(description)),
      impl_(std::make_unique<Impl>(CheckTreeDescription(this->description()))) {
  DeclareContinuousState(Eigen::VectorXd::Zero(impl_->nq + impl_->nu));
  DeclareDiscreteState(Eigen::VectorXd::Ones(num_quads()));
  DeclareCableWitnesses();
  scratch_ = DeclareScratchEntry<std::shared_ptr<Scratch>>("Simbody tree state", [this] {
    auto scratch = std::make_shared<Scratch>();
    scratch->state = impl_->system.getDefaultState();
    impl_->system.realizeModel(scratch->state);
    return scratch;
  });
}

SimbodyTreePlant::~SimbodyTreePlant() = default;

void SimbodyTreePlant::SetDefaultState(Context* context) const {
  SetState(context, SlungLoadState::AtRest(num_quads()));
}

SimbodyTreePlant::Scratch& SimbodyTreePlant::GetScratch(const Context& context) const {
  return *scratch_.GetMutableScratch(context);
}

SimbodyTreePlant::Scratch& SimbodyTreePlant::Prepare(const Context& context,
                                                     const SlungLoadInput* input) const {
  Scratch& scratch = GetScratch(context);
  SimTK::State& st = scratch.state;
  const Eigen::VectorXd& mode = context.get_discrete_state(kCableModeGroup);
  for (int j = 0; j < num_quads(); ++j) {
    const bool taut = mode(j) > 0.5;
    const SimTK::MobilizedBody::Slider& slider = impl_->sliders[j];
    if (taut && !slider.isLocked(st)) slider.lockAt(st, 0.0, SimTK::Motion::Velocity);
    if (!taut && slider.isLocked(st)) slider.unlock(st);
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

void SimbodyTreePlant::WriteBack(const Scratch& scratch, Context* context) const {
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  const SimTK::Vector& q = scratch.state.getQ();
  const SimTK::Vector& u = scratch.state.getU();
  for (int i = 0; i < impl_->nq; ++i) x(i) = q[i];
  for (int i = 0; i < impl_->nu; ++i) x(impl_->nq + i) = u[i];
}

SlungLoadAcceleration SimbodyTreePlant::CalcAcceleration(const Context& context,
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
  a.alpha_IP_P_radps2 = ToEigen(~R_IP * m.payload.getBodyAngularAcceleration(st));
  a.rddot_I_mps2.resize(n);
  a.a_Ij_I_mps2.resize(n);
  a.alpha_Ij_B_radps2.resize(n);
  a.tension_N.resize(n);
  SimTK::Vector motion_forces;
  m.matter.findMotionForces(st, motion_forces);
  for (int j = 0; j < n; ++j) {
    const SimTK::MobilizedBody::Ball& quad = m.quads[j];
    const SimTK::Vec3 Lddot_I = quad.getBodyOriginAcceleration(st) -
                                m.payload.findStationAccelerationInGround(st, m.anchors_P[j]);
    a.rddot_I_mps2[j] = Eigen::Vector2d(Lddot_I[0], Lddot_I[1]);
    a.a_Ij_I_mps2[j] = ToEigen(quad.getBodyOriginAcceleration(st));
    a.alpha_Ij_B_radps2[j] =
        ToEigen(~quad.getBodyRotation(st) * quad.getBodyAngularAcceleration(st));
    a.tension_N[j] = m.sliders[j].isLocked(st) ? std::max(0.0, motion_forces[m.rho_u[j]]) : 0.0;
  }
  return a;
}

void SimbodyTreePlant::DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  const SlungLoadInput input = EvalInputs(context);
  SimTK::State& st = Prepare(context, &input).state;
  impl_->system.realize(st, SimTK::Stage::Acceleration);
  const SimTK::Vector& qdot = st.getQDot();
  const SimTK::Vector& udot = st.getUDot();
  for (int i = 0; i < impl_->nq; ++i) (*xdot)(i) = qdot[i];
  for (int i = 0; i < impl_->nu; ++i) (*xdot)(impl_->nq + i) = udot[i];
}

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

std::vector<bool> SimbodyTreePlant::CableTaut(const Context& context) const {
  std::vector<bool> taut(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    taut[j] = context.get_discrete_state(kCableModeGroup)(j) > 0.5;
  }
  return taut;
}

double SimbodyTreePlant::CableDistance(const Context& context, int j) const {
  return context.get_continuous_state()(impl_->rho_q.at(j));
}

double SimbodyTreePlant::CableDistanceRate(const Context& context, int j) const {
  return context.get_continuous_state()(impl_->nq + impl_->rho_u.at(j));
}

Eigen::Vector3d SimbodyTreePlant::CalcLinearMomentum(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  Eigen::Vector3d p =
      description().payload_mass_kg * ToEigen(impl_->payload.getBodyOriginVelocity(st));
  for (int j = 0; j < num_quads(); ++j) {
    p += description().quads[j].mass_kg * ToEigen(impl_->quads[j].getBodyOriginVelocity(st));
  }
  return p;
}

double SimbodyTreePlant::CalcEnergy(const Context& context) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Dynamics);
  return impl_->system.calcEnergy(st);
}

void SimbodyTreePlant::CalcQuadKinematics(const Context& context,
                                          std::vector<Eigen::Vector3d>* p_I_m,
                                          std::vector<Eigen::Vector3d>* v_I_mps) const {
  SimTK::State& st = Prepare(context, nullptr).state;
  impl_->system.realize(st, SimTK::Stage::Velocity);
  p_I_m->resize(num_quads());
  v_I_mps->resize(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    (*p_I_m)[j] = ToEigen(impl_->quads[j].getBodyOriginLocation(st));
    (*v_I_mps)[j] = ToEigen(impl_->quads[j].getBodyOriginVelocity(st));
  }
}

}  // namespace slung::plant
