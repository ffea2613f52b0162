#pragma once

#include <cstdint>
#include <random>
#include <vector>
#include <string>

#include <Eigen/Core>

#include "leaf_system.h"

namespace slung {

/// Sampled Gaussian white noise held constant over each sample period, like
/// Simulink's Band-Limited White Noise block:
///
///   y_c(t) = σ_c · z_c[k],   k = floor(t / T),   c = 0 .. n−1,
///
/// with z_c[k] ~ N(0, 1) independent across c and k. σ is a standard deviation
/// in the units of y (NOT a power spectral density); a Simulink block with
/// noise power P and sample time T has σ = sqrt(P / T)
/// (StdDevFromSimulinkNoisePower).
///
/// Determinism: z_c[k] depends only on (seed, c, k). Channel c has its own
/// std::mt19937_64 seeded with seed + c; z_c[k] is the hand-written Box–Muller
/// transform (cosine branch) of draws 2k and 2k+1 of that stream, so the result
/// does not depend on the standard library's normal_distribution, on the
/// integrator, or on the number of channels.
///
/// Update rule: a discrete state holds z-scaled samples; a periodic discrete
/// update at t_k = k·T (offset 0) sets it to sample k, so every integrator
/// sub-stage inside [kT, (k+1)T) sees the same value. The default state is
/// sample 0 (the value on [0, T)).
///
/// Ports: output "y" (n; units of σ), from the discrete state only. No inputs.
class BandLimitedWhiteNoise final : public LeafSystem {
 public:
  BandLimitedWhiteNoise(std::string name, int size, double sample_period_s,
                        const Eigen::VectorXd& std_dev, std::uint64_t seed);
  /// The same σ on every channel.
  BandLimitedWhiteNoise(std::string name, int size, double sample_period_s, double std_dev,
                        std::uint64_t seed);

  /// σ = sqrt(P / T) for Simulink's "noise power" P (units²·s) and sample time T (s).
  static double StdDevFromSimulinkNoisePower(double noise_power, double sample_period_s);

  /// One standard normal from two draws of `generator` (Box–Muller, cosine branch).
  static double StandardNormal(std::mt19937_64* generator);

  /// y on [kT, (k+1)T), computed from scratch (O(k) work; k ≥ 0).
  Eigen::VectorXd Sample(std::int64_t k) const;

  double sample_period_s() const { return sample_period_s_; }
  const Eigen::VectorXd& std_dev() const { return std_dev_; }
  std::uint64_t seed() const { return seed_; }

 private:
  // Per-channel generators positioned at sample `next_k`, kept in a scratch
  // entry of the Context so that sequential sampling costs O(1) per sample.
  struct Streams {
    std::vector<std::mt19937_64> generators;
    std::int64_t next_k = -1;
  };
  Eigen::VectorXd SampleWithStreams(std::int64_t k, Streams* streams) const;
  void SetDefaultState(Context* context) const override;

  double sample_period_s_;
  Eigen::VectorXd std_dev_;
  std::uint64_t seed_;
  CacheEntry<Streams> streams_;
};

}  // namespace slung
