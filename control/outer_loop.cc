#include "outer_loop.h"

#include <stdexcept>

#include "slung_load_signals.h"
#include "text_format.h"

namespace slung::control {

OuterLoop::OuterLoop(std::string name, int num_quads, double period_s)
    : LeafSystem(std::move(name)), n_(num_quads), period_s_(period_s) {
  if (n_ < 1) throw std::invalid_argument("OuterLoop: num_quads = " + std::to_string(n_) + " must be >= 1");
  if (!(period_s_ > 0.0)) {
    throw std::invalid_argument("OuterLoop: period_s = " + FormatNumber(period_s_) + " s must be > 0");
  }
}

void OuterLoop::DeclareContractOutputs(const Eigen::VectorXd& hover_trim_I_N,
                                       const Eigen::VectorXd& initial_yaw_rad,
                                       double initial_payload_yaw_rad) {
  const int n = n_;
  const std::string fI = plant::signals::kInertialFrame;
  out_.virtual_force = DeclareStateOutputPort(
      "virtual_force", {{n, 3}, "N", fI, "virtual control force f_v,j (Eq. 15)"}, hover_trim_I_N);
  out_.quad_yaw_command = DeclareStateOutputPort(
      "quad_yaw_command", {{n}, "rad", "", "quadrotor yaw command psi_j for Eq. 19"}, initial_yaw_rad);
  out_.sample_time = DeclareStateOutputPort(
      "sample_time", {{1}, "s", "", "time of the update that produced the command (0 before)"});
  out_.sampled = DeclareStateOutputPort("sampled", {{1}, "1", "", "1 once the first update has run, else 0"});
  out_.segment_index = DeclareLoggedOutput("segment_index", {{1}, "1", "", "active path segment, 0-based"});
  out_.position_error = DeclareLoggedOutput("position_error", {{3}, "m", fI, "path position error e_p"});
  out_.velocity_error = DeclareLoggedOutput("velocity_error", {{3}, "m/s", fI, "path velocity error e_v"});
  out_.attitude_error =
      DeclareLoggedOutput("attitude_error", {{3}, "1", "F_P", "payload attitude error e_r (Eq. 10)"});
  out_.payload_yaw_command =
      DeclareLoggedOutput("payload_yaw_command", {{1}, "rad", "", "payload yaw command psi_d"},
                          Eigen::VectorXd::Constant(1, initial_payload_yaw_rad));
  logged_.insert(logged_.begin(), "virtual_force");
}

DiscreteStateIndex OuterLoop::DeclareLoggedOutput(std::string name, SignalInfo info,
                                                  const Eigen::VectorXd& default_value) {
  logged_.push_back(name);
  return DeclareStateOutputPort(std::move(name), std::move(info), default_value);
}

DiscreteStateIndex OuterLoop::DeclareLoggedOutput(std::string name, SignalInfo info) {
  const int size = info.size();
  return DeclareLoggedOutput(std::move(name), std::move(info), Eigen::VectorXd::Zero(size));
}

void OuterLoop::WriteCommand(double t_s, const Command& command, DiscreteValues* next) const {
  const int n = n_;
  if (static_cast<int>(command.f_v_I_N.size()) != n || command.quad_yaw_rad.size() != n) {
    throw std::invalid_argument(name() + ": the command has " + std::to_string(command.f_v_I_N.size()) +
                                " forces and " + std::to_string(command.quad_yaw_rad.size()) +
                                " yaw angles for " + std::to_string(n) + " quadrotors");
  }
  DiscreteValues& y = *next;
  for (int j = 0; j < n; ++j) {
    y[out_.virtual_force].segment<3>(3 * j) = command.f_v_I_N[j];
  }
  y[out_.quad_yaw_command] = command.quad_yaw_rad;
  y[out_.sample_time](0) = t_s;
  y[out_.sampled](0) = 1.0;
}

void OuterLoop::WriteReport(const Report& report, DiscreteValues* next) const {
  DiscreteValues& y = *next;
  y[out_.segment_index](0) = report.segment_index;
  y[out_.position_error] = report.e_p_I_m;
  y[out_.velocity_error] = report.e_v_I_mps;
  y[out_.attitude_error] = report.e_r;
  y[out_.payload_yaw_command](0) = report.payload_yaw_command_rad;
}

void ConnectCommand(const System& outer_loop, const System& inner_loop, DiagramBuilder* builder) {
  for (const char* port : {"virtual_force", "quad_yaw_command"}) {
    builder->Connect(outer_loop.GetOutputPort(port), inner_loop.GetInputPort(port));
  }
  builder->Connect(outer_loop.GetOutputPort("sample_time"), inner_loop.GetInputPort("reference_sample_time"));
  builder->Connect(outer_loop.GetOutputPort("sampled"), inner_loop.GetInputPort("reference_sampled"));
}

}  // namespace slung::control
