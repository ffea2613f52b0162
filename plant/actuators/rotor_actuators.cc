#include "rotor_actuators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "slung_load_signals.h"
#include "text_format.h"

namespace slung::plant::actuators {

namespace {
void Require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok || !std::isfinite(value)) {
    throw std::invalid_argument("RotorActuators: " + field + " = " + FormatNumber(value) +
                                "; it must be finite and " + rule);
  }
}
}  // namespace

void RotorActuatorsLaw::Saturate(const Eigen::VectorXd& thrust_N, const Eigen::VectorXd& torque_Nm,
                                 Eigen::VectorXd* thrust_s, Eigen::VectorXd* torque_s,
                                 Eigen::VectorXd* thrust_saturated,
                                 Eigen::VectorXd* torque_saturated) const {
  const int n = static_cast<int>(thrust_N.size());
  thrust_s->resize(n);
  torque_s->resize(3 * n);
  thrust_saturated->resize(n);
  torque_saturated->resize(n);
  const double limit[3] = {config.max_torque_xy_Nm, config.max_torque_xy_Nm, config.max_torque_z_Nm};
  for (int j = 0; j < n; ++j) {
    (*thrust_s)(j) = std::clamp(thrust_N(j), config.min_thrust_N, config.max_thrust_N);
    (*thrust_saturated)(j) = (*thrust_s)(j) != thrust_N(j) ? 1.0 : 0.0;
    bool clamped = false;
    for (int i = 0; i < 3; ++i) {
      const double tau = torque_Nm(3 * j + i);
      (*torque_s)(3 * j + i) = std::clamp(tau, -limit[i], limit[i]);
      clamped = clamped || (*torque_s)(3 * j + i) != tau;
    }
    (*torque_saturated)(j) = clamped ? 1.0 : 0.0;
  }
}

double RotorActuatorsLaw::LossFactor(double t_s) const {
  return std::max(0.0, 1.0 - config.thrust_loss_per_s * t_s);
}

RotorActuators::RotorActuators(std::string name, int num_quads, RotorActuatorsConfig config,
                               std::vector<double> initial_thrust_N)
    : LeafSystem(std::move(name)), n_(num_quads), law_{config} {
  const auto& c = config;
  Require(c.min_thrust_N >= 0.0, "min_thrust_N", c.min_thrust_N, ">= 0");
  Require(c.max_thrust_N > c.min_thrust_N, "max_thrust_N", c.max_thrust_N,
          "> min_thrust_N = " + FormatNumber(c.min_thrust_N));
  Require(c.max_torque_xy_Nm > 0.0, "max_torque_xy_Nm", c.max_torque_xy_Nm, "> 0");
  Require(c.max_torque_z_Nm > 0.0, "max_torque_z_Nm", c.max_torque_z_Nm, "> 0");
  Require(c.time_constant_s >= 0.0, "time_constant_s", c.time_constant_s, ">= 0 (0 = no lag)");
  Require(c.thrust_loss_per_s >= 0.0, "thrust_loss_per_s", c.thrust_loss_per_s, ">= 0 (0 = off)");
  if (static_cast<int>(initial_thrust_N.size()) != n_) {
    throw std::invalid_argument("RotorActuators: initial_thrust_N has " +
                                std::to_string(initial_thrust_N.size()) + " entries for " +
                                std::to_string(n_) + " quadrotors; give one per quadrotor");
  }
  namespace s = plant::signals;
  thrust_command_ = &DeclareInputPort("thrust_command", s::Thrust(n_));
  torque_command_ = &DeclareInputPort("torque_command", s::Torque(n_));
  targets_ = DeclareCacheEntry("saturated, loss-scaled targets", Targets{},
                               [this](const Context& ctx, Targets* t) { CalcTargets(ctx, t); });
  const bool lag = c.time_constant_s > 0.0;
  if (lag) {
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4 * n_);
    for (int j = 0; j < n_; ++j) x0(j) = initial_thrust_N[j];
    DeclareContinuousState(x0);
  }
  DeclareOutputs(lag);
}

void RotorActuators::DeclareOutputs(bool lag) {
  namespace s = plant::signals;
  const int n = n_;
  if (lag) {
    DeclareOutputPort("thrust", s::Thrust(n),
                      [n](const Context& ctx, Eigen::VectorXd* y) { *y = ctx.get_continuous_state().head(n); },
                      Feedthrough::kStateOnly);
    DeclareOutputPort("torque", s::Torque(n),
                      [n](const Context& ctx, Eigen::VectorXd* y) { *y = ctx.get_continuous_state().tail(3 * n); },
                      Feedthrough::kStateOnly);
  } else {
    DeclareOutputPort("thrust", s::Thrust(n), [this](const Context& ctx, Eigen::VectorXd* y) {
      *y = targets_.Eval(ctx).thrust_N;
    });
    DeclareOutputPort("torque", s::Torque(n), [this](const Context& ctx, Eigen::VectorXd* y) {
      *y = targets_.Eval(ctx).torque_Nm;
    });
  }
  DeclareOutputPort("thrust_saturated", SignalInfo{{n}, "1", "", "1 when f_c,j was clamped to [f_min, f_max]"},
                    [this](const Context& ctx, Eigen::VectorXd* y) {
                      *y = targets_.Eval(ctx).thrust_saturated;
                    });
  DeclareOutputPort("torque_saturated", SignalInfo{{n}, "1", "", "1 when a component of tau_c,j was clamped"},
                    [this](const Context& ctx, Eigen::VectorXd* y) {
                      *y = targets_.Eval(ctx).torque_saturated;
                    });
  DeclareOutputPort("thrust_loss_factor", SignalInfo{{1}, "1", "", "eta(t) = max(0, 1 - loss t)"},
                    [this](const Context& ctx, Eigen::VectorXd* y) {
                      *y = Eigen::VectorXd::Constant(1, law_.LossFactor(ctx.get_time()));
                    },
                    Feedthrough::kStateOnly);
}

void RotorActuators::CalcTargets(const Context& context, Targets* t) const {
  law_.Saturate(thrust_command_->Eval(context), torque_command_->Eval(context), &t->thrust_N,
                &t->torque_Nm, &t->thrust_saturated, &t->torque_saturated);
  t->thrust_N *= law_.LossFactor(context.get_time());
}

void RotorActuators::DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  const Targets& t = targets_.Eval(context);
  const Eigen::VectorXd& x = context.get_continuous_state();
  xdot->resize(4 * n_);
  xdot->head(n_) = (t.thrust_N - x.head(n_)) / law_.config.time_constant_s;
  xdot->tail(3 * n_) = (t.torque_Nm - x.tail(3 * n_)) / law_.config.time_constant_s;
}

}  // namespace slung::plant::actuators
