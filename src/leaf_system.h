#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "system.h"

namespace slung {

/// A System with its own state. Subclasses declare, in their constructor,
/// input and output ports, continuous state, discrete state groups, numeric
/// parameters, periodic events and witness functions; then override
/// DoCalcTimeDerivatives (if they have continuous state) and, for constrained
/// plants, DoProjectState.
class LeafSystem : public System {
 public:
  using System::System;

  std::unique_ptr<Context> CreateDefaultContext() const override;

  int num_continuous_states() const { return num_continuous_; }
  const std::vector<PeriodicEvent>& periodic_events() const { return events_; }
  const std::vector<WitnessFunction>& witness_functions() const { return witnesses_; }

  /// ẋ = f(t, x, u) into `xdot` (sized num_continuous_states()).
  void CalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const;

  /// True when the system constrains its continuous state to a manifold and
  /// implements DoProjectState.
  virtual bool has_state_projection() const { return false; }
  /// Projects the continuous state in `context` onto the constraint manifold
  /// to relative accuracy `tolerance`. When `error_estimate` is non-null it
  /// holds the integrator's local error estimate for x, and is projected too
  /// (so that the error test measures only the admissible part). Returns false
  /// when the projection fails.
  virtual bool ProjectState(Context* context, double tolerance,
                            Eigen::VectorXd* error_estimate) const;

  void GetLeaves(Context* context,
                 std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const override;

 protected:
  using CalcCallback = std::function<void(const Context&, Eigen::VectorXd*)>;

  /// Which values an output port's calc reads: kStateOnly outputs never read
  /// inputs (no direct feedthrough), which breaks algebraic loops.
  enum class Feedthrough { kStateOnly, kDependsOnInputs };

  const InputPort& DeclareInputPort(std::string name, SignalInfo info);
  const OutputPort& DeclareOutputPort(std::string name, SignalInfo info, CalcCallback calc,
                                      Feedthrough feedthrough = Feedthrough::kDependsOnInputs);
  /// Sets the size and default value of the continuous state.
  void DeclareContinuousState(const Eigen::VectorXd& default_value);
  /// Adds a discrete state group and returns its index.
  int DeclareDiscreteState(const Eigen::VectorXd& default_value);
  /// Sets the default numeric parameter vector.
  void DeclareNumericParameters(const Eigen::VectorXd& default_value);
  void DeclarePeriodicDiscreteUpdate(double period_s, double offset_s,
                                     std::function<void(const Context&, DiscreteValues*)> update,
                                     std::string description = "");
  void DeclarePeriodicPublish(double period_s, double offset_s,
                              std::function<void(const Context&)> publish,
                              std::string description = "");
  void DeclareWitnessFunction(WitnessFunction witness);

  /// Lets subclasses initialize defaults computed from parameters.
  virtual void SetDefaultState(Context* context) const;
  virtual void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const;
  void DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const override;

 private:
  std::vector<CalcCallback> calcs_;
  int num_continuous_ = 0;
  Eigen::VectorXd default_x_;
  std::vector<Eigen::VectorXd> default_xd_;
  Eigen::VectorXd default_parameters_;
  std::vector<PeriodicEvent> events_;
  std::vector<WitnessFunction> witnesses_;
};

}  // namespace slung
