#include "config_schema.h"

namespace slung::experiments::schema {

void TableReader::Read(const char* key, const std::string& units, const Check& check,
                       double* v) const {
  switch (check.kind) {
    case Check::Kind::kFinite: *v = in_.Number(key, *v); return;
    case Check::Kind::kPositive: *v = in_.Positive(key, *v, units); return;
    case Check::Kind::kNonNegative: *v = in_.NonNegative(key, *v, units); return;
    case Check::Kind::kPeriod: *v = in_.Period(key, *v); return;
    case Check::Kind::kInterval: break;
  }
  const double x = in_.Number(key, *v);
  if (x > check.low && x < check.high) {
    *v = x;
    return;
  }
  in_.Problem(key, "= " + FormatNumber(x) + (units.empty() ? "" : " ") + units + "; " + check.fix);
}

}  // namespace slung::experiments::schema
