#pragma once

#include <vector>

#include "leaf_system.h"
#include "slung_load_description.h"

namespace slung::plant {

/// The ports and derived outputs shared by every slung-load plant, so the
/// Simbody plant and the Kane reduced model are interchangeable in a Diagram.
/// N = number of quadrotors; "N×3" ports are row-major (quad j's 3-vector at
/// [3j, 3j+3)). F_I is NED, F_P the payload frame, F_j quad j's body frame (FRD).
///
/// Input ports:
/// - `thrust` (N, N): f_j ≥ 0; lift f_L,j = −f_j R_Ij e3.
/// - `torque` (N×3, N·m, F_j): τ_j.
/// - `disturbance_payload_force` (3, N, F_I): Δ_t at the payload CM.
/// - `disturbance_payload_torque` (3, N·m, F_P): Δ_r.
/// - `disturbance_quad_force` (N×3, N, F_I): Δ_j at each quad CM.
///
/// Output ports (all state-only except where marked):
/// - `payload_position` (3, m, F_I) x_p; `payload_velocity` (3, m/s, F_I) v_p;
///   `payload_quaternion` (4, w x y z) of R_IP; `payload_rotation` (3×3 row-major R_IP);
///   `payload_angular_velocity` (3, rad/s, F_P) ω_p; `payload_euler_deg` (3, deg,
///   roll/pitch/yaw of R_IP = Rz(yaw) Ry(pitch) Rx(roll)).
/// - `quad_position` (N×3, m, F_I), `quad_velocity` (N×3, m/s, F_I),
///   `quad_quaternion` (N×4, w x y z of R_Ij), `quad_angular_velocity` (N×3, rad/s, F_j).
/// - `cable_tip` (N×2, m, F_I x,y) r_j; `cable_tip_velocity` (N×2, m/s) v_j;
///   `cable_vector` (N×3, m, F_I) L_j from anchor to quad attachment point.
/// - `cable_taut` (N, 0/1).
/// - `energy` (1, J): kinetic + gravitational (−g Σ m z) + stored elastic.
/// - feedthrough: `cable_tension` (N, N, ≥ 0), `payload_acceleration` (3, m/s², F_I),
///   `quad_acceleration` (N×3, m/s², F_I) v̇_qj, `quad_specific_force` (N×3, m/s², F_j)
///   = R_Ijᵀ(v̇_qj − g_I), what an accelerometer at the quad CM reads.
class SlungLoadPlantBase : public LeafSystem {
 public:
  SlungLoadPlantBase(std::string name, SlungLoadDescription description);

  const SlungLoadDescription& description() const { return description_; }
  int num_quads() const { return description_.num_quads(); }

  /// The common state read from (or written to) this plant's own coordinates.
  virtual SlungLoadState GetState(const Context& context) const = 0;
  /// Throws std::invalid_argument when the state is not representable
  /// (e.g. ‖r_j‖ ≥ l_j); the message names the cable and the values.
  virtual void SetState(Context* context, const SlungLoadState& state) const = 0;
  /// Accelerations and tensions at the context's state under `input`.
  virtual SlungLoadAcceleration CalcAcceleration(const Context& context,
                                                 const SlungLoadInput& input) const = 0;
  /// Per cable: true while taut.
  virtual std::vector<bool> CableTaut(const Context& context) const = 0;
  /// Energy stored in elastic cables, J (0 for rigid cables).
  virtual double CalcElasticEnergy(const Context& context) const;
  /// Quad CM positions and velocities (F_I) at the context's state. The default
  /// maps GetState, which assumes ‖L_j‖ = l_j; plants whose cables can be slack
  /// or stretched override it with their exact kinematics.
  virtual void CalcQuadKinematics(const Context& context, std::vector<Eigen::Vector3d>* p_I_m,
                                  std::vector<Eigen::Vector3d>* v_I_mps) const;
  /// Total energy output: kinetic + gravitational + elastic, J. The default
  /// uses GetState (taut cables); override for exact values with slack cables.
  virtual double CalcEnergy(const Context& context) const;

  /// The inputs currently seen by this plant, as a struct, read through the
  /// diagram once per context change.
  const SlungLoadInput& EvalInputs(const Context& context) const;
  /// CalcAcceleration at the current inputs, computed once per context change.
  const SlungLoadAcceleration& EvalAcceleration(const Context& context) const;
  /// GetState, computed once per context change (every state output reads it).
  const SlungLoadState& EvalState(const Context& context) const;
  /// Quad CM positions and velocities (F_I), CalcQuadKinematics computed once
  /// per context change.
  struct QuadKinematics {
    std::vector<Eigen::Vector3d> p_I_m;
    std::vector<Eigen::Vector3d> v_I_mps;
  };
  const QuadKinematics& EvalQuadKinematics(const Context& context) const;
  /// Mechanical energy of a state (kinetic + gravitational potential, NED).
  double CalcMechanicalEnergy(const SlungLoadState& state) const;
  /// Quad CM positions and velocities in F_I implied by a state.
  void CalcQuadKinematics(const SlungLoadState& state, std::vector<Eigen::Vector3d>* p_I_m,
                          std::vector<Eigen::Vector3d>* v_I_mps) const;

 protected:
  /// The input ports, in the order of the class comment.
  struct Inputs {
    const InputPort* thrust;
    const InputPort* torque;
    const InputPort* disturbance_payload_force;
    const InputPort* disturbance_payload_torque;
    const InputPort* disturbance_quad_force;
  };
  const Inputs& input_ports() const { return in_; }

 private:
  void DeclareInputs();
  void DeclarePayloadOutputs();
  void DeclareQuadAndCableOutputs();
  void DeclareCableOutputs();
  void DeclareAccelerationOutputs();
  void CalcInputs(const Context& context, SlungLoadInput* in) const;

  SlungLoadDescription description_;
  Inputs in_{};
  CacheEntry<SlungLoadInput> inputs_;
  CacheEntry<SlungLoadState> state_;
  CacheEntry<QuadKinematics> quad_kinematics_;
  CacheEntry<SlungLoadAcceleration> acceleration_;
};

}  // namespace slung::plant
