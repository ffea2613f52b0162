#include "name_value.h"

namespace slung::schema {

std::string CheckProblem(const std::string& key, double x, const std::string& units, const Check& check) {
  const std::string value = key + " = " + FormatNumber(x) + (units.empty() ? "" : " " + units) + "; ";
  const bool finite = std::isfinite(x);
  switch (check.kind) {
    case Check::Kind::kFinite:
      return finite ? "" : value + "it must be finite";
    case Check::Kind::kPositive:
      return finite && x > 0.0 ? "" : value + "it must be finite and > 0";
    case Check::Kind::kNonNegative:
      return finite && x >= 0.0 ? "" : value + "it must be finite and >= 0";
    // The Simulator resolves event times to ~1e-12 relative; shorter periods are mistakes.
    case Check::Kind::kPeriod:
      if (finite && x >= 1e-6) return "";
      return key + " = " + FormatNumber(x) + " s; a period must be >= 1e-6 s (e.g. 0.01 for 100 Hz)";
    case Check::Kind::kInterval:
      return x > check.low && x < check.high ? "" : value + check.fix;
    case Check::Kind::kBound:
      return x > 0.0 ? "" : value + "it must be > 0; " + check.fix;
    case Check::Kind::kRange:
      if (x >= check.low && x <= check.high) return "";
      return key + " = " + FormatNumber(x) + " must be in [" + FormatNumber(check.low) + ", " +
             FormatNumber(check.high) + "] " + check.fix;
  }
  return "";
}

}  // namespace slung::schema
