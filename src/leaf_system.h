#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "abstract_value.h"
#include "cache_entry.h"
#include "system.h"

namespace slung {

/// Declares an input port on a system and returns it: what
/// LeafSystem::input_port_declarer() gives to helpers that declare a standard
/// set of ports on a block (e.g. plant::SlungLoadMeasurementInputs).
using InputPortDeclarer = std::function<const InputPort&(std::string name, SignalInfo info)>;

/// A System with its own state. Subclasses declare, in their constructor,
/// input and output ports, continuous state, discrete state groups, abstract
/// (typed) states for internal memory, numeric parameters, cache entries, periodic events and witness functions, keep the
/// returned port references, group indices and cache handles as members (so no
/// list repeats the declaration order), and then override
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

  int num_cache_entries() const { return static_cast<int>(cache_declarations_.size()); }
  /// The cache or scratch entry declared with `description`, as a handle of
  /// type T. Throws std::invalid_argument when there is none (listing the
  /// declared ones) or when it holds another type (naming both).
  template <typename T>
  CacheEntry<T> GetCacheEntry(const std::string& description) const {
    const int index = FindCacheEntry(description);
    CheckCacheType(index, typeid(T));
    return CacheEntry<T>(this, index);
  }

  /// Used by CacheEntry: the value of entry `index` in `context` (allocated on
  /// first use), after checking the context, the type and the kind of entry.
  AbstractCacheValue& GetCacheValue(const Context& context, int index, const std::type_info& type,
                                    bool scratch) const;
  /// Used by CacheEntry: recomputes entry `index` into `value`.
  void CalcCacheValue(const Context& context, int index, AbstractCacheValue* value) const;

 protected:
  using CalcCallback = std::function<void(const Context&, Eigen::VectorXd*)>;

  /// Which values an output port's calc reads: kStateOnly outputs never read
  /// inputs (no direct feedthrough), which breaks algebraic loops.
  enum class Feedthrough { kStateOnly, kDependsOnInputs };

  const InputPort& DeclareInputPort(std::string name, SignalInfo info);
  /// DeclareInputPort of this system as a callable, for port-set helpers; use
  /// it only while constructing the system.
  InputPortDeclarer input_port_declarer();
  const OutputPort& DeclareOutputPort(std::string name, SignalInfo info, CalcCallback calc,
                                      Feedthrough feedthrough = Feedthrough::kDependsOnInputs);
  /// The same with a member function of the declaring system as the calc.
  template <typename MySystem>
  const OutputPort& DeclareOutputPort(std::string name, SignalInfo info,
                                      void (MySystem::*calc)(const Context&, Eigen::VectorXd*) const,
                                      Feedthrough feedthrough = Feedthrough::kDependsOnInputs) {
    const auto* self = static_cast<const MySystem*>(this);
    return DeclareOutputPort(
        std::move(name), std::move(info),
        CalcCallback([self, calc](const Context& c, Eigen::VectorXd* y) { (self->*calc)(c, y); }), feedthrough);
  }
  /// An output port whose value is discrete state group `group` (state-only:
  /// no direct feedthrough). Throws std::invalid_argument when the group does
  /// not exist or its size differs from `info`'s.
  const OutputPort& DeclareStateOutputPort(std::string name, SignalInfo info,
                                           DiscreteStateIndex group);
  /// A discrete state group with default `default_value` exposed as a state
  /// output port (the usual way a discrete block holds its outputs). Returns
  /// the group.
  DiscreteStateIndex DeclareStateOutputPort(std::string name, SignalInfo info,
                                            const Eigen::VectorXd& default_value);
  /// The same with default value 0.
  DiscreteStateIndex DeclareStateOutputPort(std::string name, SignalInfo info);
  /// A cache entry: a value of type T computed by `calc` from the context,
  /// once per change of the context (see CacheEntry). `model_value` is the
  /// value it starts from, so calc can reuse its storage.
  template <typename T, typename Calc>
  CacheEntry<T> DeclareCacheEntry(std::string description, T model_value, Calc calc) {
    CacheDeclaration d = MakeDeclaration<T>(
        std::move(description), false,
        std::function<T()>([model = std::move(model_value)]() { return model; }));
    d.calc = [calc = std::move(calc)](const Context& c, AbstractCacheValue* v) {
      calc(c, &static_cast<CacheValue<T>*>(v)->value);
    };
    return CacheEntry<T>(this, AddCacheDeclaration(std::move(d)));
  }
  /// A scratch entry: a per-context workspace of type T made by `make` on
  /// first use and never invalidated (e.g. a Simbody State used to evaluate a
  /// plant). It is not state: the system must fully overwrite what it reads.
  template <typename T, typename Make>
  CacheEntry<T> DeclareScratchEntry(std::string description, Make make) {
    return CacheEntry<T>(
        this, AddCacheDeclaration(
                  MakeDeclaration<T>(std::move(description), true, std::function<T()>(std::move(make)))));
  }
  /// Sets the size and default value of the continuous state.
  void DeclareContinuousState(const Eigen::VectorXd& default_value);
  /// Adds a discrete state group and returns its index.
  DiscreteStateIndex DeclareDiscreteState(const Eigen::VectorXd& default_value);
  /// Adds an abstract state holding a T (a struct with named fields, say),
  /// starting at `model_value` in every new context. Discrete updates change
  /// it through DiscreteValues::get_mutable; it is read with
  /// Context::get_abstract_state. Returns its typed index.
  template <typename T>
  AbstractStateIndex<T> DeclareAbstractState(T model_value) {
    default_abstract_.push_back(std::make_unique<Value<T>>(std::move(model_value)));
    return AbstractStateIndex<T>(static_cast<int>(default_abstract_.size()) - 1);
  }
  /// Sets the default numeric parameter vector.
  void DeclareNumericParameters(const Eigen::VectorXd& default_value);
  void DeclarePeriodicDiscreteUpdate(double period_s, double offset_s,
                                     std::function<void(const Context&, DiscreteValues*)> update,
                                     std::string description = "");
  /// The same with a member function of the declaring system as the update.
  template <typename MySystem>
  void DeclarePeriodicDiscreteUpdate(double period_s, double offset_s,
                                     void (MySystem::*update)(const Context&, DiscreteValues*) const,
                                     std::string description = "") {
    const auto* self = static_cast<const MySystem*>(this);
    DeclarePeriodicDiscreteUpdate(
        period_s, offset_s, [self, update](const Context& c, DiscreteValues* next) { (self->*update)(c, next); },
        std::move(description));
  }
  void DeclarePeriodicPublish(double period_s, double offset_s,
                              std::function<void(const Context&)> publish,
                              std::string description = "");
  void DeclareWitnessFunction(WitnessFunction witness);

