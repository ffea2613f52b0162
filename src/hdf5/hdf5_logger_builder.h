#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diagram_builder.h"
#include "hdf5_file.h"
#include "hdf5_logger.h"
#include "name_value.h"

namespace slung {

/// Collects output ports to log, then adds one Hdf5Logger to a
/// DiagramBuilder and connects every port to it:
///
///   Hdf5LoggerBuilder logs(file);
///   logs.Log(plant.GetOutputPort("angle"), 0.01);            // → /pendulum/angle
///   logs.Log(hold.GetOutputPort("y"), 0.01, "controller", "torque_Nm");
///   logs.AddTo(&builder);
///
/// Ports logged into the same group must share the period (one time dataset
/// per group).
class Hdf5LoggerBuilder {
 public:
  /// Which logged signals reach the file, and how often.
  struct Selection {
    /// Entries "*" (everything), "group" or "group/signal"; a port is logged
    /// when any entry matches it.
    std::vector<std::string> keep = {"*"};
    /// Each kept group is logged every k·(its own period), s, with k >= 1 the
    /// smallest integer such that k·own >= period_s (decimation on the
    /// group's own sample grid). Any period_s <= own gives k = 1, so 0 (the
    /// default, the bottom of the range, not a sentinel) logs every group at
    /// its own period.
    double period_s = 0.0;

    /// `[log]` (/config, /diag and /summary are always written).
    template <typename Archive>
    void Serialize(Archive* a) {
      a->Visit(schema::Field("keep", &keep));
      a->Visit(schema::Field("period_s", &period_s, "s", schema::NonNegative()));
    }

    bool Keeps(const std::string& group, const std::string& signal) const;
    /// The logging period, s, of a group whose own period is own_period_s.
    double Period(double own_period_s) const;
  };

  explicit Hdf5LoggerBuilder(std::shared_ptr<RecordSink> file);

  /// Applies `selection` to the Log() calls that follow.
  void set_selection(Selection selection) { selection_ = std::move(selection); }

  /// Logs `port` every `period_s` into `/<group>/<signal>`; `group` defaults
  /// to the port's system name and `signal` to the port name. `info` defaults
  /// to the port's SignalInfo. Ports the selection drops are ignored. Throws std::invalid_argument when the group
  /// already has a different period or the signal is logged twice.
  void Log(const OutputPort& port, double period_s, const std::string& group = "",
           const std::string& signal = "");

  /// Adds the logger (named `name`) to `builder` and connects the logged ports.
  /// The builder is empty afterwards.
  Hdf5Logger& AddTo(DiagramBuilder* builder, const std::string& name = "hdf5_logger");

 private:
  struct Entry {
    const OutputPort* port;
    std::string group;
    std::string signal;
  };
  std::shared_ptr<RecordSink> file_;
  Selection selection_;
  std::vector<Hdf5LogGroup> groups_;
  std::vector<Entry> entries_;
};

}  // namespace slung
