#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "signal_info.h"

namespace slung {

class System;
class Context;

/// A named vector input port of a System. Its value comes from a connected
/// output port (inside a Diagram) or from a value fixed in the Context.
class InputPort {
 public:
  InputPort(const System* system, int index, std::string name, SignalInfo info)
      : system_(system), index_(index), name_(std::move(name)), info_(std::move(info)) {}
  const System& system() const { return *system_; }
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  int size() const { return info_.size(); }
  const SignalInfo& info() const { return info_; }
  /// "input port 'name' of system 'sys'" for error messages.
  std::string Describe() const;
  /// Evaluates the port's value in `context` (the context of the owning system).
  const Eigen::VectorXd& Eval(const Context& context) const;
  /// Fixes this port's value in `context`; the size is checked. A fixed value
  /// takes precedence over the port's connection, in that context only.
  void FixValue(Context* context, const Eigen::VectorXd& value) const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  SignalInfo info_;
};

/// A named vector output port. Its value is computed on demand from the
/// Context and cached until the Context changes.
class OutputPort {
 public:
  using CalcCallback = std::function<void(const Context&, Eigen::VectorXd*)>;
  OutputPort(const System* system, int index, std::string name, SignalInfo info,
             bool direct_feedthrough)
      : system_(system),
        index_(index),
        name_(std::move(name)),
        info_(std::move(info)),
        direct_feedthrough_(direct_feedthrough) {}
  const System& system() const { return *system_; }
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  int size() const { return info_.size(); }
  const SignalInfo& info() const { return info_; }
  /// True when the value may depend on the system's inputs at the same instant
  /// (used for algebraic-loop detection).
  bool direct_feedthrough() const { return direct_feedthrough_; }
  /// True when the value reads only discrete state (a state output port): it
  /// is then cached until the discrete state changes, across changes of the
  /// time and the continuous state (Context::discrete_version).
  bool reads_discrete_state_only() const { return reads_discrete_state_only_; }
  void set_reads_discrete_state_only() { reads_discrete_state_only_ = true; }
  std::string Describe() const;
  /// Evaluates (with caching) the port's value in `context`.
  const Eigen::VectorXd& Eval(const Context& context) const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  SignalInfo info_;
  bool direct_feedthrough_;
  bool reads_discrete_state_only_ = false;
};

}  // namespace slung
