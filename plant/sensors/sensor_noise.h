#pragma once

#include <cstdint>

namespace slung::plant::sensors {

/// Counter-based random numbers for sampled sensors. Every draw is a pure
/// function of (seed, stream, k): a sensor's sample k on channel `stream` does
/// not depend on how often, or in which order, the simulator evaluated earlier
/// samples, so a run is reproducible from its seed alone.
///
///   u = (SplitMix64(seed, stream, k, i) >> 11) · 2⁻⁵³ ∈ [0, 1),
///   n = sqrt(−2 ln(1 − u₀)) · cos(2π u₁)   (Box–Muller, cosine branch),
///
/// with i the draw index inside the sample (0, 1 for n).

/// One uniform on [0, 1).
double CounterUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t k,
                      std::uint64_t draw = 0);

/// One standard normal N(0, 1).
double CounterNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t k);

/// Streams of the sensor blocks, disjoint from each other: a block draws its
/// channel c from stream base + c.
inline constexpr std::uint64_t kMotionCaptureStreams = 1ull << 32;
inline constexpr std::uint64_t kImuStreams = 2ull << 32;

}  // namespace slung::plant::sensors
