#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagram_builder.h"
#include "leaf_system.h"

namespace slung::control {

/// The contract between an outer loop and the rest of the closed loop: what
/// every outer loop gives the inner loops (AttitudeLoopInputs reads it) and
/// what /summary, the logs and `slung view` read of it. It is the output-side
/// counterpart of plant::SlungLoadMeasurementInputs.
///
/// An outer loop is a discrete block at period_s(): at each update t_k it
/// samples its inputs and writes its outputs, which hold on (t_k, t_k+1]
/// (state-only ports, no direct feedthrough). The closed loop feeds every input
/// whose name is an output of the plant (or of the motion-capture model when
/// it is on) or of the UDE (`delta_T_hat`, `delta_R_hat`, `delta_perp_hat`),
/// so a derived class declares the inputs it wants by name and nothing else.
///
/// Output ports, declared by DeclareContractOutputs in this order:
/// - the command, to the inner loops:
///   - `virtual_force` (N×3, N, F_I): f_v,j, the force each quad is to
///     produce (thrust along its body z plus gravity's share is the inner
///     loop's business). Before the first update: the hover trim given to the
///     constructor, −(m_j + a_j m_p) g_I for the usual weights;
///   - `quad_yaw_command` (N, rad): ψ_j of Eq. (19);
///   - `sample_time` (1, s): the time of the update behind the command (0
///     before the first update), from which the trackers difference the
///     desired attitude;
///   - `sampled` (1, 0 or 1): 0 until the first update, then 1. The inner loops
///     hold the trim attitude, with no desired rate, while it is 0;
/// - the path report, for /summary, the logs and the viewer:
///   `segment_index` (1, 0-based), `position_error` e_p (3, m, F_I),
///   `velocity_error` e_v (3, m/s, F_I), `attitude_error` e_r (3, 1, F_P) and
///   `payload_yaw_command` ψ_d (1, rad).
///
/// Logged under /controller at period_s(): `virtual_force`, the path report
/// and every port declared with DeclareLoggedOutput (logged_outputs()).
class OuterLoop : public LeafSystem {
 public:
  int num_quads() const { return n_; }
  double period_s() const { return period_s_; }
  /// The output ports written to /controller, in declaration order.
  const std::vector<std::string>& logged_outputs() const { return logged_; }

  /// One update's command (sizes N×3 and N).
  struct Command {
    std::vector<Eigen::Vector3d> f_v_I_N;  ///< f_v,j, N, F_I.
    Eigen::VectorXd quad_yaw_rad;          ///< ψ_j, rad.
  };
  /// One update's path report.
  struct Report {
    int segment_index = 0;
    Eigen::Vector3d e_p_I_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d e_v_I_mps = Eigen::Vector3d::Zero();
    Eigen::Vector3d e_r = Eigen::Vector3d::Zero();  ///< F_P, dimensionless.
    double payload_yaw_command_rad = 0.0;
  };

 protected:
  /// Throws std::invalid_argument unless num_quads ≥ 1 and period_s > 0.
  OuterLoop(std::string name, int num_quads, double period_s);

  /// Declares the contract's ports. `hover_trim_I_N` (N×3) is `virtual_force`
  /// before the first update, `initial_yaw_rad` (N) `quad_yaw_command`, and
  /// `initial_payload_yaw_rad` `payload_yaw_command`. Call it once, in the
  /// derived constructor.
  void DeclareContractOutputs(const Eigen::VectorXd& hover_trim_I_N, const Eigen::VectorXd& initial_yaw_rad,
                              double initial_payload_yaw_rad);
  /// A state output port of the derived loop, logged under /controller.
  DiscreteStateIndex DeclareLoggedOutput(std::string name, SignalInfo info,
                                         const Eigen::VectorXd& default_value);
  DiscreteStateIndex DeclareLoggedOutput(std::string name, SignalInfo info);

  /// Writes the command of the update at time `t_s`, and marks it sampled.
  /// Throws std::invalid_argument when its sizes are not N×3 and N (a
  /// non-finite value passes: the sanity monitor ends the run on it).
  void WriteCommand(double t_s, const Command& command, DiscreteValues* next) const;
  void WriteReport(const Report& report, DiscreteValues* next) const;

 private:
  struct Ports {
    DiscreteStateIndex virtual_force, quad_yaw_command, sample_time, sampled, segment_index,
        position_error, velocity_error, attitude_error, payload_yaw_command;
  };
  int n_;
  double period_s_;
  Ports out_;
  std::vector<std::string> logged_;
};

/// Connects an outer loop's command ports to an inner loop's AttitudeLoopInputs:
/// `virtual_force`, `quad_yaw_command`, `sample_time` → `reference_sample_time`
/// and `sampled` → `reference_sampled`.
void ConnectCommand(const System& outer_loop, const System& inner_loop, DiagramBuilder* builder);

}  // namespace slung::control
