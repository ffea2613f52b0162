#include <string>

#include "number_format.h"
#include "simbody_slung_load_plant_impl.h"

// The cable-mode events of SimbodySlungLoadPlant: the slack and taut witness
// functions, their handlers (the re-tension impulse) and placing a quadrotor on
// a slack cable (class comment of SimbodySlungLoadPlant).

namespace slung::plant {

using simbody_internal::kGuardBand;
using simbody_internal::ToVec3;

// =============================================================================
// Witness functions
// =============================================================================

void SimbodySlungLoadPlant::DeclareCableWitnesses() {
  const int n = num_quads();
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
      return CalcSignedTension(c, EvalInputs(c))[j] + tension_band_N;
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

// =============================================================================
// Handlers
// =============================================================================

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
  if (CalcSignedTension(*context, EvalInputs(*context))[j] <= 0.0) {
    context->get_mutable_discrete_state(kCableModeGroup)(j) = 0.0;
  }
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
                                  " would span " + FormatNumber(d) +
                                  " m >= its length l_j = " + FormatNumber(l) +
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

}  // namespace slung::plant
