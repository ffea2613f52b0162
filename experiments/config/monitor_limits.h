#pragma once

#include <string>
#include <vector>

#include "config_schema.h"

namespace slung::experiments {

/// Bounds of the sanity monitors that end a runaway run with status
/// "failed: DIVERGED: <what>" (exit 3). The `[monitors]` table of every
/// scenario holds them (every value finite and >= 0); 0 turns a check off. The defaults are far from what
/// the shipped experiments reach (see docs/fault-model.md).
struct MonitorLimits {
  /// Largest cable tension, as a multiple of the fleet's weight (payload + quads) · g.
  double tension_weight_multiple = 20.0;
  double max_payload_speed_mps = 50.0;
  double max_payload_spin_radps = 50.0;
  /// Largest E(t) − E(0) − ∫ P_in dt, J: energy that no input supplied.
  double max_energy_excess_J = 1000.0;
  /// A cable may hang below its anchor's horizontal (quad below the anchor)
  /// for at most this long, s.
  double below_horizontal_grace_s = 1.0;
  /// Stall: the mean integrator step over `stall_window_s` of simulated time
  /// (once at least 100 steps were taken in it) must stay >= min_mean_step_s.
  double stall_window_s = 1.0;
  double min_mean_step_s = 1e-9;
  /// Stall: simulated time per wall time over every `realtime_window_s` of
  /// wall time must stay >= min_realtime_factor.
  double realtime_window_s = 120.0;
  double min_realtime_factor = 1e-4;

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::NonNegative;
    a->Visit(Field("tension_weight_multiple", &tension_weight_multiple, "", NonNegative()));
    a->Visit(Field("max_payload_speed_mps", &max_payload_speed_mps, "m/s", NonNegative()));
    a->Visit(Field("max_payload_spin_radps", &max_payload_spin_radps, "rad/s", NonNegative()));
    a->Visit(Field("max_energy_excess_J", &max_energy_excess_J, "J", NonNegative()));
    a->Visit(Field("below_horizontal_grace_s", &below_horizontal_grace_s, "s", NonNegative()));
    a->Visit(Field("stall_window_s", &stall_window_s, "s", NonNegative()));
    a->Visit(Field("min_mean_step_s", &min_mean_step_s, "s", NonNegative()));
    a->Visit(Field("realtime_window_s", &realtime_window_s, "s", NonNegative()));
    a->Visit(Field("min_realtime_factor", &min_realtime_factor, "", NonNegative()));
  }
};

}  // namespace slung::experiments
