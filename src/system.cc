#include "system.h"

#include <stdexcept>

namespace slung {

std::string InputPort::Describe() const {
  return "input port '" + name_ + "' of system '" + system_->name() + "'";
}

std::string OutputPort::Describe() const {
  return "output port '" + name_ + "' of system '" + system_->name() + "'";
}

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  return system_->EvalInput(context, index_);
}

void InputPort::FixValue(Context* context, const Eigen::VectorXd& value) const {
  if (value.size() != size()) {
    throw std::invalid_argument("cannot fix " + Describe() + ": expected size " +
                                std::to_string(size()) + ", got " + std::to_string(value.size()));
  }
  context->SetFixedInput(index_, value);
}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  return system_->EvalOutput(context, index_);
}

const InputPort& System::get_input_port(int index) const {
  if (index < 0 || index >= num_input_ports()) {
    throw std::out_of_range("system '" + name_ + "' has no input port " + std::to_string(index));
  }
  return *inputs_[index];
}

const OutputPort& System::get_output_port(int index) const {
  if (index < 0 || index >= num_output_ports()) {
    throw std::out_of_range("system '" + name_ + "' has no output port " + std::to_string(index));
  }
  return *outputs_[index];
}

namespace {
template <typename Ports>
std::string PortNames(const Ports& ports) {
  std::string names;
  for (const auto& p : ports) names += (names.empty() ? "" : ", ") + p->name();
  return names.empty() ? "(none)" : names;
}
}  // namespace

const InputPort& System::GetInputPort(const std::string& name) const {
  for (const auto& p : inputs_) {
    if (p->name() == name) return *p;
  }
  throw std::invalid_argument("system '" + name_ + "' has no input port '" + name +
                              "'; its input ports are: " + PortNames(inputs_));
}

const OutputPort& System::GetOutputPort(const std::string& name) const {
  for (const auto& p : outputs_) {
    if (p->name() == name) return *p;
  }
  throw std::invalid_argument("system '" + name_ + "' has no output port '" + name +
                              "'; its output ports are: " + PortNames(outputs_));
}

bool System::HasInputPort(const std::string& name) const {
  for (const auto& p : inputs_) {
    if (p->name() == name) return true;
  }
  return false;
}

bool System::HasOutputPort(const std::string& name) const {
  for (const auto& p : outputs_) {
    if (p->name() == name) return true;
  }
  return false;
}

const Eigen::VectorXd& System::EvalOutput(const Context& context, int index) const {
  CheckContext(context);
  if (index < 0 || index >= num_output_ports()) get_output_port(index);  // throws, naming the port
  const OutputPort& port = *outputs_[index];
  Context::OutputCache& entry = context.output_cache(index);
  const std::uint64_t version =
      port.reads_discrete_state_only() ? context.discrete_version() : context.version();
  if (entry.version != version) {
    entry.value.resize(port.size());
    DoCalcOutput(context, index, &entry.value);
    if (entry.value.size() != port.size()) {
      throw std::logic_error(port.Describe() + " produced " + std::to_string(entry.value.size()) +
                             " values, declared " + std::to_string(port.size()));
    }
    // Computing an output never changes the context, so the version read
    // before the computation is still current.
    entry.version = version;
  }
  return entry.value;
}

const Eigen::VectorXd& System::EvalInput(const Context& context, int index) const {
  CheckContext(context);
  if (index < 0 || index >= num_input_ports()) get_input_port(index);  // throws, naming the port
  if (const Eigen::VectorXd* fixed = context.get_fixed_input(index)) return *fixed;
  if (context.parent() != nullptr) {
    return context.parent()->system().EvalSubsystemInput(*context.parent(),
                                                         context.index_in_parent(), index);
  }
  throw std::logic_error(inputs_[index]->Describe() + " is neither connected nor fixed in the context");
}

const Eigen::VectorXd& System::EvalSubsystemInput(const Context&, int, int) const {
  throw std::logic_error("system '" + name_ + "' is not a Diagram and has no subsystems");
}

InputPort& System::AddInputPort(std::string name, SignalInfo info) {
  if (HasInputPort(name)) {
    throw std::invalid_argument("system '" + name_ + "' already has an input port '" + name + "'");
  }
  inputs_.push_back(
      std::make_unique<InputPort>(this, num_input_ports(), std::move(name), std::move(info)));
  return *inputs_.back();
}

OutputPort& System::AddOutputPort(std::string name, SignalInfo info, bool direct_feedthrough) {
  if (HasOutputPort(name)) {
    throw std::invalid_argument("system '" + name_ + "' already has an output port '" + name +
                                "'");
  }
  outputs_.push_back(std::make_unique<OutputPort>(this, num_output_ports(), std::move(name),
                                                  std::move(info), direct_feedthrough));
  return *outputs_.back();
}

void System::CheckContext(const Context& context) const {
  if (&context.system() != this) {
    throw std::logic_error("system '" + name_ + "' was given the context of system '" +
                           context.system().name() + "'");
  }
}

}  // namespace slung
