#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diagram.h"
#include "hdf5_file.h"
#include "slung_load_plant_base.h"
#include "state_snapshot.h"

namespace slung::experiments {

/// Watches a running slung-load simulation after every integrator step and
/// records, in /diag of the HDF5 file, when each condition starts and ends:
///
/// | name                 | condition (value logged)                                     |
/// |----------------------|--------------------------------------------------------------|
/// | quaternion_drift     | max |‖q‖ − 1| over payload and quads > 1e-6                  |
/// | constraint_violation | max_j ||L_j| − l_j| over taut cables > 1e-6 m                |
/// | cable_near_horizontal| max_j |r_j|/l_j > 0.95 (the reduced model's validity limit)   |
/// | negative_tension     | min_j signed tension < 0 N (reduced model only: its cables   |
/// |                      | would go slack, which it cannot represent)                    |
/// | thrust_saturation    | a quad's thrust limit active for longer than 0.5 s           |
///
/// Each condition is a group `/diag/<name>` with datasets t (s), value and
/// active (1 at onset, 0 when it clears; the value at a clear is the worst
/// seen during the episode). Non-finite states are the Simulator's own
/// failure. A rope constraint violated by more than 1e-3 m stops the run
/// (Check returns false) since the trajectory is then meaningless.
class RunDiagnostics {
 public:
  /// `tracker` may be null (no saturation check). `file` may be null (checks only).
  RunDiagnostics(const Diagram& diagram, const plant::SlungLoadPlantBase& plant,
                 const System* tracker, std::shared_ptr<RecordSink> file);
  ~RunDiagnostics();

  /// The Simulator monitor: updates every condition at the root context.
  bool Check(const Context& root, std::string* reason);

  /// Onsets seen so far, per condition name.
  int onsets(const std::string& name) const;

 private:
  struct Condition;
  void Update(Condition* c, bool now, double t, double value);
  // Quaternion drift, constraint violation, near-horizontal cables.
  void CheckStateConditions(const Context& plant_context, double t);

  const Diagram& diagram_;
  const plant::SlungLoadPlantBase& plant_;
  const System* tracker_;
  std::shared_ptr<RecordSink> file_;
  const OutputPort& cable_vector_port_;
  const OutputPort& cable_taut_port_;
  const OutputPort* tension_signed_port_;  ///< null when the plant has none.
  const OutputPort* saturated_port_;       ///< null without a tracker port.
  std::vector<std::unique_ptr<Condition>> conditions_;
  double saturated_since_s_ = -1.0;
  StateSnapshot snapshot_;  ///< the plant state of the last state-condition check.
  double violation_m_ = 0.0;
  int worst_cable_ = 0;
};

}  // namespace slung::experiments
