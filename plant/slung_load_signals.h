#pragma once

#include "signal_info.h"

/// The signals of the slung-load system, defined once. The plant declares its
/// ports with them, and every system that reads or drives the plant (the
/// controller, the attitude tracker, the UDE, the disturbance truth, the
/// experiments) declares its matching ports with the same definitions, so a
/// DiagramBuilder connection between them is checked for shape, units and
/// frame, not only for size.
///
/// Frames: F_I is the inertial NED frame, F_P the payload body frame, F_j the
/// body frame of quadrotor j (front-right-down). "F_P -> F_I" marks an
/// orientation that maps F_P components to F_I components (R_IP). Cable tips
/// r_j are the (x, y) components in F_I of the cable vector L_j (paper Eq. 1).
namespace slung::plant::signals {

inline constexpr const char* kInertialFrame = "F_I (NED)";
inline constexpr const char* kPayloadFrame = "F_P";
inline constexpr const char* kQuadFrame = "F_j (FRD body)";
inline constexpr const char* kCableTipFrame = "F_I (x, y)";

// Plant inputs.
SignalInfo Thrust(int num_quads);                ///< f_j along -z of F_j, N.
SignalInfo Torque(int num_quads);                ///< tau_j in F_j, N*m.
SignalInfo PayloadDisturbanceForce();            ///< Delta_t at the payload CM, N, F_I.
SignalInfo PayloadDisturbanceTorque();           ///< Delta_r on the payload, N*m, F_P.
SignalInfo QuadDisturbanceForce(int num_quads);  ///< Delta_j at each quad CM, N, F_I.

// Plant state outputs.
SignalInfo PayloadPosition();                    ///< x_p, m, F_I.
SignalInfo PayloadVelocity();                    ///< v_p, m/s, F_I.
SignalInfo PayloadQuaternion();                  ///< R_IP as (w, x, y, z).
SignalInfo PayloadRotation();                    ///< R_IP, row-major 3x3.
SignalInfo PayloadAngularVelocity();             ///< omega_p, rad/s, F_P.
SignalInfo QuadPosition(int num_quads);          ///< x_qj, m, F_I.
SignalInfo QuadVelocity(int num_quads);          ///< v_qj, m/s, F_I.
SignalInfo QuadQuaternion(int num_quads);        ///< R_Ij as (w, x, y, z).
SignalInfo QuadAngularVelocity(int num_quads);   ///< omega_j, rad/s, F_j.
SignalInfo CableTip(int num_quads);              ///< r_j, m.
SignalInfo CableTipVelocity(int num_quads);      ///< v_j = dr_j/dt, m/s.
SignalInfo QuadSpecificForce(int num_quads);     ///< accelerometer R_Ij^T (a_qj - g_I), m/s^2, F_j.

// Effective disturbances of the reduced model (Eq. 7): the UDE estimates them
// and DisturbanceTruth computes them from the applied disturbances.
SignalInfo EffectiveForceDisturbance();              ///< Delta_T, N, F_I.
SignalInfo EffectiveTorqueDisturbance();             ///< Delta_R, N*m, F_P.
SignalInfo PerpendicularQuadDisturbance(int num_quads);  ///< Delta_perp_j, N, F_I.

}  // namespace slung::plant::signals
