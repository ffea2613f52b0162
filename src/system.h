#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "context.h"
#include "event.h"
#include "ports.h"

namespace slung {

class LeafSystem;

/// Base class of every block: a named set of input and output ports plus,
/// for leaf systems, continuous state, discrete state, periodic events and
/// witness functions. A System is immutable once built (only its Context
/// changes during simulation), so one System can drive many Contexts.
class System {
 public:
  explicit System(std::string name) : name_(std::move(name)) {}
  virtual ~System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& name() const { return name_; }
  /// Renames the system; only valid before it is added to a DiagramBuilder.
  void set_name(std::string name) { name_ = std::move(name); }

  int num_input_ports() const { return static_cast<int>(inputs_.size()); }
  int num_output_ports() const { return static_cast<int>(outputs_.size()); }
  const InputPort& get_input_port(int index) const;
  const OutputPort& get_output_port(int index) const;
  /// Port lookup by name; throws with the list of valid names when absent.
  const InputPort& GetInputPort(const std::string& name) const;
  const OutputPort& GetOutputPort(const std::string& name) const;
  bool HasInputPort(const std::string& name) const;
  bool HasOutputPort(const std::string& name) const;

  /// A context with default state and parameters.
  virtual std::unique_ptr<Context> CreateDefaultContext() const = 0;

  /// Value of output port `index` in `context`, cached until the context changes.
  const Eigen::VectorXd& EvalOutput(const Context& context, int index) const;
  /// Value of input port `index` in `context` (this system's context).
  const Eigen::VectorXd& EvalInput(const Context& context, int index) const;

  /// Appends every leaf system with its context, depth first.
  virtual void GetLeaves(Context* context,
                         std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const = 0;

  /// The value an input of subsystem `child` sees; only meaningful for Diagrams.
  virtual const Eigen::VectorXd& EvalSubsystemInput(const Context& context, int child,
                                                    int input_index) const;

 protected:
  /// Computes output port `index` into `value` (already sized).
  virtual void DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const = 0;

  InputPort& AddInputPort(std::string name, SignalInfo info);
  OutputPort& AddOutputPort(std::string name, SignalInfo info, bool direct_feedthrough);
  void CheckContext(const Context& context) const;

 private:
  std::string name_;
  std::vector<std::unique_ptr<InputPort>> inputs_;
  std::vector<std::unique_ptr<OutputPort>> outputs_;
};

}  // namespace slung
