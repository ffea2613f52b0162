// Cable mode switches of SimbodyTreePlant: witnesses, slack and re-tension
// handlers (the re-tension impulse in joint coordinates), slack placement.

#include <Eigen/Cholesky>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "simbody_tree_impl.h"

namespace slung::plant {

namespace {

// Relative width of the guards' hysteresis band, as in SimbodySlungLoadPlant.
constexpr double kGuardBand = 1e-9;

Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

void SimbodyTreePlant::DeclareCableWitnesses() {
  double weight_N = description().payload_mass_kg;
  for (const auto& q : description().quads) weight_N += q.mass_kg;
  weight_N *= description().gravity_mps2;
  const double tension_band_N = kGuardBand * weight_N;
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
    const double length_m = description().quads[j].cable_length_m;
    taut.guard = [this, j, length_m](const Context& c) {
      if (c.get_discrete_state(kCableModeGroup)(j) > 0.5) return 1.0;
      return length_m * (1.0 + kGuardBand) - CableDistance(c, j);
    };
    taut.handler = [this, j](Context* c) { HandleTaut(c, j); };
    DeclareWitnessFunction(std::move(taut));
  }
}

std::vector<double> SimbodyTreePlant::CalcSignedTension(const Context& context,
                                                        const SlungLoadInput& input) const {
  SimTK::State& st = Prepare(context, &input).state;
  impl_->system.realize(st, SimTK::Stage::Acceleration);
  SimTK::Vector motion_forces;
  impl_->matter.findMotionForces(st, motion_forces);
  std::vector<double> tension(num_quads(), 0.0);
  for (int j = 0; j < num_quads(); ++j) {
    // Simbody reports the lock force as the force the motion needs: +T_j on ρ_j.
    if (impl_->sliders[j].isLocked(st)) tension[j] = motion_forces[impl_->rho_u[j]];
  }
  return tension;
}

void SimbodyTreePlant::HandleSlack(Context* context, int j) const {
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
}

void SimbodyTreePlant::HandleTaut(Context* context, int j) const {
  const Impl& m = *impl_;
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  // The root finder stops within its tolerance of ρ_j = l_j: put the cable on length.
  x(m.rho_q[j]) = m.lengths_m[j];
  // M(q), from the state before the lock changes (M depends on q only).
  SimTK::State& st = Prepare(*context, nullptr).state;
  m.system.realize(st, SimTK::Stage::Position);
  SimTK::Matrix M_simbody;
  m.matter.calcM(st, M_simbody);
  Eigen::MatrixXd M(m.nu, m.nu);
  for (int r = 0; r < m.nu; ++r) {
    for (int c = 0; c < m.nu; ++c) M(r, c) = M_simbody(r, c);
  }
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 1.0;
  // Perfectly inelastic re-tension: Δu = M⁻¹Sᵀλ with (SM⁻¹Sᵀ)λ = −S u, S the
  // slider speeds of every taut cable.
  std::vector<int> taut;
  for (int k = 0; k < num_quads(); ++k) {
    if (context->get_discrete_state(kCableModeGroup)(k) > 0.5) taut.push_back(m.rho_u[k]);
  }
  const int s = static_cast<int>(taut.size());
  Eigen::MatrixXd St = Eigen::MatrixXd::Zero(m.nu, s);
  Eigen::VectorXd Su(s);
  for (int i = 0; i < s; ++i) {
    St(taut[i], i) = 1.0;
    Su(i) = x(m.nq + taut[i]);
  }
  const Eigen::LDLT<Eigen::MatrixXd> M_ldlt(M);
  const Eigen::MatrixXd Minv_St = M_ldlt.solve(St);
  const Eigen::MatrixXd S_Minv_St = St.transpose() * Minv_St;
  const Eigen::VectorXd lambda = S_Minv_St.ldlt().solve(-Su);
  x.segment(m.nq, m.nu) += Minv_St * lambda;
  for (int i = 0; i < s; ++i) x(m.nq + taut[i]) = 0.0;  // exactly, as the lock prescribes
  // A cable in compression right after the impulse only touched: it stays slack.
  if (CalcSignedTension(*context, EvalInputs(*context))[j] <= 0.0) {
    context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  }
}

void SimbodyTreePlant::PlaceQuadrotorWithSlackCable(Context* context, int j,
                                                    const Eigen::Vector3d& p_IJ_I_m,
                                                    const Eigen::Vector3d& v_IJ_I_mps) const {
  if (j < 0 || j >= num_quads()) {
    throw std::invalid_argument("PlaceQuadrotorWithSlackCable: quadrotor index j = " +
                                std::to_string(j) + " is out of range; give 0 <= j < " +
                                std::to_string(num_quads()));
  }
  const Impl& m = *impl_;
  Scratch& scratch = Prepare(*context, nullptr);
  SimTK::State& st = scratch.state;
  m.system.realize(st, SimTK::Stage::Velocity);
  const SimTK::Rotation R_Ij = m.quads[j].getBodyRotation(st);
  const Eigen::Vector3d w_Ij_I = ToEigen(m.quads[j].getBodyAngularVelocity(st));
  const Eigen::Vector3d L_I =
      p_IJ_I_m - ToEigen(m.payload.findStationLocationInGround(st, m.anchors_P[j]));
  const Eigen::Vector3d Ldot_I =
      v_IJ_I_mps - ToEigen(m.payload.findStationVelocityInGround(st, m.anchors_P[j]));
  const double l = m.lengths_m[j];
  if (!(L_I.norm() < l)) {
    throw std::invalid_argument("PlaceQuadrotorWithSlackCable: cable " + std::to_string(j + 1) +
                                " would span " + Num(L_I.norm()) + " m >= its length l_j = " +
                                Num(l) + " m; place the quadrotor closer to its anchor");
  }
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = R_Ij[r][c];
  }
  context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  Scratch& unlocked = Prepare(*context, nullptr);
  SetCable(&unlocked, j, L_I, Ldot_I, R, w_Ij_I, /*taut=*/false);
  WriteBack(unlocked, context);
}

}  // namespace slung::plant
