#include "signal_info.h"

namespace slung {

namespace {
std::string ShapeText(const std::vector<int>& shape) {
  std::string s = "{";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "}";
}
}  // namespace

std::string SignalMismatch(const SignalInfo& from, const SignalInfo& to) {
  if (from.size() != to.size()) {
    return "sizes differ (" + std::to_string(from.size()) + " vs " + std::to_string(to.size()) + ")";
  }
  if (!from.units.empty() && !to.units.empty() && from.units != to.units) {
    return "units differ ('" + from.units + "' vs '" + to.units + "')";
  }
  if (!from.frame.empty() && !to.frame.empty() && from.frame != to.frame) {
    return "frames differ ('" + from.frame + "' vs '" + to.frame + "')";
  }
  if (!from.units.empty() && !to.units.empty() && from.shape != to.shape) {
    return "shapes differ (" + ShapeText(from.shape) + " vs " + ShapeText(to.shape) + ")";
  }
  return "";
}

}  // namespace slung
