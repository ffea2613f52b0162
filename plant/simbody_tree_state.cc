// Setting the state of SimbodyTreePlant: the common SlungLoadState into the
// tree's joint coordinates.

#include <cmath>
#include <stdexcept>

#include "cable_kinematics.h"
#include "number_format.h"
#include "simbody_tree_impl.h"

namespace slung::plant {

using simbody_internal::ToEigen;
using simbody_internal::ToRotation;
using simbody_internal::ToVec3;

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
        "cable " + std::to_string(j + 1) + " is within 1 deg of the payload x axis (c_P = " +
        FormatVector(c) + "), the singularity of the simbody-tree Universal joint; tilt the "
        "payload or the cable, or use plant = \"simbody\"");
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
  m.rotors[j].setQToFitRotation(st, ToRotation(R_Ij));
  m.rotors[j].setUToFitAngularVelocity(st, ToVec3(w_Ij_I));
}

void SimbodyTreePlant::DoSetQuadrotors(const SlungLoadState& state, Scratch* scratch) const {
  SimTK::State& st = scratch->state;
  // The context may hold no valid quaternion yet (all zeros before the first SetState).
  for (int j = 0; j < num_quads(); ++j) impl_->rotors[j].setQToFitRotation(st, SimTK::Rotation());
  for (int j = 0; j < num_quads(); ++j) {
    const Eigen::Matrix3d R_Ij = state.q_Ij[j].normalized().toRotationMatrix();
    const double l_m = description().quads[j].cable_length_m;
    const math::TautCable cable = math::CalcTautCable(state.cable_tip_I_m[j], l_m, j + 1);
    const Eigen::Vector3d Ldot_I = math::CableVectorRate(
        state.cable_tip_I_m[j], state.cable_tip_velocity_I_mps[j], cable.s_m);
    SetCable(scratch, j, cable.L_I_m, Ldot_I, R_Ij, R_Ij * state.w_Ij_B_radps[j], /*taut=*/true);
  }
}

}  // namespace slung::plant
