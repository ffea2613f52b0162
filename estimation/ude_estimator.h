#pragma once

#include <optional>
#include <string>

#include "leaf_system.h"
#include "slung_load_description.h"
#include "slung_load_measurement_inputs.h"
#include "ude_estimator_law.h"

namespace slung::estimation {

/// Options of the estimator block.
struct UdeEstimatorConfig {
  double period_s = 0.01;  ///< T_s (docs/equations.md §6, §11).
  double offset_s = 0.0;
  UdeGains gains;
  /// Use the accelerometer form of Eq. (16) (docs/equations.md §6) for Δ̂_j; adds the
  /// input `quad_specific_force`.
  bool use_imu = false;

  /// `[estimator]`: the period, the gains and use_imu.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("period_s", &period_s, "s", schema::Period()));
    schema::SerializeFields(a, &gains, 0);
    a->Visit(schema::Field("use_imu", &use_imu));
  }
};

/// The UDE disturbance estimator, Eq. (16)–(17) (see UdeEstimatorLaw for the
/// equations, docs/equations.md §6 steps 1–5).
///
/// Discrete-time system, period T_s. At each update t_k it samples its inputs
/// and: at the first update sets z from the measured state so that every
/// estimate is 0 (step 5); computes Δ̂ from z and the measured state (steps
/// 1–3) and stores it as its outputs; then steps z by forward Euler (step 4)
/// with the lift f_L,j = −f_j R_Ij e3 built from the sampled `thrust` f_j and
/// measured attitude R_Ij (held over the step). All outputs are state-only, so
/// outputs on (t_k, t_k+1] are the estimates at t_k; they are 0 before the
/// first update.
///
/// Input ports (plant outputs, and `thrust` from AttitudeTracker, the applied thrust):
/// - `payload_velocity` (3, m/s, F_I), `payload_rotation` (9, row-major R_IP),
///   `payload_angular_velocity` (3, rad/s, F_P), `cable_tip` (N×2, m, F_I x,y),
///   `cable_tip_velocity` (N×2, m/s, F_I x,y), `quad_quaternion` (N×4, w x y z of R_Ij),
///   `thrust` (N, N);
/// - only with use_imu: `quad_specific_force` (N×3, m/s², F_j).
/// Output ports (state-only):
/// - `delta_T_hat` (3, N, F_I) Δ̂_T, `delta_R_hat` (3, N·m, F_P) Δ̂_R,
///   `delta_perp_hat` (N×3, N, F_I) Δ̂_⊥j.
class UdeEstimator : public LeafSystem {
 public:
  /// `model` is the estimator's model of the plant. Throws std::invalid_argument
  /// for invalid rates, period or model.
  UdeEstimator(std::string name, plant::SlungLoadDescription model, UdeEstimatorConfig config = {});

  const UdeEstimatorConfig& config() const { return config_; }
  const UdeEstimatorLaw& law() const { return law_; }
  int num_quads() const { return n_; }

  /// The estimator's memory (abstract state): the law's internal state
  /// z = [z_T, z_R, z_1 … z_N] (UdeEstimatorLaw), none before the first update.
  using State = std::optional<Eigen::VectorXd>;
  const State& state(const Context& context) const { return context.get_abstract_state(z_); }

 private:
  struct Inputs {
    plant::SlungLoadMeasurementInputs measurement;  // without payload_position
    const InputPort* quad_quaternion;
    const InputPort* thrust;
    const InputPort* quad_specific_force;  // null unless use_imu
  };
  // The discrete state group behind each output port.
  struct Outputs {
    DiscreteStateIndex delta_T_hat, delta_R_hat, delta_perp_hat;
  };

  void Update(const Context& context, DiscreteValues* next) const;

  int n_;
  UdeEstimatorConfig config_;
  UdeEstimatorLaw law_;
  Inputs in_{};
  Outputs out_;
  AbstractStateIndex<State> z_;
};

}  // namespace slung::estimation
