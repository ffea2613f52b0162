#include "pd_controller.h"

#include <cmath>
#include <stdexcept>

namespace slung::experiments {

PdController::PdController(std::string name, double kp_Nm_per_rad, double kd_Nms_per_rad,
                           double target_angle_rad)
    : LeafSystem(std::move(name)), kp_(kp_Nm_per_rad), kd_(kd_Nms_per_rad), target_rad_(target_angle_rad) {
  auto check_gain = [](double value, const char* field) {
    if (!std::isfinite(value) || value < 0.0) {
      throw std::invalid_argument(std::string("PdController: ") + field + " = " +
                                  std::to_string(value) + " is invalid; use a finite gain >= 0");
    }
  };
  check_gain(kp_, "kp");
  check_gain(kd_, "kd");
  if (!std::isfinite(target_rad_)) {
    throw std::invalid_argument("PdController: target_angle_rad is not finite; use a finite angle");
  }
  const InputPort& angle = DeclareInputPort("angle", SignalInfo{{1}, "rad", "", "measured angle"});
  const InputPort& rate = DeclareInputPort("rate", SignalInfo{{1}, "rad/s", "", "measured rate"});
  const int angle_index = angle.index();
  const int rate_index = rate.index();
  DeclareOutputPort("torque", SignalInfo{{1}, "N*m", "about +z_W (pin axis)", "PD torque command"},
                    [this, angle_index, rate_index](const Context& context, Eigen::VectorXd* y) {
                      const double theta = EvalInput(context, angle_index)[0];
                      const double rate_value = EvalInput(context, rate_index)[0];
                      (*y)[0] = kp_ * (target_rad_ - theta) - kd_ * rate_value;
                    });
}

}  // namespace slung::experiments
