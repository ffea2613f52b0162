#pragma once

#include <memory>

#include "attitude_tracker.h"
#include "imu.h"
#include "motion_capture.h"
#include "rotor_actuators.h"
#include "closed_loop_config.h"
#include "closed_loop_metrics.h"
#include "diagram.h"
#include "disturbance_truth.h"
#include "hdf5_file.h"
#include "path_following_controller.h"
#include "slung_load_diagram.h"
#include "ude_estimator.h"

namespace slung::experiments {

/// The closed loop of the paper, Fig. 2:
///
///   plant ──(sampled at 100 Hz)──► estimator (UDE) ──► controller (virtual force + lift)
///     ▲                                                   │ f_v,j, ψ_j
///     └── thrust f_j, torque τ_j ◄── attitude_tracker (500 Hz) ◄┘
///
/// Every controller block is a discrete system that samples its inputs at its
/// own update times and holds its outputs (state-only ports) until the next
/// update: the zero-order holds between the continuous plant and the discrete
/// controller. Systems: "plant", "disturbance", "noise", "estimator",
/// "controller", "attitude_tracker", "disturbance_truth" (Δ_T, Δ_R, Δ_⊥j
/// computed from the disturbance inputs and the plant state), and the logger.
///
/// Logged (HDF5 group = system unless noted):
/// - /plant/* and /disturbance/* at the scenario's log period;
/// - /controller/* at the controller period, each port under its own name:
///   the outer loop's logged_outputs() (control::OuterLoop: virtual_force and
///   the path report, then the type's own, for the paper's controller
///   equilibrium_lift, cable_tip_command and filter_state), and the tracker's
///   thrust (f_j) and torque sampled on the controller's time axis;
/// - /attitude_tracker/* at the inner-loop period;
/// - /estimator/* at the estimator period: delta_T_hat, delta_R_hat,
///   delta_perp_hat and their truths delta_T_true, delta_R_true, delta_perp_true.
///
/// The lab models of ClosedLoopConfig::lab, when enabled, sit between the
/// plant and the controller blocks (all off by default):
/// - "mocap" (MotionCapture): the controller and the UDE read the payload pose
///   and velocity, the cable tips and the quad attitudes from it instead of the
///   plant; logged in /mocap/* at its period (with `dropped`);
/// - "imu" (Imu): the inner loop reads ω_j from the gyro, and the UDE with
///   estimator.use_imu reads the accelerometer; the inner loop takes R_Ij from
///   the plant (an ideal onboard attitude estimate); /imu/* at its period,
///   with the true biases;
/// - "actuators" (RotorActuators): between the inner loop's commands and the
///   plant; the UDE still reads the commanded thrust, so saturation, lag and
///   thrust loss appear to it as disturbances; /actuators/* at the inner-loop
///   period (thrust, torque, thrust_saturated, torque_saturated, thrust_loss_factor);
/// - "px4_attitude" (Px4AttitudeController) replaces "attitude_tracker"; logged
///   in /px4_attitude/* at its period;
/// - the attachment offset d_j is applied to the true plant only.
struct ClosedLoopDiagram {
  std::unique_ptr<Diagram> diagram;
  plant::SlungLoadPlantBase* plant = nullptr;
  /// The outer loop of `controller.type` (PathFollowingController by default).
  control::OuterLoop* controller = nullptr;
  /// The inner loop: control::AttitudeTracker or control::Px4AttitudeController.
  LeafSystem* tracker = nullptr;
  estimation::UdeEstimator* estimator = nullptr;
  estimation::DisturbanceTruth* truth = nullptr;
  /// Recorders for the /summary metrics (see closed_loop_metrics.h): the
  /// controller's segment_index, position_error, attitude_error, payload_yaw_command and
  /// torque; the estimates and truths; the plant's cable_tension, cable_tip
  /// and payload_euler_deg; the tracker's saturation flags.
  MetricSinks metrics;
};

/// Builds the closed loop; logs into `file` (no logging when null).
ClosedLoopDiagram BuildClosedLoopDiagram(const ScenarioConfig& scenario,
                                         const ClosedLoopConfig& closed_loop,
                                         std::shared_ptr<RecordSink> file);

}  // namespace slung::experiments
