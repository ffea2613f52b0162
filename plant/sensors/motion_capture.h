#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "leaf_system.h"
#include "name_value.h"

namespace slung::plant::sensors {

/// Parameters of the motion-capture model.
struct MotionCaptureConfig {
  double period_s = 0.02;        ///< sample period T (50 Hz).
  int latency_samples = 1;       ///< L: samples between capture and delivery.
  double position_std_m = 1e-3;  ///< σ_p on x_p and on each cable tip r_j.
  double attitude_std_rad = 3e-3;    ///< σ_θ per axis of the rotation-vector error.
  double velocity_std_mps = 0.01;    ///< σ_v on v_p and on each v_j.
  double rate_std_radps = 0.02;      ///< σ_ω on ω_p.
  double dropout_probability = 0.01; ///< chance that a sample is lost (output held).
  std::uint64_t seed = 0;

  /// `[mocap]` (the seed is the scenario's). 0 disables a noise term.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::NonNegative;
    a->Visit(Field("period_s", &period_s, "s", schema::Period()));
    a->Visit(Field("latency_samples", &latency_samples, "",
                   schema::InRange(0, 1000, "(whole samples of period_s)")));
    a->Visit(Field("position_std_m", &position_std_m, "m", NonNegative()));
    a->Visit(Field("attitude_std_rad", &attitude_std_rad, "rad", NonNegative()));
    a->Visit(Field("velocity_std_mps", &velocity_std_mps, "m/s", NonNegative()));
    a->Visit(Field("rate_std_radps", &rate_std_radps, "rad/s", NonNegative()));
    a->Visit(Field("dropout_probability", &dropout_probability, "1", NonNegative()));
  }
};

/// The measurement law of one motion-capture sample k (pure). With z_c[k] =
/// CounterNormal(seed, kMotionCaptureStreams + c, k):
///   x̃_p = x_p + σ_p z,  ṽ_p = v_p + σ_v z,  ω̃_p = ω_p + σ_ω z,
///   R̃_IP = R_IP exp(σ_θ z^×),  R̃_Ij = R_Ij exp(σ_θ z^×) (as quaternions),
///   r̃_j = r_j + σ_p z,  ṽ_j = v_j + σ_v z,
/// each with its own channels. Sample k is dropped when
/// CounterUniform(seed, kMotionCaptureStreams + kDropoutChannel, k) < p.
class MotionCaptureLaw {
 public:
  MotionCaptureLaw(int num_quads, MotionCaptureConfig config);

  /// Size of a measurement [x_p, v_p, R_IP (9, row-major), ω_p, r (2N), v_r (2N), q (4N)].
  int size() const { return 18 + 8 * n_; }
  /// The noisy measurement of `truth` (same layout) at sample k.
  Eigen::VectorXd Measure(const Eigen::VectorXd& truth, std::uint64_t k) const;
  bool Dropped(std::uint64_t k) const;
  const MotionCaptureConfig& config() const { return config_; }

  static constexpr std::uint64_t kDropoutChannel = 1000;

 private:
  double Noise(int channel, std::uint64_t k) const;
  int n_;
  MotionCaptureConfig config_;
};

/// Motion capture (Vicon/OptiTrack-like): samples the payload pose and
/// velocity and the quadrotors' cable tips and attitudes at 1/T, adds Gaussian
/// noise (MotionCaptureLaw) and delivers each sample L samples late; a dropped
/// sample leaves the output at the last delivered one.
///
/// Update rule (periodic, t_k = kT): m_k = Measure(truth(t_k), k); the delay
/// line [m_{k−L} … m_k] shifts by one; unless sample k is dropped the output
/// becomes m_{k−L} (at the first update the line is filled with m_0). Output on
/// [t_k, t_k+1): m_{k−L}. A discrete system updating at the same instants
/// reads the pre-update output, i.e. it acts on m_{k−L−1}: an age of (L+1)T.
/// Before the first update the outputs pass the truth through.
///
/// Input ports (plant outputs, same SignalInfo), in the law's measurement
/// order: `payload_position` (3, m, F_I), `payload_velocity` (3, m/s, F_I),
/// `payload_rotation` (9, R_IP row-major), `payload_angular_velocity` (3,
/// rad/s, F_P), `cable_tip` (N×2, m), `cable_tip_velocity` (N×2, m/s),
/// `quad_quaternion` (N×4, w x y z).
/// Output ports: the same names and signals, measured (each held in a discrete
/// state group of its own; direct feedthrough only before the first update);
/// `dropped` (1, 0/1, state-only): 1 when the output holds an earlier sample
/// because sample k was lost.
/// Discrete state: one group per measured output and `dropped`; abstract
/// state: the delay line (the last L+1 measurements, oldest first) and whether
/// the first update happened.
class MotionCapture final : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field for T ≤ 0, L < 0,
  /// negative σ or p outside [0, 1).
  MotionCapture(std::string name, int num_quads, MotionCaptureConfig config);

  const MotionCaptureLaw& law() const { return law_; }

 private:
  // One measured signal: its input (the truth) and the group of its output.
  struct Channel {
    const InputPort* truth;
    DiscreteStateIndex measured;
  };

  void Update(const Context& context, DiscreteValues* next) const;
  Eigen::VectorXd Truth(const Context& context) const;

  // The sensor's memory between updates.
  struct DelayLine {
    std::vector<Eigen::VectorXd> samples;  // L+1 measurements in the law's layout, oldest first
    bool sampled = false;                  // false until the first update
  };

  MotionCaptureLaw law_;
  std::vector<Channel> channels_;  // in the law's measurement order
  DiscreteStateIndex dropped_;
  AbstractStateIndex<DelayLine> line_;
};

}  // namespace slung::plant::sensors
