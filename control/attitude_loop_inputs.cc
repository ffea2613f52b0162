#include "attitude_loop_inputs.h"

#include "slung_load_signals.h"

namespace slung::control {

AttitudeLoopInputs::AttitudeLoopInputs(int num_quads, const InputPortDeclarer& declare) {
  const int n = num_quads;
  namespace sig = plant::signals;
  virtual_force = &declare("virtual_force",
                           SignalInfo{{n, 3}, "N", sig::kInertialFrame, "virtual control force f_v,j"});
  quad_yaw_command = &declare("quad_yaw_command", SignalInfo{{n}, "rad", "", "yaw command psi_j"});
  reference_sample_time = &declare(
      "reference_sample_time",
      SignalInfo{{1}, "s", "", "time of the outer-loop update behind f_v"});
  reference_sampled = &declare(
      "reference_sampled", SignalInfo{{1}, "1", "", "1 once the outer loop has updated, else 0"});
  quad_quaternion = &declare("quad_quaternion", sig::QuadQuaternion(n));
  quad_angular_velocity = &declare("quad_angular_velocity", sig::QuadAngularVelocity(n));
}

AttitudeLoopInputs::Values AttitudeLoopInputs::Eval(const Context& context) const {
  std::optional<double> sample_time;
  if (reference_sampled->Eval(context)(0) != 0.0) sample_time = reference_sample_time->Eval(context)(0);
  return Values{virtual_force->Eval(context), quad_yaw_command->Eval(context), sample_time,
                quad_quaternion->Eval(context), quad_angular_velocity->Eval(context)};
}

}  // namespace slung::control
