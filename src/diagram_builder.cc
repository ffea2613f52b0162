#include "diagram_builder.h"

#include <functional>
#include <set>
#include <stdexcept>

namespace slung {

using Loc = Diagram::PortLocator;

void DiagramBuilder::AddSystemImpl(std::unique_ptr<System> system) {
  if (!system) throw std::invalid_argument("DiagramBuilder::AddSystem: null system");
  for (const auto& s : systems_) {
    if (s->name() == system->name()) {
      throw std::logic_error("DiagramBuilder: two subsystems are named '" + system->name() +
                             "'; subsystem names must be unique (they name the HDF5 groups)");
    }
  }
  systems_.push_back(std::move(system));
}

int DiagramBuilder::IndexOf(const System& system, const std::string& what) const {
  for (int i = 0; i < static_cast<int>(systems_.size()); ++i) {
    if (systems_[i].get() == &system) return i;
  }
  throw std::logic_error("DiagramBuilder: " + what + " belongs to system '" + system.name() +
                         "', which was not added to this builder");
}

void DiagramBuilder::Connect(const OutputPort& output, const InputPort& input) {
  IndexOf(output.system(), output.Describe());
  IndexOf(input.system(), input.Describe());
  const std::string mismatch = SignalMismatch(output.info(), input.info());
  if (!mismatch.empty()) {
    throw std::logic_error("DiagramBuilder: cannot connect " + output.Describe() + " to " +
                           input.Describe() + ": " + mismatch +
                           "; declare both ports with the same SignalInfo");
  }
  connections_.push_back({&output, &input});
}

void DiagramBuilder::ExportInput(const InputPort& input, const std::string& name) {
  IndexOf(input.system(), input.Describe());
  input_exports_.push_back({&input, name.empty() ? input.name() : name});
}

void DiagramBuilder::ExportOutput(const OutputPort& output, const std::string& name) {
  IndexOf(output.system(), output.Describe());
  output_exports_.push_back({&output, name.empty() ? output.name() : name});
}

std::unique_ptr<Diagram> DiagramBuilder::Build(const std::string& name) {
  std::unique_ptr<Diagram> diagram(new Diagram(name));
  SourceMap source_of;
  WireConnections(diagram.get(), &source_of);
  WireInputExports(diagram.get(), &source_of);
  CheckEveryInputFed(source_of);
  CheckAlgebraicLoops(*diagram);
  for (const auto& e : output_exports_) {
    const Loc out{IndexOf(e.output->system(), e.output->Describe()), e.output->index()};
    diagram->AddOutputPort(e.name, e.output->info(), e.output->direct_feedthrough());
    diagram->output_exports_.push_back(out);
  }
  diagram->systems_ = std::move(systems_);
  diagram->IndexInputSources();
  systems_.clear();
  connections_.clear();
  input_exports_.clear();
  output_exports_.clear();
  return diagram;
}

void DiagramBuilder::WireConnections(Diagram* diagram, SourceMap* source_of) const {
  for (const auto& c : connections_) {
    const Loc in{IndexOf(c.input->system(), c.input->Describe()), c.input->index()};
    if (auto it = source_of->find(in); it != source_of->end()) {
      throw std::logic_error("DiagramBuilder: " + c.input->Describe() +
                             " is connected twice: to " + it->second + " and to " +
                             c.output->Describe());
    }
    (*source_of)[in] = c.output->Describe();
    diagram->connections_[in] =
        Loc{IndexOf(c.output->system(), c.output->Describe()), c.output->index()};
  }
}

void DiagramBuilder::WireInputExports(Diagram* diagram, SourceMap* source_of) const {
  std::map<std::string, int> exported_index;
  for (const auto& e : input_exports_) {
    const Loc in{IndexOf(e.input->system(), e.input->Describe()), e.input->index()};
    if (auto it = source_of->find(in); it != source_of->end()) {
      throw std::logic_error("DiagramBuilder: " + e.input->Describe() +
                             " is both exported as diagram input '" + e.name +
                             "' and connected to " + it->second);
    }
    (*source_of)[in] = "diagram input '" + e.name + "'";
    auto [it, inserted] = exported_index.emplace(e.name, diagram->num_input_ports());
    if (inserted) {
      diagram->AddInputPort(e.name, e.input->info());
    } else if (const std::string mismatch =
                   SignalMismatch(diagram->get_input_port(it->second).info(), e.input->info());
               !mismatch.empty()) {
      throw std::logic_error("DiagramBuilder: diagram input '" + e.name + "' is exported from " +
                             e.input->Describe() + " too, but " + mismatch +
                             "; export ports that carry the same signal");
    }
    diagram->input_exports_[in] = it->second;
  }
}

void DiagramBuilder::CheckEveryInputFed(const SourceMap& source_of) const {
  for (int i = 0; i < static_cast<int>(systems_.size()); ++i) {
    for (int k = 0; k < systems_[i]->num_input_ports(); ++k) {
      if (!source_of.count(Loc{i, k})) {
        throw std::logic_error("DiagramBuilder: " + systems_[i]->get_input_port(k).Describe() +
                               " is not connected; connect it, export it, or feed it from a "
                               "ConstantVectorSource");
      }
    }
  }
}

// An output with direct feedthrough depends on all inputs of its system;
// follow input → source output edges looking for a cycle.
void DiagramBuilder::CheckAlgebraicLoops(const Diagram& diagram) const {
  enum class Mark { kNone, kActive, kDone };
  std::map<Loc, Mark> mark;
  std::vector<std::string> path;
  std::function<void(const Loc&)> visit = [&](const Loc& out) {
    const OutputPort& port = systems_[out.first]->get_output_port(out.second);
    mark[out] = Mark::kActive;
    path.push_back(port.Describe());
    if (port.direct_feedthrough()) {
      const System& sys = *systems_[out.first];
      for (int k = 0; k < sys.num_input_ports(); ++k) {
        auto it = diagram.connections_.find(Loc{out.first, k});
        if (it == diagram.connections_.end()) continue;
        const Loc src = it->second;
        if (mark[src] == Mark::kActive) {
          std::string cycle;
          for (const auto& p : path) cycle += p + " <- ";
          throw std::logic_error("DiagramBuilder: algebraic loop: " + cycle +
                                 systems_[src.first]->get_output_port(src.second).Describe() +
                                 "; break it with a ZeroOrderHold or a state-only output");
        }
        if (mark[src] == Mark::kNone) visit(src);
      }
    }
    path.pop_back();
    mark[out] = Mark::kDone;
  };
  for (int i = 0; i < static_cast<int>(systems_.size()); ++i) {
    for (int k = 0; k < systems_[i]->num_output_ports(); ++k) {
      if (mark[Loc{i, k}] == Mark::kNone) visit(Loc{i, k});
    }
  }
}

}  // namespace slung
