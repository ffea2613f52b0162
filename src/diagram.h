#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "system.h"

namespace slung {

/// A System made of subsystems wired output → input. Built by DiagramBuilder,
/// which checks the wiring. A Diagram's Context holds one sub-Context per
/// subsystem (in the order they were added); a Diagram has no state of its own.
/// Diagrams nest: a Diagram can be a subsystem of another.
class Diagram : public System {
 public:
  /// (subsystem index, port index)
  using PortLocator = std::pair<int, int>;

  std::unique_ptr<Context> CreateDefaultContext() const override;

  int num_subsystems() const { return static_cast<int>(systems_.size()); }
  const System& get_subsystem(int index) const { return *systems_.at(index); }
  /// Subsystem by name; throws listing the names when absent.
  const System& GetSubsystemByName(const std::string& name) const;
  int GetSubsystemIndex(const System& system) const;
  /// The sub-Context of `subsystem` inside this diagram's `context`.
  const Context& GetSubsystemContext(const System& subsystem, const Context& context) const;
  Context& GetMutableSubsystemContext(const System& subsystem, Context* context) const;

  void GetLeaves(Context* context,
                 std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const override;
  const Eigen::VectorXd& EvalSubsystemInput(const Context& context, int child,
                                            int input_index) const override;

 protected:
  void DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const override;

 private:
  friend class DiagramBuilder;
  explicit Diagram(std::string name) : System(std::move(name)) {}
  /// Fills input_sources_ from connections_ and input_exports_ (once built).
  void IndexInputSources();

  /// Where one subsystem input reads from: a subsystem output, or a diagram
  /// input (system < 0, export_index >= 0); neither when unconnected.
  struct InputSource {
    int system = -1;
    int port = -1;
    int export_index = -1;
  };

  std::vector<std::unique_ptr<System>> systems_;
  std::map<PortLocator, PortLocator> connections_;       ///< input → output.
  std::map<PortLocator, int> input_exports_;             ///< subsystem input → diagram input.
  std::vector<PortLocator> output_exports_;              ///< diagram output → subsystem output.
  /// [subsystem][input port]: the maps above as a table, for the per-evaluation lookup.
  std::vector<std::vector<InputSource>> input_sources_;
};

}  // namespace slung
