#include "ode_integrator.h"

#include <iterator>
#include <stdexcept>
#include <string>

#include "arkode_erk_integrator.h"
#include "cvode_integrator.h"
#include "text_format.h"

namespace slung::sundials {
namespace {

void ValidateOptions(const Options& options) {
  if (!(options.relative_tolerance >= 0.0)) {
    throw std::invalid_argument("Options.relative_tolerance = " +
                                FormatNumber(options.relative_tolerance) +
                                " must be >= 0; use e.g. 1e-8");
  }
  if (!(options.absolute_tolerance >= 0.0)) {
    throw std::invalid_argument("Options.absolute_tolerance = " +
                                FormatNumber(options.absolute_tolerance) +
                                " must be >= 0; use e.g. 1e-10");
  }
  if (options.use_error_control && options.relative_tolerance == 0.0 &&
      options.absolute_tolerance == 0.0) {
    throw std::invalid_argument(
        "Options.relative_tolerance and Options.absolute_tolerance are both 0; set at least one "
        "positive");
  }
  if (!(options.max_step_size_s >= 0.0)) {
    throw std::invalid_argument("Options.max_step_size_s = " +
                                FormatNumber(options.max_step_size_s) +
                                " must be >= 0 (0 = unlimited)");
  }
  if (options.max_num_steps <= 0) {
    throw std::invalid_argument("Options.max_num_steps = " + std::to_string(options.max_num_steps) +
                                " must be positive; use e.g. 500000");
  }
  if (!options.use_error_control && options.method == Method::kArkodeErk &&
      options.max_step_size_s <= 0.0) {
    throw std::invalid_argument(
        "Options.use_error_control = false needs the fixed step in Options.max_step_size_s, which "
        "is " + FormatNumber(options.max_step_size_s) + "; set it > 0");
  }
}

}  // namespace

Method ParseMethod(const std::string& name) {
  std::string names;
  const int n = static_cast<int>(std::size(kMethodNames));
  for (int i = 0; i < n; ++i) {
    if (name == kMethodNames[i].second) return kMethodNames[i].first;
    names += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kMethodNames[i].second;
  }
  throw std::invalid_argument("integrator method \"" + name + "\" is unknown; use " + names);
}

std::string MethodName(Method method) {
  for (const auto& [m, name] : kMethodNames) {
    if (m == method) return name;
  }
  throw std::invalid_argument("integrator method " + std::to_string(static_cast<int>(method)) +
                              " is not a Method enumerator");
}

std::unique_ptr<OdeIntegrator> OdeIntegrator::Create(const Options& options) {
  ValidateOptions(options);
  switch (options.method) {
    case Method::kCvodeBdf:
    case Method::kCvodeAdams:
      return std::make_unique<internal::CvodeIntegrator>(options);
    case Method::kArkodeErk:
      return std::make_unique<internal::ArkodeErkIntegrator>(options);
  }
  throw std::invalid_argument("Options.method = " + std::to_string(static_cast<int>(options.method)) +
                              " is not a Method enumerator");
}

}  // namespace slung::sundials