  /// Lets subclasses initialize defaults computed from parameters.
  virtual void SetDefaultState(Context* context) const;
  virtual void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const;
  void DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const override;

 private:
  struct CacheDeclaration {
    std::string description;
    const std::type_info* type = nullptr;
    bool scratch = false;
    std::function<std::unique_ptr<AbstractCacheValue>()> make;
    std::function<void(const Context&, AbstractCacheValue*)> calc;
  };
  template <typename T>
  static CacheDeclaration MakeDeclaration(std::string description, bool scratch,
                                          std::function<T()> make) {
    CacheDeclaration d;
    d.description = std::move(description);
    d.type = &typeid(T);
    d.scratch = scratch;
    d.make = [make = std::move(make)]() -> std::unique_ptr<AbstractCacheValue> {
      return std::make_unique<CacheValue<T>>(make());
    };
    return d;
  }
  void AddPeriodicEvent(PeriodicEvent event);
  int AddCacheDeclaration(CacheDeclaration declaration);
  int FindCacheEntry(const std::string& description) const;
  void CheckCacheType(int index, const std::type_info& type) const;

  std::vector<CalcCallback> calcs_;
  std::vector<CacheDeclaration> cache_declarations_;
  int num_continuous_ = 0;
  Eigen::VectorXd default_x_;
  std::vector<Eigen::VectorXd> default_xd_;
  std::vector<std::unique_ptr<AbstractValue>> default_abstract_;
  Eigen::VectorXd default_parameters_;
  std::vector<PeriodicEvent> events_;
  std::vector<WitnessFunction> witnesses_;
};

template <typename T>
const T& CacheEntry<T>::Eval(const Context& context) const {
  if (system_ == nullptr) {
    throw std::logic_error(
        "CacheEntry::Eval on an empty handle; assign it from DeclareCacheEntry first");
  }
  // A current value was computed by this handle's (typed) entry: return it
  // without the checks below. Scratch values never carry a context version.
  if (&context.system() == static_cast<const System*>(system_)) {
    const std::unique_ptr<AbstractCacheValue>& slot = context.cache_value_slot(index_);
    if (slot && slot->version == context.version()) return static_cast<CacheValue<T>&>(*slot).value;
  }
  AbstractCacheValue& value = system_->GetCacheValue(context, index_, typeid(T), false);
  if (value.version != context.version()) {
    system_->CalcCacheValue(context, index_, &value);
    // Computing a cache value never changes the context.
    value.version = context.version();
  }
  return static_cast<CacheValue<T>&>(value).value;
}

template <typename T>
T& CacheEntry<T>::GetMutableScratch(const Context& context) const {
  if (system_ == nullptr) {
    throw std::logic_error(
        "CacheEntry::GetMutableScratch on an empty handle; assign it from DeclareScratchEntry first");
  }
  return static_cast<CacheValue<T>&>(system_->GetCacheValue(context, index_, typeid(T), true)).value;
}

}  // namespace slung
