#pragma once

#include <string>
#include <utility>
#include <vector>

#include "name_value.h"
#include "ode_integrator.h"

namespace slung {

/// The `integration_scheme` field: one of sundials::kMethodNames.
inline schema::NamedChoice<std::string> IntegrationSchemeChoice(std::string* scheme) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& m : sundials::kMethodNames) names.emplace_back(m.second, m.second);
  return schema::Choice<std::string>("integration_scheme", scheme, std::move(names));
}

/// The `max_step_size` field: an upper bound on the integrator step, s;
/// inf (TOML `inf`) is no cap.
inline schema::NameValue<double> MaxStepSizeField(double* max_step_size) {
  return schema::Field("max_step_size", max_step_size, "s", schema::Bound("use inf for no cap"));
}

/// Integration options, with Drake's SimulatorConfig names.
struct SimulatorConfig {
  /// A sundials::kMethodNames name: "cvode_bdf" (default; BDF + Newton + dense, projection inside CVODE),
  /// "cvode_adams" (non-stiff; projection at event boundaries) or
  /// "arkode_erk" (adaptive explicit RK; projection after every step).
  std::string integration_scheme = "cvode_bdf";
  /// Relative tolerance; the absolute tolerance is accuracy·1e-2.
  double accuracy = 1e-8;
  /// Upper bound on the integrator step, s: > 0, or +inf for no cap. With
  /// use_error_control = false (arkode_erk only) it is the fixed step and
  /// must be finite.
  double max_step_size = 1e-2;
  bool use_error_control = true;
  /// 0 = as fast as possible; otherwise sleep to keep sim time ≤ rate·wall time.
  double target_realtime_rate = 0.0;
  /// Constraint tolerance for state projection (relative, in the system's own norm).
  double projection_tolerance = 1e-10;

  /// `[simulator]`. The rules between the fields are the Simulator's.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    a->Visit(IntegrationSchemeChoice(&integration_scheme));
    a->Visit(Field("accuracy", &accuracy, "(relative)", schema::Positive()));
    a->Visit(MaxStepSizeField(&max_step_size));
    a->Visit(Field("use_error_control", &use_error_control));
    a->Visit(Field("target_realtime_rate", &target_realtime_rate, "", schema::NonNegative()));
    a->Visit(Field("projection_tolerance", &projection_tolerance, "(relative)", schema::Positive()));
  }
};

}  // namespace slung
