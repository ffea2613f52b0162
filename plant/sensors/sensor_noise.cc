#include "sensor_noise.h"

#include <cmath>

namespace slung::plant::sensors {

namespace {
std::uint64_t Mix(std::uint64_t z) {
  // SplitMix64 finalizer (Steele, Lea, Flood 2014).
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace

double CounterUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t k,
                      std::uint64_t draw) {
  const std::uint64_t h = Mix(Mix(Mix(Mix(seed) ^ stream) ^ k) ^ draw);
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double CounterNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t k) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double u0 = 1.0 - CounterUniform(seed, stream, k, 0);  // (0, 1]: finite log.
  const double u1 = CounterUniform(seed, stream, k, 1);
  return std::sqrt(-2.0 * std::log(u0)) * std::cos(kTwoPi * u1);
}

}  // namespace slung::plant::sensors
