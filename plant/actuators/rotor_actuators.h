#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "leaf_system.h"
#include "name_value.h"

namespace slung::plant::actuators {

/// Parameters of the rotor model, the same for every quadrotor.
struct RotorActuatorsConfig {
  double min_thrust_N = 0.0;      ///< f_min: rotors cannot push down.
  double max_thrust_N = 40.0;     ///< f_max (about twice Table 1's hover share).
  double max_torque_xy_Nm = 2.0;  ///< |τ_x|, |τ_y| ≤ τ_xy,max (roll, pitch).
  double max_torque_z_Nm = 0.5;   ///< |τ_z| ≤ τ_z,max (yaw: rotor drag only).
  double time_constant_s = 0.02;  ///< τ_m of the motor lag; 0 = no lag.
  double thrust_loss_per_s = 0.0; ///< ℓ: thrust falls as (1 − ℓ t) (battery sag); 0 = off.

  /// `[actuators]`.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::NonNegative;
    using schema::Positive;
    a->Visit(Field("min_thrust_N", &min_thrust_N, "N", NonNegative()));
    a->Visit(Field("max_thrust_N", &max_thrust_N, "N", Positive()));
    a->Visit(Field("max_torque_xy_Nm", &max_torque_xy_Nm, "N*m", Positive()));
    a->Visit(Field("max_torque_z_Nm", &max_torque_z_Nm, "N*m", Positive()));
    a->Visit(Field("time_constant_s", &time_constant_s, "s (0 = no lag)", NonNegative()));
    a->Visit(Field("thrust_loss_per_s", &thrust_loss_per_s, "1/s (0 = off)", NonNegative()));
  }
};

/// The rotor law (pure), for quadrotor j with command (f_c, τ_c) at time t:
///   saturation  f_s = clamp(f_c, f_min, f_max),  τ_s,i = clamp(τ_c,i, −τ_max,i, τ_max,i);
///   thrust loss η(t) = max(0, 1 − ℓ t);
///   target      (f*, τ*) = (η f_s, τ_s);
///   motor lag   ḟ = (f* − f)/τ_m,  τ̇ = (τ* − τ)/τ_m.
struct RotorActuatorsLaw {
  RotorActuatorsConfig config;

  /// Saturated command [f_s (N), τ_s (3N)]; `thrust_saturated`, `torque_saturated`
  /// (size N, 0/1) flag which quads were clamped.
  void Saturate(const Eigen::VectorXd& thrust_N, const Eigen::VectorXd& torque_Nm,
                Eigen::VectorXd* thrust_s, Eigen::VectorXd* torque_s,
                Eigen::VectorXd* thrust_saturated, Eigen::VectorXd* torque_saturated) const;
  double LossFactor(double t_s) const;
};

/// Per-quadrotor thrust and torque actuators between the attitude loop and the
/// plant: saturation, battery thrust loss and a first-order motor lag
/// (RotorActuatorsLaw).
///
/// State: with τ_m > 0, continuous x = [f (N), τ (3N)] with ẋ as in the law,
/// starting at the hover share `initial_thrust_N` and zero torque; with
/// τ_m = 0 no state, and the outputs are the targets (f*, τ*) directly.
/// The targets and saturation flags of the context's inputs and time are one
/// cache entry, computed once per change of the context.
///
/// Input ports: `thrust_command` (N, N) f_c,j and `torque_command` (N×3, N·m, F_j) τ_c,j.
/// Output ports: `thrust` (N, N) and `torque` (N×3, N·m, F_j), to the plant
/// (state-only with τ_m > 0); `thrust_saturated`, `torque_saturated` (N, 0/1):
/// the command was clamped; `thrust_loss_factor` (1, state-only) η(t).
class RotorActuators final : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field for f_max ≤ f_min, f_min < 0,
  /// limits ≤ 0, τ_m < 0 or ℓ < 0, or a wrong-size initial_thrust_N.
  RotorActuators(std::string name, int num_quads, RotorActuatorsConfig config,
                 std::vector<double> initial_thrust_N);

  const RotorActuatorsLaw& law() const { return law_; }

 private:
  // (f*, τ*) and the saturation flags at the context's inputs and time.
  struct Targets {
    Eigen::VectorXd thrust_N, torque_Nm, thrust_saturated, torque_saturated;
  };

  void DeclareOutputs(bool lag);
  void CalcTargets(const Context& context, Targets* targets) const;
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;

  int n_;
  RotorActuatorsLaw law_;
  const InputPort* thrust_command_ = nullptr;
  const InputPort* torque_command_ = nullptr;
  CacheEntry<Targets> targets_;
};

}  // namespace slung::plant::actuators
