#include "diagram.h"

#include <stdexcept>

#include "leaf_system.h"

namespace slung {

std::unique_ptr<Context> Diagram::CreateDefaultContext() const {
  auto context = std::make_unique<Context>(this);
  context->InitLeaf(0, {}, Eigen::VectorXd(), num_input_ports(), num_output_ports());
  for (const auto& system : systems_) context->AddSubcontext(system->CreateDefaultContext());
  return context;
}

const System& Diagram::GetSubsystemByName(const std::string& name) const {
  std::string names;
  for (const auto& s : systems_) {
    if (s->name() == name) return *s;
    names += (names.empty() ? "" : ", ") + s->name();
  }
  throw std::invalid_argument("diagram '" + this->name() + "' has no subsystem '" + name +
                              "'; its subsystems are: " + names);
}

int Diagram::GetSubsystemIndex(const System& system) const {
  for (int i = 0; i < num_subsystems(); ++i) {
    if (systems_[i].get() == &system) return i;
  }
  throw std::invalid_argument("system '" + system.name() + "' is not a subsystem of diagram '" +
                              name() + "'");
}

const Context& Diagram::GetSubsystemContext(const System& subsystem, const Context& context) const {
  CheckContext(context);
  return context.get_subcontext(GetSubsystemIndex(subsystem));
}

Context& Diagram::GetMutableSubsystemContext(const System& subsystem, Context* context) const {
  CheckContext(*context);
  return context->get_mutable_subcontext(GetSubsystemIndex(subsystem));
}

void Diagram::GetLeaves(Context* context,
                        std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const {
  CheckContext(*context);
  for (int i = 0; i < num_subsystems(); ++i) {
    systems_[i]->GetLeaves(&context->get_mutable_subcontext(i), leaves);
  }
}

const Eigen::VectorXd& Diagram::EvalSubsystemInput(const Context& context, int child,
                                                   int input_index) const {
  const PortLocator in{child, input_index};
  if (auto it = connections_.find(in); it != connections_.end()) {
    const auto [src, port] = it->second;
    return systems_[src]->EvalOutput(context.get_subcontext(src), port);
  }
  if (auto it = input_exports_.find(in); it != input_exports_.end()) {
    return EvalInput(context, it->second);
  }
  throw std::logic_error(systems_[child]->get_input_port(input_index).Describe() +
                         " is not connected in diagram '" + name() + "'");
}

void Diagram::DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const {
  const auto [src, port] = output_exports_.at(index);
  *value = systems_[src]->EvalOutput(context.get_subcontext(src), port);
}

}  // namespace slung
