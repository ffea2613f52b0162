// State access of SimbodyTreePlant: the common SlungLoadState to and from the
// tree's joint coordinates.

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cable_kinematics.h"
#include "simbody_tree_impl.h"

namespace slung::plant {

namespace {

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

SimTK::Rotation ToRotation(const Eigen::Matrix3d& R) {
  SimTK::Mat33 M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = R(r, c);
  }
  return SimTK::Rotation(M, true);
}

Eigen::Matrix3d ToEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = R[r][c];
  }
  return M;
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

SlungLoadState SimbodyTreePlant::GetState(const Context& context) const {
  const int n = num_quads();
  SimTK::State& st = Prepare(context, nullptr).state;
  const Impl& m = *impl_;
  m.system.realize(st, SimTK::Stage::Velocity);
  SlungLoadState s = SlungLoadState::AtRest(n);
  const SimTK::Vec7& qp = m.payload.getQ(st);
  s.q_IP = Eigen::Quaterniond(qp[0], qp[1], qp[2], qp[3]).normalized();
  const SimTK::Rotation& R_IP = m.payload.getBodyRotation(st);
  s.p_IP_I_m = ToEigen(m.payload.getBodyOriginLocation(st));
  s.v_IP_I_mps = ToEigen(m.payload.getBodyOriginVelocity(st));
  s.w_IP_P_radps = ToEigen(~R_IP * m.payload.getBodyAngularVelocity(st));
  for (int j = 0; j < n; ++j) {
    const SimTK::MobilizedBody::Ball& quad = m.quads[j];
    const SimTK::Vec3 L_I = quad.getBodyOriginLocation(st) -
                            m.payload.findStationLocationInGround(st, m.anchors_P[j]);
    const SimTK::Vec3 Ldot_I = quad.getBodyOriginVelocity(st) -
                               m.payload.findStationVelocityInGround(st, m.anchors_P[j]);
    s.cable_tip_I_m[j] = Eigen::Vector2d(L_I[0], L_I[1]);
    s.cable_tip_velocity_I_mps[j] = Eigen::Vector2d(Ldot_I[0], Ldot_I[1]);
    // The attitude is a product of joint rotations: report the quaternion with w ≥ 0.
    Eigen::Quaterniond q(ToEigen(quad.getBodyRotation(st)));
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    s.q_Ij[j] = q.normalized();
    s.w_Ij_B_radps[j] = ToEigen(~quad.getBodyRotation(st) * quad.getBodyAngularVelocity(st));
  }
  return s;
}

void SimbodyTreePlant::SetCable(Scratch* scratch, int j, const Eigen::Vector3d& L_I,
                                const Eigen::Vector3d& Ldot_I, const Eigen::Matrix3d& R_Ij,
                                const Eigen::Vector3d& w_Ij_I, bool taut) const {
  const Impl& m = *impl_;
  SimTK::State& st = scratch->state;
  m.system.realize(st, SimTK::Stage::Velocity);
  const Eigen::Matrix3d R_IP = ToEigen(m.payload.getBodyRotation(st));
  const Eigen::Vector3d w_I = ToEigen(m.payload.getBodyAngularVelocity(st));
  // Cable vector and its rate seen from the payload frame.
  const Eigen::Vector3d L_P = R_IP.transpose() * L_I;
  const Eigen::Vector3d Ldot_P = R_IP.transpose() * (Ldot_I - w_I.cross(L_I));
  const double rho = L_P.norm();
  const Eigen::Vector3d c = L_P / rho;
  if (std::abs(c.x()) > std::cos(M_PI / 180.0)) {
    throw std::invalid_argument(
        "cable " + std::to_string(j + 1) + " is within 1 deg of the payload x axis (c_P = [" +
        Num(c.x()) + ", " + Num(c.y()) + ", " + Num(c.z()) + "]), the singularity of the "
        "simbody-tree Universal joint; tilt the payload or the cable, or use plant = \"simbody\"");
  }
  const double rho_dot = c.dot(Ldot_P);
  const Eigen::Vector3d c_dot = (Ldot_P - rho_dot * c) / rho;
  // c = Rx(a) Ry(b) (0, 0, −1) = (−sin b, cos b sin a, −cos b cos a).
  const double a = std::atan2(c.y(), -c.z());
  const double b = std::atan2(-c.x(), std::hypot(c.y(), c.z()));
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  const Eigen::Vector3d dc_da(0.0, ca * cb, sa * cb);  // ⊥ dc_db, |dc_da| = cos b
  const Eigen::Vector3d dc_db(-cb, -sa * sb, ca * sb);  // |dc_db| = 1
  m.links[j].setOneQ(st, 0, a);
  m.links[j].setOneQ(st, 1, b);
  m.links[j].setOneU(st, 0, dc_da.dot(c_dot) / (cb * cb));
  m.links[j].setOneU(st, 1, dc_db.dot(c_dot));
  m.sliders[j].setOneQ(st, 0, taut ? m.lengths_m[j] : rho);
  m.sliders[j].setOneU(st, 0, taut ? 0.0 : rho_dot);
  m.system.realize(st, SimTK::Stage::Velocity);
  const SimTK::Rotation& R_I_tip = m.sliders[j].getBodyRotation(st);
  const SimTK::Vec3 w_tip_I = m.sliders[j].getBodyAngularVelocity(st);
  m.quads[j].setQToFitRotation(st, ~R_I_tip * ToRotation(R_Ij));
  m.quads[j].setUToFitAngularVelocity(st, ~R_I_tip * (ToVec3(w_Ij_I) - w_tip_I));
}

void SimbodyTreePlant::SetState(Context* context, const SlungLoadState& state) const {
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
                                  ": |r_j| = " + Num(r) + " m >= cable length l_j = " + Num(l) +
                                  " m; give |r_j| < l_j (cable above the horizontal)");
    }
  }
  context->get_mutable_discrete_state(kCableModeGroup).setOnes();
  Scratch& scratch = Prepare(*context, nullptr);
  SimTK::State& st = scratch.state;
  const Eigen::Quaterniond qp = state.q_IP.normalized();
  const Eigen::Vector3d& p = state.p_IP_I_m;
  const Eigen::Vector3d& v = state.v_IP_I_mps;
  const Eigen::Vector3d w_I = qp.toRotationMatrix() * state.w_IP_P_radps;
  impl_->payload.setQ(st, SimTK::Vec7(qp.w(), qp.x(), qp.y(), qp.z(), p.x(), p.y(), p.z()));
  impl_->payload.setU(st, SimTK::Vec6(w_I.x(), w_I.y(), w_I.z(), v.x(), v.y(), v.z()));
  // The context may hold no valid quaternion yet (all zeros before the first SetState).
  for (int j = 0; j < n; ++j) impl_->quads[j].setQToFitRotation(st, SimTK::Rotation());
  for (int j = 0; j < n; ++j) {
    const Eigen::Matrix3d R_Ij = state.q_Ij[j].normalized().toRotationMatrix();
    const double l_m = description().quads[j].cable_length_m;
    const math::TautCable cable = math::CalcTautCable(state.cable_tip_I_m[j], l_m, j + 1);
    const Eigen::Vector3d Ldot_I = math::CableVectorRate(
        state.cable_tip_I_m[j], state.cable_tip_velocity_I_mps[j], cable.s_m);
    SetCable(&scratch, j, cable.L_I_m, Ldot_I, R_Ij, R_Ij * state.w_Ij_B_radps[j], /*taut=*/true);
  }
  WriteBack(scratch, context);
}

}  // namespace slung::plant
