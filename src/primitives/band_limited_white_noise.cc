#include "band_limited_white_noise.h"

#include <cmath>
#include <stdexcept>
#include "text_format.h"

namespace slung {

BandLimitedWhiteNoise::BandLimitedWhiteNoise(std::string name, int size, double sample_period_s,
                                             const Eigen::VectorXd& std_dev, std::uint64_t seed)
    : LeafSystem(std::move(name)), sample_period_s_(sample_period_s), seed_(seed) {
  if (size <= 0) {
    throw std::invalid_argument("BandLimitedWhiteNoise '" + this->name() +
                                "': size must be > 0, got " + std::to_string(size));
  }
  if (!std::isfinite(sample_period_s) || sample_period_s <= 0.0) {
    throw std::invalid_argument("BandLimitedWhiteNoise '" + this->name() +
                                "': sample_period_s must be finite and > 0, got " +
                                FormatNumber(sample_period_s));
  }
  if (std_dev.size() == 1) {
    std_dev_ = Eigen::VectorXd::Constant(size, std_dev[0]);
  } else if (std_dev.size() == size) {
    std_dev_ = std_dev;
  } else {
    throw std::invalid_argument("BandLimitedWhiteNoise '" + this->name() + "': std_dev has size " +
                                std::to_string(std_dev.size()) +
                                "; give a scalar or a vector of size " + std::to_string(size));
  }
  if (!std_dev_.allFinite() || (std_dev_.array() < 0.0).any()) {
    throw std::invalid_argument("BandLimitedWhiteNoise '" + this->name() +
                                "': std_dev must be finite and >= 0 in every channel");
  }
  const DiscreteStateIndex group = DeclareStateOutputPort(
      "y", VectorSignal(size, "", "", "band-limited white noise (sigma per channel)"),
      Eigen::VectorXd::Zero(size));
  streams_ = DeclareScratchEntry<Streams>("generator streams", [] { return Streams{}; });
  DeclarePeriodicDiscreteUpdate(
      sample_period_s, 0.0,
      [this, group](const Context& context, DiscreteValues* next) {
        // Event times are exactly k·T, so rounding recovers k.
        const auto k = static_cast<std::int64_t>(std::llround(context.get_time() / sample_period_s_));
        (*next)[group] = SampleWithStreams(k, &streams_.GetMutableScratch(context));
      },
      "draw the sample of interval k");
}

BandLimitedWhiteNoise::BandLimitedWhiteNoise(std::string name, int size, double sample_period_s,
                                             double std_dev, std::uint64_t seed)
    : BandLimitedWhiteNoise(std::move(name), size, sample_period_s,
                            Eigen::VectorXd::Constant(1, std_dev), seed) {}

double BandLimitedWhiteNoise::StdDevFromSimulinkNoisePower(double noise_power,
                                                           double sample_period_s) {
  if (!(noise_power >= 0.0) || !std::isfinite(noise_power)) {
    throw std::invalid_argument("noise_power must be finite and >= 0, got " +
                                FormatNumber(noise_power));
  }
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s)) {
    throw std::invalid_argument("sample_period_s must be finite and > 0, got " +
                                FormatNumber(sample_period_s));
  }
  return std::sqrt(noise_power / sample_period_s);
}

double BandLimitedWhiteNoise::StandardNormal(std::mt19937_64* generator) {
  // 53-bit uniforms; u1 in (0, 1] keeps the logarithm finite.
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  const double u1 = 1.0 - static_cast<double>((*generator)() >> 11) * kTwoToMinus53;
  const double u2 = static_cast<double>((*generator)() >> 11) * kTwoToMinus53;
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

Eigen::VectorXd BandLimitedWhiteNoise::Sample(std::int64_t k) const {
  Streams streams;
  return SampleWithStreams(k, &streams);
}

Eigen::VectorXd BandLimitedWhiteNoise::SampleWithStreams(std::int64_t k, Streams* streams) const {
  if (k < 0) {
    throw std::invalid_argument("BandLimitedWhiteNoise '" + name() + "': sample index k = " +
                                std::to_string(k) + " is negative; noise is defined for t >= 0");
  }
  const int n = static_cast<int>(std_dev_.size());
  if (streams->next_k != k || static_cast<int>(streams->generators.size()) != n) {
    streams->generators.clear();
    for (int c = 0; c < n; ++c) {
      streams->generators.emplace_back(seed_ + static_cast<std::uint64_t>(c));
      streams->generators.back().discard(2 * static_cast<unsigned long long>(k));
    }
  }
  Eigen::VectorXd y(n);
  for (int c = 0; c < n; ++c) y[c] = std_dev_[c] * StandardNormal(&streams->generators[c]);
  streams->next_k = k + 1;
  return y;
}

void BandLimitedWhiteNoise::SetDefaultState(Context* context) const {
  context->get_mutable_discrete_state(0) = Sample(0);
}

}  // namespace slung
