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

void Diagram::IndexInputSources() {
  input_sources_.assign(systems_.size(), {});
  for (size_t i = 0; i < systems_.size(); ++i) {
    input_sources_[i].resize(systems_[i]->num_input_ports());
  }
  for (const auto& [in, out] : connections_) {
    input_sources_[in.first][in.second] = InputSource{out.first, out.second, -1};
  }
  for (const auto& [in, index] : input_exports_) {
    input_sources_[in.first][in.second] = InputSource{-1, -1, index};
  }
}

const Eigen::VectorXd& Diagram::EvalSubsystemInput(const Context& context, int child,
                                                   int input_index) const {
  const InputSource* source = nullptr;
  if (child >= 0 && child < static_cast<int>(input_sources_.size()) && input_index >= 0 &&
      input_index < static_cast<int>(input_sources_[child].size())) {
    source = &input_sources_[child][input_index];
  }
  if (source != nullptr && source->system >= 0) {
    return systems_[source->system]->EvalOutput(context.get_subcontext(source->system),
                                                source->port);
  }
  if (source != nullptr && source->export_index >= 0) return EvalInput(context, source->export_index);
  throw std::logic_error(systems_.at(child)->get_input_port(input_index).Describe() +
                         " is not connected in diagram '" + name() + "'");
}

void Diagram::DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const {
  const auto [src, port] = output_exports_.at(index);
  *value = systems_[src]->EvalOutput(context.get_subcontext(src), port);
}

}  // namespace slung
