#pragma once

#include <sstream>
#include <string>

#include <Eigen/Core>

namespace slung {

/// A number for error messages: up to 10 significant digits ("0.98", "1e-300").
inline std::string FormatNumber(double value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

/// A 3-vector for error messages: "[x, y, z]".
inline std::string FormatVector(const Eigen::Vector3d& v) {
  return "[" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + ", " + FormatNumber(v.z()) + "]";
}

/// `arg` quoted for a POSIX shell: unchanged when it holds only safe
/// characters, else in single quotes (an embedded ' becomes '\'').
inline std::string ShellQuote(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=./:,@%") == std::string::npos) {
    return arg;
  }
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace slung
