#include "leaf_system.h"

#include <cmath>
#include <stdexcept>
#include "text_format.h"

namespace slung {

std::unique_ptr<Context> LeafSystem::CreateDefaultContext() const {
  auto context = std::make_unique<Context>(this);
  context->InitLeaf(num_continuous_, default_xd_, default_parameters_, num_input_ports(),
                    num_output_ports());
  context->get_mutable_continuous_state() = default_x_;
  SetDefaultState(context.get());
  return context;
}

void LeafSystem::CalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  CheckContext(context);
  xdot->resize(num_continuous_);
  if (num_continuous_ > 0) DoCalcTimeDerivatives(context, xdot);
}

bool LeafSystem::ProjectState(Context*, double, Eigen::VectorXd*) const { return true; }

void LeafSystem::GetLeaves(Context* context,
                           std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const {
  CheckContext(*context);
  leaves->emplace_back(this, context);
}

const InputPort& LeafSystem::DeclareInputPort(std::string name, SignalInfo info) {
  return AddInputPort(std::move(name), std::move(info));
}

const OutputPort& LeafSystem::DeclareOutputPort(std::string name, SignalInfo info,
                                                CalcCallback calc, Feedthrough feedthrough) {
  calcs_.push_back(std::move(calc));
  return AddOutputPort(std::move(name), std::move(info),
                       feedthrough == Feedthrough::kDependsOnInputs);
}

void LeafSystem::DeclareContinuousState(const Eigen::VectorXd& default_value) {
  num_continuous_ = static_cast<int>(default_value.size());
  default_x_ = default_value;
}

int LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& default_value) {
  default_xd_.push_back(default_value);
  return static_cast<int>(default_xd_.size()) - 1;
}

void LeafSystem::DeclareNumericParameters(const Eigen::VectorXd& default_value) {
  default_parameters_ = default_value;
}

namespace {
void CheckPeriod(const std::string& system, double period_s, double offset_s) {
  // Event times are offset + k·period with k a long and resolved to ~1e-12
  // relative, so absurdly short periods are refused.
  if (!std::isfinite(period_s) || !(period_s >= 1e-9)) {
    throw std::invalid_argument("system '" + system + "': event period_s must be finite and >= 1e-9 s, got " +
                                FormatNumber(period_s));
  }
  if (!std::isfinite(offset_s) || offset_s < 0.0) {
    throw std::invalid_argument("system '" + system + "': event offset_s must be finite and >= 0, got " +
                                FormatNumber(offset_s));
  }
}
}  // namespace

void LeafSystem::DeclarePeriodicDiscreteUpdate(
    double period_s, double offset_s, std::function<void(const Context&, DiscreteValues*)> update,
    std::string description) {
  CheckPeriod(name(), period_s, offset_s);
  PeriodicEvent event;
  event.kind = PeriodicEvent::Kind::kDiscreteUpdate;
  event.period_s = period_s;
  event.offset_s = offset_s;
  event.description = std::move(description);
  event.update = std::move(update);
  events_.push_back(std::move(event));
}

void LeafSystem::DeclarePeriodicPublish(double period_s, double offset_s,
                                        std::function<void(const Context&)> publish,
                                        std::string description) {
  CheckPeriod(name(), period_s, offset_s);
  PeriodicEvent event;
  event.kind = PeriodicEvent::Kind::kPublish;
  event.period_s = period_s;
  event.offset_s = offset_s;
  event.description = std::move(description);
  event.publish = std::move(publish);
  events_.push_back(std::move(event));
}

void LeafSystem::DeclareWitnessFunction(WitnessFunction witness) {
  if (!witness.guard || !witness.handler) {
    throw std::invalid_argument("system '" + name() + "': witness '" + witness.description +
                                "' needs both a guard and a handler");
  }
  witnesses_.push_back(std::move(witness));
}

void LeafSystem::SetDefaultState(Context*) const {}

void LeafSystem::DoCalcTimeDerivatives(const Context&, Eigen::VectorXd*) const {
  throw std::logic_error("system '" + name() +
                         "' declares continuous state but does not override DoCalcTimeDerivatives");
}

void LeafSystem::DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const {
  calcs_.at(index)(context, value);
}

}  // namespace slung
