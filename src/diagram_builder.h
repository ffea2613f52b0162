#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "diagram.h"

namespace slung {

/// Assembles a Diagram. Systems are moved in and owned by the Diagram; the
/// returned references stay valid for the Diagram's lifetime.
///
/// Build() checks the wiring and throws std::logic_error naming the systems
/// and ports for: size mismatch, an input left unconnected and not exported,
/// an input connected twice, duplicate subsystem names, and algebraic loops
/// (a cycle through outputs with direct feedthrough).
class DiagramBuilder {
 public:
  DiagramBuilder() = default;

  template <class S>
  S& AddSystem(std::unique_ptr<S> system) {
    S& ref = *system;
    AddSystemImpl(std::unique_ptr<System>(std::move(system)));
    return ref;
  }
  template <class S, typename... Args>
  S& AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }

  /// Feeds `input` from `output`. Throws std::logic_error naming both ports
  /// unless the signals are compatible (SignalMismatch): same size, and the
  /// same units, frame and shape where both ports declare them.
  void Connect(const OutputPort& output, const InputPort& input);
  /// Makes `input` (of a subsystem) an input of the diagram, named `name`
  /// (default: the subsystem port's name). Several subsystem inputs may share
  /// one exported name; they then receive the same value.
  void ExportInput(const InputPort& input, const std::string& name = "");
  void ExportOutput(const OutputPort& output, const std::string& name = "");

  /// Builds the diagram; the builder is empty afterwards.
  std::unique_ptr<Diagram> Build(const std::string& name = "diagram");

 private:
  using SourceMap = std::map<Diagram::PortLocator, std::string>;  // input → its source, described

  void AddSystemImpl(std::unique_ptr<System> system);
  int IndexOf(const System& system, const std::string& what) const;
  // The steps of Build: each input gets exactly one source (a connection or
  // an export), every input has one, and no direct-feedthrough path is a loop.
  void WireConnections(Diagram* diagram, SourceMap* source_of) const;
  void WireInputExports(Diagram* diagram, SourceMap* source_of) const;
  void CheckEveryInputFed(const SourceMap& source_of) const;
  void CheckAlgebraicLoops(const Diagram& diagram) const;

  struct ConnectionSpec {
    const OutputPort* output;
    const InputPort* input;
  };
  struct ExportSpec {
    const InputPort* input;
    std::string name;
  };
  struct OutputExportSpec {
    const OutputPort* output;
    std::string name;
  };
  std::vector<std::unique_ptr<System>> systems_;
  std::vector<ConnectionSpec> connections_;
  std::vector<ExportSpec> input_exports_;
  std::vector<OutputExportSpec> output_exports_;
};

}  // namespace slung
