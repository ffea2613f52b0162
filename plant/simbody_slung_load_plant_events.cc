#include "simbody_slung_load_plant_impl.h"

// The re-tension impulse of SimbodySlungLoadPlant and placing a quadrotor on a
// slack cable (class comment of SimbodySlungLoadPlant); the witnesses that
// call them are SimbodyPlantBase's.

namespace slung::plant {

using simbody_internal::ToVec3;

void SimbodySlungLoadPlant::DoHandleTaut(Context* context, int j) const {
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
}

void SimbodySlungLoadPlant::DoPlaceQuadrotorWithSlackCable(
    Context* context, int j, const Eigen::Vector3d& p_IJ_I_m,
    const Eigen::Vector3d& v_IJ_I_mps) const {
  const Impl& m = *impl_;
  {
    SimTK::State& st = Prepare(*context, nullptr).state;
    m.system.realize(st, SimTK::Stage::Position);
    const SimTK::Vec3 attach_I =
        ToVec3(p_IJ_I_m) + m.quads[j].getBodyRotation(st) * m.attachments_B[j];
    CheckSlackSpan(j, (attach_I - m.payload.findStationLocationInGround(st, m.anchors_P[j])).norm());
  }
  if (description().cable_model == CableModel::kInextensible) {
    context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  }
  Scratch& scratch = Prepare(*context, nullptr);
  m.quads[j].setQToFitTranslation(scratch.state, ToVec3(p_IJ_I_m));
  m.quads[j].setUToFitLinearVelocity(scratch.state, ToVec3(v_IJ_I_mps));
  WriteBack(scratch, context);
}

}  // namespace slung::plant
