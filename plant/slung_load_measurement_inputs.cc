#include "slung_load_measurement_inputs.h"

#include <stdexcept>

#include "slung_load_signals.h"

namespace slung::plant {

SlungLoadMeasurementInputs::SlungLoadMeasurementInputs(int num_quads, Position position,
                                                       const InputPortDeclarer& declare) {
  const int n = num_quads;
  if (position == Position::kDeclare) {
    payload_position_ = &declare("payload_position", signals::PayloadPosition());
  }
  payload_velocity_ = &declare("payload_velocity", signals::PayloadVelocity());
  payload_rotation_ = &declare("payload_rotation", signals::PayloadRotation());
  payload_angular_velocity_ = &declare("payload_angular_velocity", signals::PayloadAngularVelocity());
  cable_tip_ = &declare("cable_tip", signals::CableTip(n));
  cable_tip_velocity_ = &declare("cable_tip_velocity", signals::CableTipVelocity(n));
}

math::SlungLoadMeasurement SlungLoadMeasurementInputs::Eval(const Context& context) const {
  if (payload_velocity_ == nullptr) {
    throw std::logic_error(
        "SlungLoadMeasurementInputs::Eval before the ports were declared; assign it from the "
        "declaring constructor first");
  }
  return math::SlungLoadMeasurement::FromPortValues(
      payload_position_ != nullptr ? payload_position_->Eval(context)
                                   : Eigen::VectorXd(Eigen::VectorXd::Zero(3)),
      payload_velocity_->Eval(context), payload_rotation_->Eval(context),
      payload_angular_velocity_->Eval(context), cable_tip_->Eval(context),
      cable_tip_velocity_->Eval(context));
}

}  // namespace slung::plant
