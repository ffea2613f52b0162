#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "leaf_system.h"
#include "name_value.h"

namespace slung::plant::sensors {

/// Parameters of the IMU model (one per quadrotor, same for all).
struct ImuConfig {
  double period_s = 0.002;            ///< sample period T (500 Hz).
  double gyro_std_radps = 0.01;       ///< σ_g, white noise per sample.
  double gyro_bias_walk_radps_per_sqrt_s = 1e-4;  ///< σ_bg: bias random-walk density.
  double accel_std_mps2 = 0.05;       ///< σ_a, white noise per sample.
  double accel_bias_walk_mps2_per_sqrt_s = 1e-3;  ///< σ_ba.
  std::uint64_t seed = 0;

  /// `[imu]` (the seed is the scenario's). 0 disables a noise term.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::NonNegative;
    a->Visit(Field("period_s", &period_s, "s", schema::Period()));
    a->Visit(Field("gyro_std_radps", &gyro_std_radps, "rad/s", NonNegative()));
    a->Visit(Field("gyro_bias_walk_radps_per_sqrt_s", &gyro_bias_walk_radps_per_sqrt_s, "rad/s/sqrt(s)",
                   NonNegative()));
    a->Visit(Field("accel_std_mps2", &accel_std_mps2, "m/s^2", NonNegative()));
    a->Visit(Field("accel_bias_walk_mps2_per_sqrt_s", &accel_bias_walk_mps2_per_sqrt_s, "m/s^2/sqrt(s)",
                   NonNegative()));
  }
};

/// The IMU law (pure), per axis of each gyro and accelerometer, sample k:
///   y[k] = x(t_k) + b[k] + σ n[k],    b[k+1] = b[k] + σ_b √T w[k],   b[0] = 0,
/// with n, w independent N(0, 1) (CounterNormal, streams kImuStreams + c):
/// so Var b[k] = k T σ_b² grows linearly in time. Channels c: gyro noise 0..3N−1,
/// accelerometer noise 3N..6N−1, then the bias walks in the same order.
class ImuLaw {
 public:
  ImuLaw(int num_quads, ImuConfig config);

  /// [gyro (3N), accel (3N)] reading of `truth` (same layout) with bias `bias`.
  Eigen::VectorXd Measure(const Eigen::VectorXd& truth, const Eigen::VectorXd& bias,
                          std::uint64_t k) const;
  /// b[k+1] from b[k].
  Eigen::VectorXd StepBias(const Eigen::VectorXd& bias, std::uint64_t k) const;
  const ImuConfig& config() const { return config_; }

 private:
  int n_;
  ImuConfig config_;
};

/// Strapdown IMU on each quadrotor: a gyro measuring ω_j (F_j) and an
/// accelerometer measuring the specific force R_Ijᵀ(v̇_qj − g_I) (F_j), sampled
/// at 1/T with white noise and bias random walk (ImuLaw).
///
/// Update rule (periodic, t_k = kT): y ← Measure(truth(t_k), b[k], k) is stored
/// and held on [t_k, t_k+1); then b ← b[k+1]. Before the first update the
/// outputs pass the truth through.
///
/// Input ports (plant outputs): `quad_angular_velocity` (N×3, rad/s, F_j),
/// `quad_specific_force` (N×3, m/s², F_j).
/// Output ports: the same names, measured (each held in a discrete state group
/// of its own; direct feedthrough only before the first update); `gyro_bias`
/// (N×3, rad/s, F_j) and `accel_bias` (N×3, m/s², F_j), the true biases b[k]
/// of the last sample (state-only, for logging).
/// Discrete state: b[k+1] (6N, gyro then accelerometer), one group per output,
/// and a flag set at the first update.
class Imu final : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field for T ≤ 0 or a negative σ.
  Imu(std::string name, int num_quads, ImuConfig config);

  const ImuLaw& law() const { return law_; }

 private:
  // The gyro or the accelerometer: its input (the truth) and its output groups.
  struct Channel {
    const InputPort* truth = nullptr;
    DiscreteStateIndex measured{}, bias{};
  };

  void Update(const Context& context, DiscreteValues* next) const;
  // The sensor's memory between updates.
  struct State {
    Eigen::VectorXd bias;  // the law's bias state [b_g (rad/s); b_a (m/s²)], F_j
    bool sampled = false;  // false until the first update
  };

  int n_;
  ImuLaw law_;
  Channel gyro_, accel_;
  AbstractStateIndex<State> state_;
};

}  // namespace slung::plant::sensors
