#pragma once

#include <string>
#include <vector>

namespace slung {

/// Describes what a vector-valued port carries, so that loggers and readers
/// can interpret it without knowing the system: the logical shape of one sample
/// (row-major; e.g. {3} for a vector, {N, 3} for one 3-vector per quadrotor),
/// its units, the frame its components are expressed in, and a description.
/// The port size is the product of the shape.
struct SignalInfo {
  std::vector<int> shape;
  std::string units;        ///< e.g. "m", "N", "rad/s", "1" for dimensionless.
  std::string frame;        ///< e.g. "F_I (NED)", "F_P", "" when not a vector.
  std::string description;  ///< One sentence for readers of the HDF5 file.

  /// Number of scalars in one sample.
  int size() const {
    int n = 1;
    for (int d : shape) n *= d;
    return n;
  }
};

/// A SignalInfo for a flat vector of `n` scalars.
inline SignalInfo VectorSignal(int n, std::string units = "", std::string frame = "",
                               std::string description = "") {
  return SignalInfo{{n}, std::move(units), std::move(frame), std::move(description)};
}

/// Why a signal `from` may not drive a port that expects `to`, or "" when it
/// may. Sizes must agree. Units must agree when both declare them, frames when
/// both declare them, and shapes when both declare units (a {N, 3} signal may
/// feed a generic flat port of 3N, but not a typed {3, N} one).
std::string SignalMismatch(const SignalInfo& from, const SignalInfo& to);

}  // namespace slung
