#include "config_schema.h"

#include <cmath>

namespace slung::experiments {
toml::array TomlArray(const Eigen::VectorXd& v) {
  toml::array a;
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}
}  // namespace slung::experiments

namespace slung::experiments::schema {

void Merge(toml::table* out, const char* key, toml::table sub) {
  if (toml::table* existing = out->get_as<toml::table>(key)) {
    for (auto&& [k, v] : sub) existing->insert_or_assign(k, std::move(v));
    return;
  }
  out->insert_or_assign(key, std::move(sub));
}

void TableWriter::Put(const char* key, const std::vector<double>& v) {
  out_->insert_or_assign(key, TomlArray(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()))));
}

void TableWriter::Put(const char* key, const std::vector<std::string>& v) {
  toml::array a;
  for (const std::string& x : v) a.push_back(x);
  out_->insert_or_assign(key, std::move(a));
}

void TableWriter::Put(const char* key, const std::vector<Eigen::Vector3d>& v) {
  toml::array a;
  for (const Eigen::Vector3d& x : v) a.push_back(TomlArray(x));
  out_->insert_or_assign(key, std::move(a));
}

void TableReader::Read(const char* key, const std::string& units, const Check& check,
                       double* v) const {
  const double x = in_.Number(key, *v, check.kind == Check::Kind::kBound);
  const std::string value = "= " + FormatNumber(x) + " ";
  // A check of the struct's Validate() runs after the reader, with its messages.
  switch (check.in_validate ? Check::Kind::kFinite : check.kind) {
    case Check::Kind::kPositive:
      if (x > 0.0) break;
      return in_.Problem(key, value + units + "; it must be > 0");
    case Check::Kind::kNonNegative:
      if (x >= 0.0) break;
      return in_.Problem(key, value + units + "; it must be >= 0");
    // The Simulator resolves event times to ~1e-12 relative; shorter periods are mistakes.
    case Check::Kind::kPeriod:
      if (x >= 1e-6) break;
      return in_.Problem(key, value + "s; a period must be >= 1e-6 s (e.g. 0.01 for 100 Hz)");
    case Check::Kind::kBound:
      if (x > 0.0) break;
      return in_.Problem(key, value + units + "; it must be > 0; " + check.fix);
    case Check::Kind::kInterval:
    case Check::Kind::kRange:
      if (x > check.low && x < check.high) break;
      return in_.Problem(key, "= " + FormatNumber(x) + (units.empty() ? "" : " ") + units + "; " + check.fix);
    case Check::Kind::kFinite: break;
  }
  *v = x;
}

void TableReader::Read(const char* key, const std::string&, const Check& check, int* v) const {
  const std::int64_t x = in_.Integer(key, *v);
  const bool in_range = check.kind != Check::Kind::kRange || check.in_validate ||
                        (static_cast<double>(x) >= check.low && static_cast<double>(x) <= check.high);
  if (in_range && x >= std::numeric_limits<int>::min() && x <= std::numeric_limits<int>::max()) {
    *v = static_cast<int>(x);
    return;
  }
  in_.Problem(key, "= " + std::to_string(x) + " must be in [" + FormatNumber(check.low) + ", " +
                       FormatNumber(check.high) + "] " + check.fix);
}

void TableReader::Read(const char* key, const std::string&, const Check&, std::uint64_t* v) const {
  const std::int64_t x = in_.Integer(key, static_cast<std::int64_t>(*v));
  if (x < 0) {
    in_.Problem(key, "= " + std::to_string(x) + "; give a " + key + " >= 0");
    return;
  }
  *v = static_cast<std::uint64_t>(x);
}

void TableReader::CheckElements(const char* key, const Check& check, const Eigen::VectorXd& x) const {
  const bool positive = check.kind == Check::Kind::kPositive;
  if (check.in_validate || (!positive && check.kind != Check::Kind::kNonNegative)) return;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (positive ? x(i) > 0.0 : x(i) >= 0.0) continue;
    in_.Problem(std::string(key) + "[" + std::to_string(i + 1) + "]",
                "= " + FormatNumber(x(i)) + " must be " + (positive ? "> 0" : ">= 0"));
  }
}

}  // namespace slung::experiments::schema
