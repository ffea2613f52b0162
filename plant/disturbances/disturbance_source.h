#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "leaf_system.h"
#include "name_value.h"

namespace slung::plant {

/// External disturbances of the paper's Table 4 (docs/equations.md §11), in the form
/// used by the plant's disturbance inputs.
struct DisturbanceProfile {
  /// Constant parts: Δ_t (F_I), Δ_r (F_P), Δ_j (F_I, one per quadrotor).
  Eigen::Vector3d payload_force_I_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d payload_torque_P_Nm = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> quad_force_I_N;
  /// Sinusoids, active for sinusoid_on_s ≤ t < sinusoid_off_s (absolute t):
  /// Δ_t,s = A_t sin(ω_t t)·1, Δ_r,s = A_r sin(ω_r t)·1,
  /// Δ_j,s = A_q sin(ω_q t + 2π(j−1)/N)·1, with 1 = [1, 1, 1].
  double sinusoid_on_s = 0.0;
  double sinusoid_off_s = 0.0;
  double payload_force_amplitude_N = 0.0;
  double payload_force_frequency_radps = 0.0;
  double payload_torque_amplitude_Nm = 0.0;
  double payload_torque_frequency_radps = 0.0;
  double quad_force_amplitude_N = 0.0;
  double quad_force_frequency_radps = 0.0;
  /// Gust Δ_I (F_I) on the payload for gust_on_s ≤ t < gust_off_s.
  Eigen::Vector3d gust_force_I_N = Eigen::Vector3d::Zero();
  double gust_on_s = 0.0;
  double gust_off_s = 0.0;

  /// Table 4 for N quadrotors (Δ_1..Δ_3 as printed; more quads get zero constant force).
  static DisturbanceProfile Table4(int num_quads);
  static DisturbanceProfile None(int num_quads);

  /// The rules between fields (each window's off time not before its on
  /// time), as "key: = value ...; fix" messages; empty when valid.
  std::vector<std::string> Validate() const;

  /// `[disturbance]`: `quad_force_N` holds one 3-vector per quadrotor.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::NonNegative;
    a->Visit(Field("quad_force_N", &quad_force_I_N, "N"));
    a->Visit(Field("payload_force_N", &payload_force_I_N, "N"));
    a->Visit(Field("payload_torque_Nm", &payload_torque_P_Nm, "N*m"));
    a->Visit(Field("sinusoid_on_s", &sinusoid_on_s, "s", NonNegative()));
    a->Visit(Field("sinusoid_off_s", &sinusoid_off_s, "s", NonNegative()));
    a->Visit(Field("payload_force_amplitude_N", &payload_force_amplitude_N, "N"));
    a->Visit(Field("payload_force_frequency_radps", &payload_force_frequency_radps, "rad/s"));
    a->Visit(Field("payload_torque_amplitude_Nm", &payload_torque_amplitude_Nm, "N*m"));
    a->Visit(Field("payload_torque_frequency_radps", &payload_torque_frequency_radps, "rad/s"));
    a->Visit(Field("quad_force_amplitude_N", &quad_force_amplitude_N, "N"));
    a->Visit(Field("quad_force_frequency_radps", &quad_force_frequency_radps, "rad/s"));
    a->Visit(Field("gust_force_N", &gust_force_I_N, "N"));
    a->Visit(Field("gust_on_s", &gust_on_s, "s", NonNegative()));
    a->Visit(Field("gust_off_s", &gust_off_s, "s", NonNegative()));
  }
};

/// Sums the deterministic Table 4 disturbances and a noise input.
///
///   payload_force  = Δ_t + w(t)·Δ_t,s(t) + g(t)·Δ_I + n_t
///   payload_torque = Δ_r + w(t)·Δ_r,s(t)
///   quad_force_j   = Δ_j + w(t)·Δ_j,s(t) + n_j
///
/// with w, g the indicator functions of the sinusoid and gust windows.
///
/// Input: `noise` (3 + 3N, N, F_I): payload force noise then per-quad force
/// noise (connect a BandLimitedWhiteNoise, or a zero source).
/// Outputs: `payload_force` (3, N, F_I), `payload_torque` (3, N·m, F_P),
/// `quad_force` (N×3, N, F_I).
/// The window edges are witness functions, so the integrator stops exactly at
/// each discontinuity instead of stepping across it; their handlers switch the
/// abstract state (sinusoids on, gust on) that w and g read (default: the
/// windows' state at t = 0).
class DisturbanceSource final : public LeafSystem {
 public:
  /// Throws std::invalid_argument when profile.Validate() finds a problem.
  DisturbanceSource(std::string name, DisturbanceProfile profile);

  const DisturbanceProfile& profile() const { return profile_; }

  /// The deterministic part (no noise) in `context`: payload force, torque, quad forces.
  void CalcDeterministic(const Context& context, Eigen::Vector3d* payload_force_I_N,
                         Eigen::Vector3d* payload_torque_P_Nm,
                         std::vector<Eigen::Vector3d>* quad_force_I_N) const;

 private:
  struct Deterministic {
    Eigen::Vector3d payload_force_I_N;
    Eigen::Vector3d payload_torque_P_Nm;
    std::vector<Eigen::Vector3d> quad_force_I_N;
  };
  // Which windows are open, switched by the witness handlers at their edges.
  struct Windows {
    bool sinusoids_on = false;
    bool gust_on = false;
  };
  DisturbanceProfile profile_;
  int num_quads_;
  CacheEntry<Deterministic> deterministic_;
  AbstractStateIndex<Windows> windows_;
};

}  // namespace slung::plant
