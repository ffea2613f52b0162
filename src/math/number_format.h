#pragma once

#include <charconv>
#include <string>

#include <Eigen/Core>

namespace slung {

/// `value` with up to `significant_digits` (1 to 40) significant digits, as
/// printf's %g in the C locale: "0.98", "1e-300", "-0", "inf", "-nan". The
/// default 10 digits is for messages; 17 round-trips every double. Unlike a
/// stream or printf it does not depend on the global or the C locale.
inline std::string FormatNumber(double value, int significant_digits = 10) {
  char text[64];
  const int digits =
      significant_digits < 1 ? 1 : (significant_digits > 40 ? 40 : significant_digits);
  const std::to_chars_result end =
      std::to_chars(text, text + sizeof(text), value, std::chars_format::general, digits);
  return std::string(text, end.ptr);
}

/// A 3-vector as "[x, y, z]", each entry as FormatNumber.
inline std::string FormatVector(const Eigen::Vector3d& v, int significant_digits = 10) {
  return "[" + FormatNumber(v.x(), significant_digits) + ", " +
         FormatNumber(v.y(), significant_digits) + ", " + FormatNumber(v.z(), significant_digits) +
         "]";
}

}  // namespace slung
