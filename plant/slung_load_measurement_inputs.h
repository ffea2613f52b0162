#pragma once

#include "leaf_system.h"
#include "slung_load_measurement.h"

namespace slung::plant {

/// The input ports of a block that samples the plant's outputs into a
/// math::SlungLoadMeasurement, declared in this order with the plant's
/// SignalInfo (slung_load_signals.h):
/// `payload_position` (3, m, F_I; unless omitted), `payload_velocity`
/// (3, m/s, F_I), `payload_rotation` (9, row-major R_IP),
/// `payload_angular_velocity` (3, rad/s, F_P), `cable_tip` (N×2, m, F_I x,y),
/// `cable_tip_velocity` (N×2, m/s, F_I x,y).
class SlungLoadMeasurementInputs {
 public:
  enum class Position { kDeclare, kOmit };

  /// No ports; Eval throws until assigned from a declaring instance.
  SlungLoadMeasurementInputs() = default;
  /// Declares the ports through `declare` (the block's
  /// LeafSystem::input_port_declarer(), in its constructor).
  SlungLoadMeasurementInputs(int num_quads, Position position, const InputPortDeclarer& declare);

  /// The measurement from the ports' values in `context` (the block's);
  /// x_p = 0 when the position port was omitted.
  math::SlungLoadMeasurement Eval(const Context& context) const;

 private:
  const InputPort* payload_position_ = nullptr;  // null when omitted
  const InputPort* payload_velocity_ = nullptr;
  const InputPort* payload_rotation_ = nullptr;
  const InputPort* payload_angular_velocity_ = nullptr;
  const InputPort* cable_tip_ = nullptr;
  const InputPort* cable_tip_velocity_ = nullptr;
};

}  // namespace slung::plant
