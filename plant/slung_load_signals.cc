#include "slung_load_signals.h"

namespace slung::plant::signals {

SignalInfo Thrust(int n) { return {{n}, "N", "", "thrust magnitude f_j along -z of F_j"}; }
SignalInfo Torque(int n) { return {{n, 3}, "N*m", kQuadFrame, "body torque tau_j"}; }
SignalInfo PayloadDisturbanceForce() {
  return {{3}, "N", kInertialFrame, "disturbance force Delta_t at the payload CM"};
}
SignalInfo PayloadDisturbanceTorque() {
  return {{3}, "N*m", kPayloadFrame, "disturbance torque Delta_r on the payload"};
}
SignalInfo QuadDisturbanceForce(int n) {
  return {{n, 3}, "N", kInertialFrame, "disturbance force Delta_j at each quad CM"};
}

SignalInfo PayloadPosition() { return {{3}, "m", kInertialFrame, "payload CM position x_p"}; }
SignalInfo PayloadVelocity() { return {{3}, "m/s", kInertialFrame, "payload CM velocity v_p"}; }
SignalInfo PayloadQuaternion() {
  return {{4}, "1", "F_P -> F_I", "unit quaternion (w, x, y, z) of R_IP"};
}
SignalInfo PayloadRotation() { return {{3, 3}, "1", "F_P -> F_I", "rotation matrix R_IP, row-major"}; }
SignalInfo PayloadAngularVelocity() {
  return {{3}, "rad/s", kPayloadFrame, "payload body rate omega_p"};
}
SignalInfo QuadPosition(int n) { return {{n, 3}, "m", kInertialFrame, "quadrotor CM positions x_qj"}; }
SignalInfo QuadVelocity(int n) {
  return {{n, 3}, "m/s", kInertialFrame, "quadrotor CM velocities v_qj"};
}
SignalInfo QuadQuaternion(int n) {
  return {{n, 4}, "1", "F_j -> F_I", "unit quaternions (w, x, y, z) of R_Ij"};
}
SignalInfo QuadAngularVelocity(int n) {
  return {{n, 3}, "rad/s", kQuadFrame, "quadrotor body rates omega_j"};
}
SignalInfo CableTip(int n) {
  return {{n, 2}, "m", kCableTipFrame, "cable tip coordinates r_j (x, y of L_j)"};
}
SignalInfo CableTipVelocity(int n) { return {{n, 2}, "m/s", kCableTipFrame, "cable tip rates v_j"}; }
SignalInfo QuadSpecificForce(int n) {
  return {{n, 3}, "m/s^2", kQuadFrame,
          "accelerometer reading R_Ij^T (a_qj - g_I) at the quad CM"};
}

SignalInfo EffectiveForceDisturbance() {
  return {{3}, "N", kInertialFrame, "effective force disturbance Delta_T (Eq. 7)"};
}
SignalInfo EffectiveTorqueDisturbance() {
  return {{3}, "N*m", kPayloadFrame, "effective torque disturbance Delta_R (Eq. 7)"};
}
SignalInfo PerpendicularQuadDisturbance(int n) {
  return {{n, 3}, "N", kInertialFrame, "cable-perpendicular quad disturbances Delta_perp_j (Eq. 7)"};
}

}  // namespace slung::plant::signals
