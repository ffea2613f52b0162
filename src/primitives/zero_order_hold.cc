#include "zero_order_hold.h"

#include <stdexcept>

namespace slung {

ZeroOrderHold::ZeroOrderHold(std::string name, SignalInfo info, double period_s, double offset_s)
    : LeafSystem(std::move(name)), period_s_(period_s), offset_s_(offset_s) {
  const int n = info.size();
  if (n <= 0) {
    throw std::invalid_argument("ZeroOrderHold '" + this->name() + "': info.size() must be > 0, got " +
                                std::to_string(n) + "; give a non-empty shape");
  }
  DeclareInputPort("u", info);
  const DiscreteStateIndex group = DeclareStateOutputPort("y", info, Eigen::VectorXd::Zero(n));
  DeclarePeriodicDiscreteUpdate(
      period_s, offset_s,
      [this, group](const Context& context, DiscreteValues* next) {
        (*next)[group] = EvalInput(context, 0);
      },
      "sample u into the held value");
}

void ZeroOrderHold::SetInitialHeldValue(Context* context, const Eigen::VectorXd& value) const {
  CheckContext(*context);
  Eigen::VectorXd& held = context->get_mutable_discrete_state(0);
  if (value.size() != held.size()) {
    throw std::invalid_argument("ZeroOrderHold '" + name() + "': initial held value has size " +
                                std::to_string(value.size()) + ", expected " +
                                std::to_string(held.size()) + " (the size of port 'u')");
  }
  held = value;
}

}  // namespace slung
